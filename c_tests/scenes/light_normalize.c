/* fixedgl-scene: size 256x256 budget_gt1_pct 0.02 */
/* GL_NORMALIZE: a 40x20 sphere under the non-uniform scale (1.6, 0.7, 1) with GL_NORMALIZE (top left, correct ellipsoid shading) and without (top right, the inverse-transpose normals are too long or short); below, an unscaled sphere whose normals have length 0.5, used as given (bottom left, dim) and normalized (bottom right); specular on. */
#define SCENE_WIDTH 256
#define SCENE_HEIGHT 256
#include "../scene.h"
#include "light_common.h"

static void setup(void)
{
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0.0, 2.0, 0.0, 2.0, -3.0, 3.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
}

static void ball(float x, float y, int scaled, float nscale, int normalize)
{
    glPushMatrix();
    glTranslatef(x, y, 0.0f);
    glRotatef(15.0f, 0.0f, 0.0f, 1.0f);
    if (scaled)
        glScalef(1.6f, 0.7f, 1.0f);
    glRotatef(20.0f, 1.0f, 0.0f, 0.0f);
    if (normalize)
        glEnable(GL_NORMALIZE);
    light_sphere_ex(scaled ? 0.28f : 0.42f, 40, 20, nscale, 0, 1.0f);
    glDisable(GL_NORMALIZE);
    glPopMatrix();
}

static void draw(void)
{
    glClearColor(0.1f, 0.1f, 0.15f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glShadeModel(GL_SMOOTH);
    glEnable(GL_CULL_FACE);
    glLoadIdentity();
    light_reset_all();
    glEnable(GL_LIGHTING);
    light4(GL_LIGHT0, GL_POSITION, -1.0f, 1.0f, 1.0f, 0.0f);
    light4(GL_LIGHT0, GL_DIFFUSE, 0.8f, 0.8f, 0.8f, 1.0f);
    glEnable(GL_LIGHT0);
    mat4(GL_FRONT, GL_AMBIENT, 0.3f, 0.7f, 0.5f, 1.0f);
    mat4(GL_FRONT, GL_DIFFUSE, 0.3f, 0.7f, 0.5f, 1.0f);
    mat4(GL_FRONT, GL_SPECULAR, 0.5f, 0.5f, 0.5f, 1.0f);
    glMaterialf(GL_FRONT, GL_SHININESS, 20.0f);

    ball(0.5f, 1.5f, 1, 1.0f, 1);
    ball(1.5f, 1.5f, 1, 1.0f, 0);
    ball(0.5f, 0.5f, 0, 0.5f, 0);
    ball(1.5f, 0.5f, 0, 0.5f, 1);
}

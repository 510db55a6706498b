/* fixedgl-scene: size 384x256 budget_gt1_pct 0.02 */
/* Material emission on 32x16 spheres: emission alone with no light and no ambient (a flat disc), dim blue emission plus a diffuse light, bright emission that saturates, emission with a diffuse alpha of 0.6 (the output alpha is the diffuse alpha, not the emission's), emission plus a specular highlight, and a negative emission that darkens the lit colour. */
#define SCENE_WIDTH 384
#define SCENE_HEIGHT 256
#include "../scene.h"
#include "light_common.h"

static void setup(void)
{
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0.0, 3.0, 0.0, 2.0, -3.0, 3.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
}

static void ball(int tx, int ty)
{
    glPushMatrix();
    glTranslatef((float)tx + 0.5f, (float)ty + 0.5f, 0.0f);
    glRotatef(20.0f, 1.0f, 0.0f, 0.0f);
    light_sphere(0.45f, 32, 16);
    glPopMatrix();
    light_reset_material();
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

    /* emission only: no light enabled, no global ambient */
    model_ambient(0.0f, 0.0f, 0.0f);
    mat4(GL_FRONT, GL_EMISSION, 0.6f, 0.2f, 0.1f, 1.0f);
    ball(0, 1);
    model_ambient(0.2f, 0.2f, 0.2f);
    glEnable(GL_LIGHT0);

    mat4(GL_FRONT, GL_EMISSION, 0.1f, 0.1f, 0.35f, 1.0f);
    mat4(GL_FRONT, GL_DIFFUSE, 0.5f, 0.5f, 0.3f, 1.0f);
    ball(1, 1);

    mat4(GL_FRONT, GL_EMISSION, 0.7f, 0.5f, 0.6f, 1.0f);
    ball(2, 1);

    mat4(GL_FRONT, GL_EMISSION, 0.3f, 0.0f, 0.2f, 0.3f);
    mat4(GL_FRONT, GL_DIFFUSE, 0.4f, 0.6f, 0.3f, 0.6f);
    ball(0, 0);

    mat4(GL_FRONT, GL_EMISSION, 0.0f, 0.25f, 0.2f, 1.0f);
    mat4(GL_FRONT, GL_SPECULAR, 1.0f, 1.0f, 1.0f, 1.0f);
    glMaterialf(GL_FRONT, GL_SHININESS, 25.0f);
    ball(1, 0);

    mat4(GL_FRONT, GL_EMISSION, -0.3f, 0.0f, -0.4f, 1.0f);
    mat4(GL_FRONT, GL_DIFFUSE, 0.9f, 0.8f, 0.9f, 1.0f);
    ball(2, 0);
}

/* fixedgl-scene: size 384x256 budget_gt1_pct 0.02 */
/* GL_COLOR_MATERIAL on 40x20 spheres with per-vertex colours (from the normal): modes AMBIENT_AND_DIFFUSE, DIFFUSE (red ambient material kept), SPECULAR (coloured highlights), EMISSION (colours up to 0.5), AMBIENT (strong global ambient), and a constant colour tracked on the front only and kept by the material after glDisable(GL_COLOR_MATERIAL) while the current colour changes. */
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

static void tile(int tx, int ty, GLenum mode, float cscale)
{
    glPushMatrix();
    glTranslatef((float)tx + 0.5f, (float)ty + 0.5f, 0.0f);
    glRotatef(20.0f, 1.0f, 0.0f, 0.0f);
    glRotatef(-25.0f, 0.0f, 1.0f, 0.0f);
    glColorMaterial(GL_FRONT_AND_BACK, mode);
    glEnable(GL_COLOR_MATERIAL);
    light_sphere_ex(0.45f, 40, 20, 1.0f, 1, cscale);
    glDisable(GL_COLOR_MATERIAL);
    glPopMatrix();
    light_reset_material();
    model_ambient(0.2f, 0.2f, 0.2f);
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
    glEnable(GL_LIGHT0);

    tile(0, 1, GL_AMBIENT_AND_DIFFUSE, 1.0f);

    model_ambient(0.4f, 0.4f, 0.4f);
    mat4(GL_FRONT_AND_BACK, GL_AMBIENT, 0.5f, 0.0f, 0.0f, 1.0f);
    tile(1, 1, GL_DIFFUSE, 1.0f);

    mat4(GL_FRONT_AND_BACK, GL_DIFFUSE, 0.3f, 0.3f, 0.3f, 1.0f);
    glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 10.0f);
    tile(2, 1, GL_SPECULAR, 1.0f);

    mat4(GL_FRONT_AND_BACK, GL_DIFFUSE, 0.3f, 0.3f, 0.3f, 1.0f);
    tile(0, 0, GL_EMISSION, 0.5f);

    model_ambient(0.6f, 0.6f, 0.6f);
    mat4(GL_FRONT_AND_BACK, GL_DIFFUSE, 0.0f, 0.1f, 0.4f, 1.0f);
    tile(1, 0, GL_AMBIENT, 1.0f);

    /* constant colour, front only, kept after the disable */
    glColor4f(0.2f, 0.8f, 0.3f, 1.0f);
    glColorMaterial(GL_FRONT, GL_AMBIENT_AND_DIFFUSE);
    glEnable(GL_COLOR_MATERIAL);
    glColor4f(0.9f, 0.6f, 0.1f, 1.0f);
    glDisable(GL_COLOR_MATERIAL);
    glColor4f(0.0f, 0.0f, 1.0f, 1.0f);
    glPushMatrix();
    glTranslatef(2.5f, 0.5f, 0.0f);
    light_sphere(0.45f, 40, 20);
    glPopMatrix();
    light_reset_material();
    glColorMaterial(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE);
}

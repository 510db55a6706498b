/* fixedgl-scene: size 512x512 budget_gt1_pct 0.02 */
/* A large 64x32 lit sphere at 512x512 with the depth test on and no culling (the far half is hidden by depth): a white directional light and a warm positional light, specular with shininess 30. */
#define SCENE_WIDTH 512
#define SCENE_HEIGHT 512
#include "../scene.h"
#include "light_common.h"

static void setup(void)
{
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-1.1, 1.1, -1.1, 1.1, -3.0, 3.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glEnable(GL_DEPTH_TEST);
}

static void draw(void)
{
    glClearColor(0.08f, 0.08f, 0.12f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glShadeModel(GL_SMOOTH);
    glDisable(GL_CULL_FACE);
    glLoadIdentity();
    light_reset_all();
    glEnable(GL_LIGHTING);
    light4(GL_LIGHT0, GL_POSITION, -0.6f, 0.7f, 1.0f, 0.0f);
    light4(GL_LIGHT0, GL_DIFFUSE, 0.7f, 0.7f, 0.7f, 1.0f);
    glEnable(GL_LIGHT0);
    light4(GL_LIGHT1, GL_POSITION, 1.5f, -0.8f, 1.2f, 1.0f);
    light4(GL_LIGHT1, GL_DIFFUSE, 0.6f, 0.35f, 0.1f, 1.0f);
    light4(GL_LIGHT1, GL_SPECULAR, 0.8f, 0.6f, 0.3f, 1.0f);
    glEnable(GL_LIGHT1);
    mat4(GL_FRONT, GL_AMBIENT, 0.25f, 0.45f, 0.6f, 1.0f);
    mat4(GL_FRONT, GL_DIFFUSE, 0.25f, 0.45f, 0.6f, 1.0f);
    mat4(GL_FRONT, GL_SPECULAR, 0.8f, 0.8f, 0.8f, 1.0f);
    glMaterialf(GL_FRONT, GL_SHININESS, 30.0f);
    glRotatef(25.0f, 1.0f, 0.0f, 0.0f);
    glRotatef(-30.0f, 0.0f, 1.0f, 0.0f);
    light_sphere(1.0f, 64, 32);
}

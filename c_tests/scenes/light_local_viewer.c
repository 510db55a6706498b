/* fixedgl-scene: size 256x256 budget_gt1_pct 0.02 */
/* GL_LIGHT_MODEL_LOCAL_VIEWER under a perspective frustum: two rows of three shiny 32x16 spheres lit by a directional and a positional light, infinite viewer on top (highlights at the same spot on every sphere) and local viewer below (highlights move with the direction to the eye); back faces culled. */
#define SCENE_WIDTH 256
#define SCENE_HEIGHT 256
#include "../scene.h"
#include "light_common.h"

static void setup(void)
{
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-0.5, 0.5, -0.5, 0.5, 1.0, 10.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
}

static void row(float y)
{
    int k;
    for (k = 0; k < 3; k++) {
        glPushMatrix();
        glTranslatef(-1.0f + 1.0f * (float)k, y, -3.0f);
        light_sphere(0.44f, 32, 16);
        glPopMatrix();
    }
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
    light4(GL_LIGHT0, GL_POSITION, 0.3f, 0.5f, 1.0f, 0.0f);
    light4(GL_LIGHT0, GL_DIFFUSE, 0.6f, 0.6f, 0.6f, 1.0f);
    glEnable(GL_LIGHT0);
    light4(GL_LIGHT1, GL_POSITION, -1.0f, 0.0f, -1.0f, 1.0f);
    light4(GL_LIGHT1, GL_DIFFUSE, 0.3f, 0.3f, 0.6f, 1.0f);
    light4(GL_LIGHT1, GL_SPECULAR, 0.6f, 0.6f, 1.0f, 1.0f);
    glEnable(GL_LIGHT1);
    mat4(GL_FRONT, GL_AMBIENT, 0.6f, 0.2f, 0.2f, 1.0f);
    mat4(GL_FRONT, GL_DIFFUSE, 0.6f, 0.2f, 0.2f, 1.0f);
    mat4(GL_FRONT, GL_SPECULAR, 0.9f, 0.9f, 0.9f, 1.0f);
    glMaterialf(GL_FRONT, GL_SHININESS, 40.0f);

    glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, GL_FALSE);
    row(0.55f);
    glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, GL_TRUE);
    row(-0.55f);
    glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, GL_FALSE);
}

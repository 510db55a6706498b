/* fixedgl-scene: size 320x160 budget_gt1_pct 0.02 */
/* GL_LIGHT_MODEL_COLOR_CONTROL side by side on two 20x10 spheres with a bright orange diffuse and a bluish specular: SINGLE_COLOR (left, diffuse + specular summed and clamped per vertex) and SEPARATE_SPECULAR_COLOR (right, the specular goes to the secondary colour, both are clamped per vertex and summed per fragment), so the highlights differ where the sum exceeds 1. */
#define SCENE_WIDTH 320
#define SCENE_HEIGHT 160
#include "../scene.h"
#include "light_common.h"

static void setup(void)
{
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0.0, 2.0, 0.0, 1.0, -3.0, 3.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
}

static void ball(float x)
{
    glPushMatrix();
    glTranslatef(x, 0.5f, 0.0f);
    glRotatef(20.0f, 1.0f, 0.0f, 0.0f);
    glRotatef(-10.0f, 0.0f, 1.0f, 0.0f);
    light_sphere(0.45f, 20, 10);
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
    light4(GL_LIGHT0, GL_POSITION, -0.7f, 0.8f, 1.0f, 0.0f);
    glEnable(GL_LIGHT0);
    mat4(GL_FRONT, GL_AMBIENT, 0.9f, 0.45f, 0.1f, 1.0f);
    mat4(GL_FRONT, GL_DIFFUSE, 0.9f, 0.45f, 0.1f, 1.0f);
    mat4(GL_FRONT, GL_SPECULAR, 0.6f, 0.7f, 1.0f, 1.0f);
    glMaterialf(GL_FRONT, GL_SHININESS, 12.0f);

    glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SINGLE_COLOR);
    ball(0.5f);
    glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SEPARATE_SPECULAR_COLOR);
    ball(1.5f);
    glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SINGLE_COLOR);
}

/* fixedgl-scene: size 256x256 budget_gt1_pct 0.02 */
/* Paper figure 3, global ambient light plus one light: a smooth 40x20 sphere lit by the 0.2 global ambient and one white directional light from the upper left, diffuse only (no specular), so the far side shows the ambient term alone. */
#define SCENE_WIDTH 256
#define SCENE_HEIGHT 256
#include "../scene.h"
#include "light_common.h"

static void setup(void)
{
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-1.25, 1.25, -1.25, 1.25, -3.0, 3.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
}

static void draw(void)
{
    glClearColor(0.1f, 0.1f, 0.2f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glEnable(GL_CULL_FACE);
    glShadeModel(GL_SMOOTH);
    glLoadIdentity();
    light_reset_all();
    glEnable(GL_LIGHTING);
    model_ambient(0.2f, 0.2f, 0.2f);
    light4(GL_LIGHT0, GL_POSITION, -1.0f, 1.0f, 0.6f, 0.0f);
    light4(GL_LIGHT0, GL_DIFFUSE, 1.0f, 1.0f, 1.0f, 1.0f);
    light4(GL_LIGHT0, GL_SPECULAR, 0.0f, 0.0f, 0.0f, 1.0f);
    glEnable(GL_LIGHT0);
    mat4(GL_FRONT, GL_AMBIENT, 0.8f, 0.3f, 0.2f, 1.0f);
    mat4(GL_FRONT, GL_DIFFUSE, 0.8f, 0.3f, 0.2f, 1.0f);
    glRotatef(20.0f, 1.0f, 0.0f, 0.0f);
    light_sphere(1.0f, 40, 20);
}

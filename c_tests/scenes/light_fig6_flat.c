/* fixedgl-scene: size 256x256 budget_gt1_pct 0.02 */
/* Paper figure 6, flat shading: a 20x10 sphere with GL_FLAT, one directional light with diffuse and specular (shininess 20), so every triangle takes the lit colour of its last vertex and the facets show as steps. */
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
    glShadeModel(GL_FLAT);
    glLoadIdentity();
    light_reset_all();
    glEnable(GL_LIGHTING);
    light4(GL_LIGHT0, GL_POSITION, -1.0f, 1.0f, 1.2f, 0.0f);
    glEnable(GL_LIGHT0);
    mat4(GL_FRONT, GL_AMBIENT, 0.7f, 0.6f, 0.2f, 1.0f);
    mat4(GL_FRONT, GL_DIFFUSE, 0.7f, 0.6f, 0.2f, 1.0f);
    mat4(GL_FRONT, GL_SPECULAR, 0.6f, 0.6f, 0.6f, 1.0f);
    glMaterialf(GL_FRONT, GL_SHININESS, 20.0f);
    glRotatef(25.0f, 1.0f, 0.0f, 0.0f);
    glRotatef(-20.0f, 0.0f, 1.0f, 0.0f);
    light_sphere(1.0f, 20, 10);
}

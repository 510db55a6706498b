/* fixedgl-scene: size 256x256 budget_gt1_pct 0.02 */
/* Paper figure 10, Gouraud shading: a coarse 12x6 sphere with GL_SMOOTH, no global ambient, one directional light with diffuse and a shininess-30 specular, so the per-vertex highlight is smeared along the triangle edges and the silhouette is polygonal. */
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
    model_ambient(0.0f, 0.0f, 0.0f);
    light4(GL_LIGHT0, GL_POSITION, -0.8f, 0.9f, 1.3f, 0.0f);
    glEnable(GL_LIGHT0);
    mat4(GL_FRONT, GL_DIFFUSE, 0.2f, 0.7f, 0.3f, 1.0f);
    mat4(GL_FRONT, GL_SPECULAR, 1.0f, 1.0f, 1.0f, 1.0f);
    glMaterialf(GL_FRONT, GL_SHININESS, 30.0f);
    glRotatef(25.0f, 1.0f, 0.0f, 0.0f);
    glRotatef(-15.0f, 0.0f, 1.0f, 0.0f);
    light_sphere(1.0f, 12, 6);
}

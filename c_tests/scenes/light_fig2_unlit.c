/* fixedgl-scene: size 256x256 budget_gt1_pct 0.02 */
/* Paper figure 2, the scene without lighting: a tessellated sphere (normals given but unused) and a smaller one in front, lighting off, each in one constant colour, back faces culled. */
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
    glDisable(GL_LIGHTING);
    glEnable(GL_CULL_FACE);
    glShadeModel(GL_SMOOTH);
    glLoadIdentity();
    glRotatef(20.0f, 1.0f, 0.0f, 0.0f);
    glColor3f(0.8f, 0.3f, 0.2f);
    light_sphere(1.0f, 32, 16);
    glLoadIdentity();
    glTranslatef(0.75f, -0.75f, 2.0f);
    glColor3f(0.3f, 0.7f, 0.35f);
    light_sphere(0.35f, 16, 8);
}

/* fixedgl-scene: size 256x256 budget_gt1_pct 0.02 */
/* Perspective-correct colour interpolation: a receding smooth-shaded floor quad and wall strip under glFrustum (w from 1 to 12) and a triangle with w = 1, 1, 5, no depth test. */
#define SCENE_WIDTH 256
#define SCENE_HEIGHT 256
#include "../scene.h"

static void setup(void)
{
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-1.0, 1.0, -1.0, 1.0, 1.0, 100.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glShadeModel(GL_SMOOTH);
}

static void draw(void)
{
    int k;
    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glLoadIdentity();
    glBegin(GL_QUADS);
    glColor3f(1.0f, 0.0f, 0.0f); glVertex3f(-1.5f, -1.0f, -1.0f);
    glColor3f(0.0f, 1.0f, 0.0f); glVertex3f(1.5f, -1.0f, -1.0f);
    glColor3f(0.0f, 0.0f, 1.0f); glVertex3f(1.5f, -1.0f, -12.0f);
    glColor3f(1.0f, 1.0f, 1.0f); glVertex3f(-1.5f, -1.0f, -12.0f);
    glEnd();
    /* wall strip on the left: alternating colours along depth */
    glBegin(GL_QUAD_STRIP);
    for (k = 0; k <= 6; k++) {
        float z = -1.2f - 2.0f * (float)k;
        if (k & 1) glColor3f(1.0f, 1.0f, 0.0f); else glColor3f(0.0f, 0.0f, 0.5f);
        glVertex3f(-1.2f, -0.9f, z);
        if (k & 1) glColor3f(0.0f, 1.0f, 1.0f); else glColor3f(1.0f, 0.0f, 1.0f);
        glVertex3f(-1.2f, 1.0f, z);
    }
    glEnd();
    /* triangle with w = 1, 1, 5 */
    glBegin(GL_TRIANGLES);
    glColor3f(1.0f, 0.0f, 0.0f); glVertex3f(0.1f, 0.1f, -1.0f);
    glColor3f(0.0f, 1.0f, 0.0f); glVertex3f(0.9f, 0.2f, -1.0f);
    glColor3f(0.0f, 0.0f, 1.0f); glVertex3f(2.5f, 4.5f, -5.0f);
    glEnd();
}

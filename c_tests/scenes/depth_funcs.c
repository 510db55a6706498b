/* fixedgl-scene: size 256x256 budget_gt1_pct 0.02 */
/* All eight glDepthFunc values, one 64x128 panel each (NEVER LESS EQUAL LEQUAL / GREATER NOTEQUAL GEQUAL ALWAYS): a reference quad sloping in z is drawn with GL_LESS, then a quad sloping the other way and a quad with exactly the reference's depths are drawn with the panel's function. */
#define SCENE_WIDTH 256
#define SCENE_HEIGHT 256
#include "../scene.h"

static void setup(void)
{
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0.0, 64.0, 0.0, 128.0, -1.0, 1.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glEnable(GL_DEPTH_TEST);
    glShadeModel(GL_SMOOTH);
}

static void draw(void)
{
    static const GLenum funcs[8] = {GL_NEVER, GL_LESS,    GL_EQUAL,  GL_LEQUAL,
                                    GL_GREATER, GL_NOTEQUAL, GL_GEQUAL, GL_ALWAYS};
    int p;
    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glClearDepth(1.0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    for (p = 0; p < 8; p++) {
        glViewport((p % 4) * 64, (p / 4) * 128, 64, 128);
        /* reference: z from -0.7 (far) at the left to 0.7 (near) at the right */
        glDepthFunc(GL_LESS);
        glBegin(GL_QUADS);
        glColor3f(0.8f, 0.2f, 0.2f);
        glVertex3f(2.0f, 4.0f, -0.7f); glVertex3f(62.0f, 4.0f, 0.7f);
        glVertex3f(62.0f, 124.0f, 0.7f); glVertex3f(2.0f, 124.0f, -0.7f);
        glEnd();
        glDepthFunc(funcs[p]);
        /* opposite slope over the lower part */
        glBegin(GL_QUADS);
        glColor3f(0.2f, 0.9f, 0.2f); glVertex3f(0.0f, 10.5f, 0.6f);
        glColor3f(0.2f, 0.2f, 0.9f); glVertex3f(64.0f, 10.5f, -0.6f);
        glColor3f(0.2f, 0.9f, 0.9f); glVertex3f(64.0f, 70.5f, -0.6f);
        glColor3f(0.9f, 0.9f, 0.2f); glVertex3f(0.0f, 70.5f, 0.6f);
        glEnd();
        /* same depths as the reference over the upper part (ties) */
        glBegin(GL_QUADS);
        glColor3f(1.0f, 1.0f, 1.0f);
        glVertex3f(2.0f, 80.0f, -0.7f); glVertex3f(62.0f, 80.0f, 0.7f);
        glVertex3f(62.0f, 118.0f, 0.7f); glVertex3f(2.0f, 118.0f, -0.7f);
        glEnd();
        /* a flat quad at z = 0 crossing both */
        glBegin(GL_TRIANGLES);
        glColor3f(1.0f, 0.5f, 0.0f);
        glVertex3f(20.0f, 0.0f, 0.0f); glVertex3f(44.0f, 0.0f, 0.0f); glVertex3f(32.0f, 128.0f, 0.0f);
        glEnd();
    }
    glViewport(0, 0, SCENE_WIDTH, SCENE_HEIGHT);
}

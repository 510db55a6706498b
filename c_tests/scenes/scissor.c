/* fixedgl-scene: size 128x128 budget_gt1_pct 0.02 */
/* GL_SCISSOR_TEST: glClear limited to scissor boxes (colour and depth), boxes partly outside the window and of zero size, triangles drawn through several boxes, and clears after the test is disabled again. */
#define SCENE_WIDTH 128
#define SCENE_HEIGHT 128
#include "../scene.h"

static void tri(void)
{
    glBegin(GL_TRIANGLES);
    glColor3f(1.0f, 0.0f, 0.0f); glVertex2f(2.0f, 2.0f);
    glColor3f(0.0f, 1.0f, 0.0f); glVertex2f(126.0f, 20.0f);
    glColor3f(0.0f, 0.0f, 1.0f); glVertex2f(40.0f, 126.0f);
    glEnd();
}

static void setup(void)
{
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0.0, 128.0, 0.0, 128.0, -1.0, 1.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glShadeModel(GL_SMOOTH);
}

static void draw(void)
{
    glDisable(GL_SCISSOR_TEST);
    glClearColor(0.2f, 0.2f, 0.2f, 1.0f);
    glClearDepth(1.0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_SCISSOR_TEST);
    glScissor(10, 10, 50, 30);
    glClearColor(0.9f, 0.9f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glScissor(100, 90, 100, 100); /* partly outside */
    glClearColor(0.0f, 0.6f, 0.9f, 0.5f);
    glClear(GL_COLOR_BUFFER_BIT);
    glScissor(-20, 100, 50, 50); /* negative origin */
    glClearColor(0.9f, 0.0f, 0.6f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glScissor(64, 64, 0, 10); /* empty */
    glClearColor(1.0f, 1.0f, 1.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    /* depth cleared to 0 in one box: the triangle is rejected there */
    glScissor(70, 20, 20, 20);
    glClearDepth(0.0);
    glClear(GL_DEPTH_BUFFER_BIT);
    glClearDepth(1.0);
    glEnable(GL_DEPTH_TEST);
    glScissor(0, 0, 128, 128);
    tri();
    glDisable(GL_DEPTH_TEST);
    /* a rotated copy through two small boxes */
    glPushMatrix();
    glTranslatef(128.0f, 0.0f, 0.0f);
    glScalef(-1.0f, 1.0f, 1.0f);
    glScissor(5, 60, 30, 30);
    tri();
    glScissor(50, 45, 13, 70);
    tri();
    glPopMatrix();
    glDisable(GL_SCISSOR_TEST);
    /* scissor box changed while disabled: must not limit anything */
    glScissor(0, 0, 1, 1);
    glColor3f(1.0f, 1.0f, 1.0f);
    glBegin(GL_LINES);
    glVertex2f(0.5f, 64.5f); glVertex2f(127.5f, 64.5f);
    glEnd();
}

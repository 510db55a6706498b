/* fixedgl-scene: size 256x256 budget_gt1_pct 0.02 */
/* Depth state, one quadrant each: glClearDepth(0.5) (cleared through a scissor box) against stripes at window depths 0.1..0.9 including the 0.5 tie; glDepthMask(GL_FALSE) letting a later far quad overwrite a near one; glDepthRange(0.2, 0.7) then (0.0, 0.3) making a far quad win; reversed glDepthRange(1, 0) with GL_GREATER on interpenetrating slopes. */
#define SCENE_WIDTH 256
#define SCENE_HEIGHT 256
#include "../scene.h"

static void quad(float x0, float y0, float x1, float y1, float z0, float z1)
{
    glBegin(GL_QUADS);
    glVertex3f(x0, y0, z0); glVertex3f(x1, y0, z1); glVertex3f(x1, y1, z1); glVertex3f(x0, y1, z0);
    glEnd();
}

static void setup(void)
{
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0.0, 128.0, 0.0, 128.0, -1.0, 1.0); /* window z = (1 - z_eye) / 2 */
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
}

static void draw(void)
{
    int k;
    glDepthMask(GL_TRUE);
    glDepthRange(0.0, 1.0);
    glDepthFunc(GL_LESS);
    glClearColor(0.1f, 0.1f, 0.1f, 1.0f);
    glClearDepth(1.0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);

    /* A: bottom left, clear depth 0.5 in the quadrant */
    glEnable(GL_SCISSOR_TEST);
    glScissor(0, 0, 128, 128);
    glClearDepth(0.5);
    glClear(GL_DEPTH_BUFFER_BIT);
    glDisable(GL_SCISSOR_TEST);
    glClearDepth(1.0);
    glViewport(0, 0, 128, 128);
    for (k = 0; k < 5; k++) {
        float wz = 0.1f + 0.2f * (float)k; /* window depth */
        scene_color_ub((unsigned int)k);
        quad(8.0f + 23.0f * (float)k, 8.0f, 26.0f + 23.0f * (float)k, 120.0f, 1.0f - 2.0f * wz,
             1.0f - 2.0f * wz);
    }
    glColor3f(1.0f, 1.0f, 1.0f);
    quad(0.0f, 56.0f, 128.0f, 72.0f, 1.0f, -1.0f); /* slope through all stripes */

    /* B: bottom right, depth mask */
    glViewport(128, 0, 128, 128);
    glColor3f(1.0f, 0.0f, 0.0f);
    glDepthMask(GL_FALSE);
    quad(10.0f, 10.0f, 90.0f, 90.0f, 0.8f, 0.8f); /* near, not written */
    glDepthMask(GL_TRUE);
    glColor3f(0.0f, 1.0f, 0.0f);
    quad(40.0f, 40.0f, 120.0f, 120.0f, -0.8f, -0.8f); /* far, wins where it overlaps */
    glColor3f(0.0f, 0.0f, 1.0f);
    quad(25.0f, 60.0f, 105.0f, 75.0f, 0.0f, 0.0f); /* middle: in front of green */
    glDepthMask(GL_FALSE);
    glClear(GL_DEPTH_BUFFER_BIT); /* masked: must not clear depth */
    glDepthMask(GL_TRUE);
    glColor3f(1.0f, 1.0f, 0.0f);
    quad(60.0f, 5.0f, 75.0f, 123.0f, -0.5f, -0.5f); /* behind blue, in front of green */

    /* C: top left, depth range */
    glViewport(0, 128, 128, 128);
    glDepthRange(0.2, 0.7);
    glColor3f(1.0f, 0.0f, 1.0f);
    quad(10.0f, 10.0f, 100.0f, 100.0f, 0.5f, -0.5f);
    glDepthRange(0.0, 0.3);
    glColor3f(0.0f, 1.0f, 1.0f);
    quad(30.0f, 30.0f, 120.0f, 120.0f, -0.9f, -0.9f); /* far in NDC, near in window */
    glDepthRange(0.65, 1.0);
    glColor3f(1.0f, 0.5f, 0.0f);
    quad(0.0f, 50.0f, 128.0f, 80.0f, 1.0f, 1.0f);

    /* D: top right, reversed range with GREATER */
    glViewport(128, 128, 128, 128);
    glEnable(GL_SCISSOR_TEST);
    glScissor(128, 128, 128, 128);
    glClearDepth(0.0);
    glClear(GL_DEPTH_BUFFER_BIT);
    glDisable(GL_SCISSOR_TEST);
    glDepthRange(1.0, 0.0);
    glDepthFunc(GL_GREATER);
    glShadeModel(GL_SMOOTH);
    glBegin(GL_QUADS);
    glColor3f(1.0f, 0.2f, 0.2f); glVertex3f(5.0f, 5.0f, -0.9f);
    glColor3f(1.0f, 0.8f, 0.2f); glVertex3f(123.0f, 5.0f, 0.9f);
    glColor3f(1.0f, 0.8f, 0.2f); glVertex3f(123.0f, 123.0f, 0.9f);
    glColor3f(1.0f, 0.2f, 0.2f); glVertex3f(5.0f, 123.0f, -0.9f);
    glColor3f(0.2f, 0.2f, 1.0f); glVertex3f(5.0f, 20.0f, 0.7f);
    glColor3f(0.2f, 1.0f, 1.0f); glVertex3f(123.0f, 20.0f, -0.7f);
    glColor3f(0.2f, 1.0f, 1.0f); glVertex3f(123.0f, 108.0f, -0.7f);
    glColor3f(0.2f, 0.2f, 1.0f); glVertex3f(5.0f, 108.0f, 0.7f);
    glEnd();
    glDepthFunc(GL_LESS);
    glDepthRange(0.0, 1.0);
    glClearDepth(1.0);
    glViewport(0, 0, SCENE_WIDTH, SCENE_HEIGHT);
}

/* fixedgl-scene: size 192x160 budget_gt1_pct 0.02 */
/* Non-square window: viewports partly off-screen (negative origin, larger than the window), a 1x1 and a 7x5 viewport, and triangles far outside the view volume in x and y (coordinates up to 1e4) that must be clipped, not wrapped; checks row order of the output as well. */
#define SCENE_WIDTH 192
#define SCENE_HEIGHT 160
#include "../scene.h"

static void tri(float s)
{
    glBegin(GL_TRIANGLES);
    glColor3f(1.0f, 0.0f, 0.0f); glVertex2f(-0.9f * s, -0.8f * s);
    glColor3f(0.0f, 1.0f, 0.0f); glVertex2f(0.9f * s, -0.7f * s);
    glColor3f(0.0f, 0.0f, 1.0f); glVertex2f(-0.1f * s, 0.95f * s);
    glEnd();
}

static void setup(void)
{
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glShadeModel(GL_SMOOTH);
}

static void draw(void)
{
    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glViewport(-40, -30, 120, 100);
    tri(1.0f);
    glViewport(120, 100, 120, 100); /* extends past the top right */
    tri(1.0f);
    glViewport(100, 10, 80, 60);
    tri(40.0f); /* far outside in x and y */
    glViewport(10, 110, 60, 40);
    glBegin(GL_TRIANGLES);
    glColor3f(1.0f, 1.0f, 0.0f); glVertex2f(-10000.0f, -0.5f);
    glColor3f(0.0f, 1.0f, 1.0f); glVertex2f(10000.0f, -0.2f);
    glColor3f(1.0f, 0.0f, 1.0f); glVertex2f(0.0f, 3000.0f);
    glEnd();
    glViewport(90, 90, 1, 1);
    tri(1.0f);
    glViewport(150, 20, 7, 5);
    tri(1.0f);
    glViewport(-100, -100, 500, 400); /* larger than the window */
    glColor3f(0.5f, 0.5f, 0.5f);
    glBegin(GL_LINE_LOOP);
    glVertex2f(-0.5f, -0.5f); glVertex2f(0.5f, -0.5f); glVertex2f(0.5f, 0.5f); glVertex2f(-0.5f, 0.5f);
    glEnd();
    /* markers: white in the top-left corner, red in the bottom-right (row order, no flip) */
    glViewport(0, 0, SCENE_WIDTH, SCENE_HEIGHT);
    glColor3f(1.0f, 1.0f, 1.0f);
    glRectf(-1.0f, 0.9f, -0.9f, 1.0f);
    glColor3f(1.0f, 0.0f, 0.0f);
    glRectf(0.95f, -1.0f, 1.0f, -0.95f);
}

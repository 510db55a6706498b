/* fixedgl-scene: size 256x256 budget_gt1_pct 0.02 */
/* glPolygonMode per face, one 128x128 quadrant each: FRONT LINE + BACK FILL; FRONT POINT (size 3) + BACK LINE (width 2); FRONT_AND_BACK LINE with back-face culling; FRONT_AND_BACK POINT then FILL; shapes are triangles of both windings, a quad, a pentagon and a fan, smooth-shaded. */
#define SCENE_WIDTH 256
#define SCENE_HEIGHT 256
#include "../scene.h"

static void shapes(void)
{
    int k;
    glBegin(GL_TRIANGLES);
    glColor3f(1.0f, 0.0f, 0.0f); glVertex2f(5.5f, 5.5f);
    glColor3f(0.0f, 1.0f, 0.0f); glVertex2f(55.2f, 8.3f);
    glColor3f(0.0f, 0.0f, 1.0f); glVertex2f(20.7f, 55.1f); /* CCW */
    glColor3f(1.0f, 1.0f, 0.0f); glVertex2f(65.3f, 5.5f);
    glColor3f(0.0f, 1.0f, 1.0f); glVertex2f(90.1f, 55.8f);
    glColor3f(1.0f, 0.0f, 1.0f); glVertex2f(120.6f, 10.2f); /* CW */
    glEnd();
    glBegin(GL_QUADS);
    glColor3f(1.0f, 0.5f, 0.0f); glVertex2f(6.0f, 66.0f);
    glColor3f(0.5f, 1.0f, 0.0f); glVertex2f(56.0f, 68.0f);
    glColor3f(0.0f, 0.5f, 1.0f); glVertex2f(52.0f, 120.0f);
    glColor3f(1.0f, 1.0f, 1.0f); glVertex2f(8.0f, 116.0f);
    glEnd();
    glBegin(GL_POLYGON); /* CW pentagon */
    for (k = 0; k < 5; k++) {
        static const float px[5] = {70.0f, 75.0f, 110.0f, 122.0f, 100.0f};
        static const float py[5] = {70.0f, 110.0f, 122.0f, 90.0f, 64.0f};
        scene_color_ub(10u + (unsigned int)k);
        glVertex2f(px[k], py[k]);
    }
    glEnd();
    glBegin(GL_TRIANGLE_FAN);
    glColor3f(1.0f, 1.0f, 1.0f); glVertex2f(64.0f, 60.0f);
    for (k = 0; k < 4; k++) {
        scene_color_ub(20u + (unsigned int)k);
        glVertex2f(58.0f + 4.0f * (float)k, 30.0f + ((k & 1) ? 4.0f : 0.0f));
    }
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
    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);

    glViewport(0, 0, 128, 128);
    glPolygonMode(GL_FRONT, GL_LINE);
    glPolygonMode(GL_BACK, GL_FILL);
    shapes();

    glViewport(128, 0, 128, 128);
    glPointSize(3.0f);
    glLineWidth(2.0f);
    glPolygonMode(GL_FRONT, GL_POINT);
    glPolygonMode(GL_BACK, GL_LINE);
    shapes();
    glPointSize(1.0f);
    glLineWidth(1.0f);

    glViewport(0, 128, 128, 128);
    glEnable(GL_CULL_FACE);
    glCullFace(GL_BACK);
    glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
    shapes();
    glDisable(GL_CULL_FACE);

    glViewport(128, 128, 128, 128);
    glPolygonMode(GL_FRONT_AND_BACK, GL_POINT);
    shapes();
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
    glPushMatrix();
    glTranslatef(64.0f, 64.0f, 0.0f);
    glScalef(0.4f, 0.4f, 1.0f);
    shapes();
    glPopMatrix();

    glViewport(0, 0, SCENE_WIDTH, SCENE_HEIGHT);
}

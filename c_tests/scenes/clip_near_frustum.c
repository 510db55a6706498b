/* fixedgl-scene: size 256x256 budget_gt1_pct 0.02 */
/* Near/far-plane clipping under glFrustum: a smooth-coloured floor running from behind the eye to beyond the far plane, a triangle with one vertex behind the eye (z > 0), a quad crossing the near plane at an angle, and a fan straddling the far plane; depth test on. */
#define SCENE_WIDTH 256
#define SCENE_HEIGHT 256
#include "../scene.h"

static void setup(void)
{
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-0.6, 0.6, -0.5, 0.5, 1.0, 30.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glEnable(GL_DEPTH_TEST);
    glShadeModel(GL_SMOOTH);
}

static void draw(void)
{
    int k;
    glClearColor(0.0f, 0.0f, 0.1f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glLoadIdentity();
    /* floor from z = +2 (behind the eye) to z = -60 (beyond far) */
    glBegin(GL_QUADS);
    glColor3f(1.0f, 0.0f, 0.0f); glVertex3f(-3.0f, -1.0f, 2.0f);
    glColor3f(0.0f, 1.0f, 0.0f); glVertex3f(3.0f, -1.0f, 2.0f);
    glColor3f(0.0f, 0.0f, 1.0f); glVertex3f(3.0f, -1.0f, -60.0f);
    glColor3f(1.0f, 1.0f, 0.0f); glVertex3f(-3.0f, -1.0f, -60.0f);
    glEnd();
    /* triangle with one vertex behind the eye */
    glBegin(GL_TRIANGLES);
    glColor3f(1.0f, 0.0f, 1.0f); glVertex3f(-1.2f, 0.1f, -3.0f);
    glColor3f(0.0f, 1.0f, 1.0f); glVertex3f(-0.2f, 0.6f, -4.0f);
    glColor3f(1.0f, 1.0f, 1.0f); glVertex3f(-0.5f, 0.3f, 1.5f);
    glEnd();
    /* quad crossing the near plane at an angle */
    glBegin(GL_QUADS);
    glColor3ub(255, 128, 0); glVertex3f(0.2f, -0.4f, -0.5f);
    glColor3ub(0, 128, 255); glVertex3f(1.0f, -0.3f, -0.6f);
    glColor3ub(128, 255, 0); glVertex3f(1.1f, 0.5f, -2.5f);
    glColor3ub(255, 0, 128); glVertex3f(0.3f, 0.4f, -2.2f);
    glEnd();
    /* fan straddling the far plane */
    glBegin(GL_TRIANGLE_FAN);
    glColor3f(1.0f, 1.0f, 1.0f); glVertex3f(0.0f, 2.0f, -25.0f);
    for (k = 0; k <= 8; k++) {
        float t = (float)k / 8.0f;
        scene_color_ub((unsigned int)k);
        glVertex3f(-8.0f + 16.0f * t, 2.0f + ((k & 1) ? 6.0f : 3.0f), (k & 1) ? -40.0f : -20.0f);
    }
    glEnd();
    /* everything behind the eye: must produce nothing */
    glBegin(GL_TRIANGLES);
    glColor3f(1.0f, 1.0f, 1.0f);
    glVertex3f(-1.0f, -1.0f, 0.5f); glVertex3f(1.0f, -1.0f, 0.5f); glVertex3f(0.0f, 1.0f, 3.0f);
    glEnd();
}

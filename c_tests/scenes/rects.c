/* fixedgl-scene: size 128x128 budget_gt1_pct 0.02 */
/* glRect in every form (f, i, d, s and the fv, iv, dv, sv pointer versions) at integer and fractional corners, with reversed corners (clockwise) drawn once without and once with back-face culling, and a rect under a rotated modelview. */
#define SCENE_WIDTH 128
#define SCENE_HEIGHT 128
#include "../scene.h"

static void setup(void)
{
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0.0, 128.0, 0.0, 128.0, -1.0, 1.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
}

static void draw(void)
{
    static const GLfloat f0[2] = {4.25f, 70.5f}, f1[2] = {28.75f, 94.25f};
    static const GLint i0[2] = {34, 70}, i1[2] = {58, 94};
    static const GLdouble d0[2] = {64.5, 70.5}, d1[2] = {88.5, 94.5};
    static const GLshort s0[2] = {94, 70}, s1[2] = {120, 96};
    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glLoadIdentity();
    glColor3f(1.0f, 0.0f, 0.0f); glRectf(4.3f, 100.6f, 28.2f, 124.9f);
    glColor3f(0.0f, 1.0f, 0.0f); glRecti(34, 100, 58, 124);
    glColor3f(0.0f, 0.0f, 1.0f); glRectd(64.5, 100.5, 88.5, 124.5);
    glColor3f(1.0f, 1.0f, 0.0f); glRects(94, 100, 120, 126);
    glColor3f(1.0f, 0.0f, 1.0f); glRectfv(f0, f1);
    glColor3f(0.0f, 1.0f, 1.0f); glRectiv(i0, i1);
    glColor3f(1.0f, 0.5f, 0.0f); glRectdv(d0, d1);
    glColor3f(0.5f, 0.0f, 1.0f); glRectsv(s0, s1);
    /* reversed corners: clockwise rectangles */
    glColor3f(0.7f, 0.7f, 0.7f); glRectf(28.0f, 40.0f, 4.0f, 64.0f);
    glColor3f(0.4f, 0.9f, 0.4f); glRecti(58, 64, 34, 40);
    glEnable(GL_CULL_FACE);
    glCullFace(GL_BACK);
    glColor3f(1.0f, 1.0f, 1.0f); glRectf(88.0f, 40.0f, 64.0f, 64.0f); /* culled */
    glColor3f(0.9f, 0.3f, 0.3f); glRectd(94.0, 40.0, 120.0, 64.0);   /* kept */
    glDisable(GL_CULL_FACE);
    /* rotated and scaled */
    glTranslatef(40.0f, 18.0f, 0.0f);
    glRotatef(30.0f, 0.0f, 0.0f, 1.0f);
    glColor3ub(200, 150, 50);
    glRectf(-20.0f, -8.0f, 20.0f, 8.0f);
    glLoadIdentity();
    glTranslatef(100.0f, 18.0f, 0.0f);
    glScalef(1.5f, 0.5f, 1.0f);
    glColor3ub(50, 150, 200);
    glRects(-10, -20, 10, 20);
    glLoadIdentity();
}

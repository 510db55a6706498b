/* fixedgl-scene: size 128x128 budget_gt1_pct 0.02 */
/* glColorMask on glClear and on drawing: a full clear, a masked clear (green and alpha locked), triangles drawn with red-only, green+blue, alpha-only and all-false masks; the alpha channel is part of the compared image. */
#define SCENE_WIDTH 128
#define SCENE_HEIGHT 128
#include "../scene.h"

static void tri(float ox, float oy)
{
    glBegin(GL_TRIANGLES);
    glColor4f(1.0f, 0.2f, 0.6f, 0.25f); glVertex2f(ox, oy);
    glColor4f(0.3f, 1.0f, 0.8f, 0.75f); glVertex2f(ox + 60.0f, oy + 4.0f);
    glColor4f(0.9f, 0.8f, 1.0f, 1.0f); glVertex2f(ox + 20.0f, oy + 58.0f);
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
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glClearColor(0.25f, 0.5f, 0.75f, 0.5f);
    glClear(GL_COLOR_BUFFER_BIT);
    glEnable(GL_SCISSOR_TEST);
    glScissor(0, 0, 128, 64);
    glColorMask(GL_TRUE, GL_FALSE, GL_TRUE, GL_FALSE);
    glClearColor(1.0f, 1.0f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glDisable(GL_SCISSOR_TEST);

    glColorMask(GL_TRUE, GL_FALSE, GL_FALSE, GL_FALSE);
    tri(2.0f, 2.0f);
    glColorMask(GL_FALSE, GL_TRUE, GL_TRUE, GL_FALSE);
    tri(66.0f, 2.0f);
    glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_TRUE);
    tri(2.0f, 66.0f);
    glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
    tri(66.0f, 66.0f); /* nothing */
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glPushMatrix();
    glTranslatef(80.0f, 80.0f, 0.0f);
    glScalef(0.5f, 0.5f, 1.0f);
    tri(0.0f, 0.0f);
    glPopMatrix();
}

/* fixedgl-scene: size 256x256 budget_gt1_pct 0.02 */
/* Face culling, one 64x128 panel per state (no cull; cull BACK, FRONT, FRONT_AND_BACK under glFrontFace CCW, then the same three under CW; last panel FRONT_AND_BACK with CW): each panel has a CCW and a CW triangle, a CCW quad, a CW polygon, a triangle strip (one winding throughout), plus a line and a point, which are never culled. */
#define SCENE_WIDTH 256
#define SCENE_HEIGHT 256
#include "../scene.h"

static void shapes(void)
{
    int k;
    glBegin(GL_TRIANGLES); /* CCW */
    glColor3f(1.0f, 0.0f, 0.0f); glVertex2f(4.0f, 4.0f);
    glColor3f(1.0f, 1.0f, 0.0f); glVertex2f(30.0f, 6.0f);
    glColor3f(1.0f, 0.0f, 1.0f); glVertex2f(12.0f, 30.0f);
    glColor3f(0.0f, 1.0f, 0.0f); glVertex2f(34.0f, 4.0f); /* CW */
    glColor3f(0.0f, 1.0f, 1.0f); glVertex2f(50.0f, 30.0f);
    glColor3f(0.5f, 1.0f, 0.0f); glVertex2f(60.0f, 5.0f);
    glEnd();
    glBegin(GL_QUADS); /* CCW */
    glColor3f(0.0f, 0.0f, 1.0f);
    glVertex2f(4.0f, 36.0f); glVertex2f(30.0f, 36.0f); glVertex2f(30.0f, 62.0f); glVertex2f(4.0f, 62.0f);
    glEnd();
    glBegin(GL_POLYGON); /* CW */
    glColor3f(1.0f, 0.5f, 0.0f);
    glVertex2f(36.0f, 36.0f); glVertex2f(40.0f, 60.0f); glVertex2f(58.0f, 62.0f);
    glVertex2f(62.0f, 44.0f); glVertex2f(50.0f, 34.0f);
    glEnd();
    glBegin(GL_TRIANGLE_STRIP);
    for (k = 0; k < 8; k++) {
        scene_color_ub((unsigned int)k);
        glVertex2f(4.0f + 8.0f * (float)k, (k & 1) ? 90.0f : 70.0f);
    }
    glEnd();
    glColor3f(1.0f, 1.0f, 1.0f);
    glBegin(GL_LINES);
    glVertex2f(4.5f, 100.5f); glVertex2f(59.5f, 122.5f);
    glEnd();
    glPointSize(3.0f);
    glBegin(GL_POINTS);
    glVertex2f(50.0f, 105.0f);
    glEnd();
}

static void setup(void)
{
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0.0, 64.0, 0.0, 128.0, -1.0, 1.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glShadeModel(GL_SMOOTH);
}

static void draw(void)
{
    static const GLenum face[8] = {0, GL_BACK, GL_FRONT, GL_FRONT_AND_BACK,
                                   GL_BACK, GL_FRONT, GL_BACK, GL_FRONT_AND_BACK};
    static const GLenum ff[8] = {GL_CCW, GL_CCW, GL_CCW, GL_CCW, GL_CW, GL_CW, GL_CW, GL_CW};
    int p;
    glClearColor(0.15f, 0.15f, 0.15f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    for (p = 0; p < 8; p++) {
        glViewport((p % 4) * 64, (p / 4) * 128, 64, 128);
        glFrontFace(ff[p]);
        if (face[p]) {
            glEnable(GL_CULL_FACE);
            glCullFace(face[p]);
        } else {
            glDisable(GL_CULL_FACE);
        }
        if (p == 6) { /* cull BACK of a mirrored copy: windings flip */
            glPushMatrix();
            glTranslatef(64.0f, 0.0f, 0.0f);
            glScalef(-1.0f, 1.0f, 1.0f);
            shapes();
            glPopMatrix();
        } else {
            shapes();
        }
    }
    glDisable(GL_CULL_FACE);
    glFrontFace(GL_CCW);
    glCullFace(GL_BACK);
    glViewport(0, 0, SCENE_WIDTH, SCENE_HEIGHT);
}

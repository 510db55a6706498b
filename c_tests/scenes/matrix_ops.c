/* fixedgl-scene: size 256x256 budget_gt1_pct 0.02 */
/* Matrix operations, one 64x64 viewport each: glTranslate/Rotate/Scale in f and d forms (unnormalised rotation axis, negative scale), glPushMatrix/glPopMatrix on modelview and projection stacks, asymmetric glOrtho, glFrustum, glLoadMatrix{f,d}, glMultMatrix{f,d}, glLoadTransposeMatrix{f,d} and glMultTransposeMatrix{f,d}, glLoadIdentity between; the same smooth-coloured arrow is drawn in every cell. */
#define SCENE_WIDTH 256
#define SCENE_HEIGHT 256
#include "../scene.h"

static void arrow(void)
{
    glBegin(GL_TRIANGLES);
    glColor3f(1.0f, 0.0f, 0.0f); glVertex3f(-0.8f, -0.6f, 0.0f);
    glColor3f(0.0f, 1.0f, 0.0f); glVertex3f(0.8f, -0.6f, 0.0f);
    glColor3f(0.0f, 0.0f, 1.0f); glVertex3f(0.0f, 0.9f, 0.0f);
    glEnd();
    glBegin(GL_QUADS);
    glColor3f(1.0f, 1.0f, 0.0f);
    glVertex3f(-0.2f, -0.9f, 0.1f); glVertex3f(0.2f, -0.9f, 0.1f);
    glVertex3f(0.2f, -0.6f, 0.1f); glVertex3f(-0.2f, -0.6f, 0.1f);
    glEnd();
}

static void cell(int i)
{
    glViewport((i % 4) * 64, (i / 4) * 64, 64, 64);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-1.0, 1.0, -1.0, 1.0, -5.0, 5.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
}

static void setup(void)
{
    glShadeModel(GL_SMOOTH);
}

static void draw(void)
{
    static const GLfloat mf[16] = {0.5f, 0.3f, 0.0f, 0.0f, -0.3f, 0.5f, 0.0f, 0.0f,
                                   0.0f, 0.0f, 1.0f, 0.0f, 0.2f, -0.1f, 0.0f, 1.0f};
    static const GLdouble md[16] = {0.9, 0.0, 0.0, 0.0, 0.4, 0.6, 0.0, 0.0,
                                    0.0, 0.0, 1.0, 0.0, -0.1, 0.1, 0.0, 1.0};
    /* row-major (transposed) versions of a shear + translate */
    static const GLfloat tf[16] = {0.7f, 0.2f, 0.0f, 0.15f, 0.0f, 0.7f, 0.0f, -0.2f,
                                   0.0f, 0.0f, 1.0f, 0.0f, 0.0f, 0.0f, 0.0f, 1.0f};
    static const GLdouble td[16] = {0.6, 0.0, 0.0, 0.0, -0.3, 0.8, 0.0, 0.1,
                                    0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0};
    glClearColor(0.1f, 0.1f, 0.1f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);

    cell(0); arrow();
    cell(1); glTranslatef(0.25f, -0.15f, 0.0f); glScalef(0.6f, 0.8f, 1.0f); arrow();
    cell(2); glRotatef(37.0f, 0.0f, 0.0f, 1.0f); arrow();
    cell(3); glRotated(60.0, 1.0, 1.0, 3.0); glScaled(0.8, 0.8, 0.8); arrow(); /* unnormalised axis */
    cell(4); glScalef(-0.7f, 0.9f, 1.0f); glTranslated(0.1, 0.0, 0.0); arrow(); /* mirror */
    cell(5); /* push/pop */
    glPushMatrix(); glTranslatef(-0.5f, 0.5f, 0.0f); glScalef(0.4f, 0.4f, 1.0f); arrow(); glPopMatrix();
    glPushMatrix(); glTranslatef(0.5f, -0.5f, 0.0f); glRotatef(180.0f, 0.0f, 0.0f, 1.0f);
    glScalef(0.4f, 0.4f, 1.0f); arrow(); glPopMatrix();
    glScalef(0.3f, 0.3f, 1.0f); arrow();
    cell(6); /* asymmetric ortho */
    glMatrixMode(GL_PROJECTION); glLoadIdentity(); glOrtho(-0.5, 1.5, -1.2, 0.8, -1.0, 1.0);
    glMatrixMode(GL_MODELVIEW); arrow();
    cell(7); /* frustum */
    glMatrixMode(GL_PROJECTION); glLoadIdentity(); glFrustum(-0.5, 0.5, -0.5, 0.5, 1.0, 10.0);
    glMatrixMode(GL_MODELVIEW); glTranslatef(0.0f, 0.0f, -2.5f); glRotatef(50.0f, 0.0f, 1.0f, 0.0f);
    arrow();
    cell(8); glLoadMatrixf(mf); arrow();
    cell(9); glLoadMatrixd(md); arrow();
    cell(10); glRotatef(-20.0f, 0.0f, 0.0f, 1.0f); glMultMatrixf(mf); arrow();
    cell(11); glScalef(0.9f, 0.9f, 1.0f); glMultMatrixd(md); arrow();
    cell(12); glLoadTransposeMatrixf(tf); arrow();
    cell(13); glLoadTransposeMatrixd(td); arrow();
    cell(14); glRotatef(15.0f, 0.0f, 0.0f, 1.0f); glMultTransposeMatrixf(tf); glMultTransposeMatrixd(td);
    arrow();
    cell(15); /* projection stack push/pop around a frustum */
    glMatrixMode(GL_PROJECTION); glPushMatrix(); glLoadIdentity();
    glFrustum(-0.3, 0.3, -0.3, 0.3, 1.0, 5.0);
    glMatrixMode(GL_MODELVIEW); glTranslatef(0.3f, 0.3f, -3.0f); glRotatef(-40.0f, 1.0f, 0.0f, 0.0f);
    arrow();
    glMatrixMode(GL_PROJECTION); glPopMatrix(); glMatrixMode(GL_MODELVIEW);
    glLoadIdentity(); glTranslatef(-0.6f, -0.6f, 0.0f); glScalef(0.3f, 0.3f, 1.0f); arrow();
    glViewport(0, 0, SCENE_WIDTH, SCENE_HEIGHT);
}

/* fixedgl-scene: size 256x192 budget_gt1_pct 0.02 */
/* Display lists: nested lists (matrix and state changes, glMaterial, push/pop attrib inside), glCallLists with a list base and the BYTE, UNSIGNED_SHORT, INT, FLOAT, 2_BYTES, 3_BYTES and 4_BYTES name types, COMPILE_AND_EXECUTE, and Mesa's replay of compiled glBegin/glEnd: smooth hot-corner quads, which a list draws as indexed quads (split along v1-v3, unlike immediate mode), merged strips and a list ending in a state change. */
#define SCENE_WIDTH 256
#define SCENE_HEIGHT 192
#include "../scene.h"

static GLuint base;

static void hot_quad(float x, float y, float s)
{
    glColor3f(0.1f, 0.2f, 0.4f); glVertex2f(x, y);
    glColor3f(1.0f, 1.0f, 1.0f); glVertex2f(x + s, y);
    glColor3f(0.1f, 0.2f, 0.4f); glVertex2f(x + s, y + s);
    glColor3f(0.3f, 0.1f, 0.2f); glVertex2f(x, y + s);
}

static void setup(void)
{
    static const GLfloat gold[4] = { 0.8f, 0.6f, 0.1f, 1.0f }, teal[4] = { 0.1f, 0.7f, 0.6f, 1.0f };
    static const GLfloat spec[4] = { 1.0f, 1.0f, 1.0f, 1.0f };
    int i;
    base = glGenLists(16);
    /* base+0: two smooth quads in one glBegin, one in another (merged into one indexed draw) */
    glNewList(base + 0, GL_COMPILE);
    glBegin(GL_QUADS);
    hot_quad(0.0f, 0.0f, 20.0f);
    hot_quad(22.0f, 0.0f, 20.0f);
    glEnd();
    glBegin(GL_QUADS);
    hot_quad(44.0f, 0.0f, 20.0f);
    glEnd();
    glEndList();
    /* base+1: move right and call base+0 (nested), with a shade model change between */
    glNewList(base + 1, GL_COMPILE);
    glTranslatef(70.0f, 0.0f, 0.0f);
    glShadeModel(GL_FLAT);
    glCallList(base + 0);
    glShadeModel(GL_SMOOTH);
    glEndList();
    /* base+2: triangle strips merged in one node, then a fan and a polygon */
    glNewList(base + 2, GL_COMPILE);
    for (i = 0; i < 3; i++) {
        float x = 4.0f + 18.0f * (float)i;
        glBegin(GL_TRIANGLE_STRIP);
        glColor3f(1.0f, 0.2f, 0.2f); glVertex2f(x, 30.0f);
        glColor3f(0.2f, 1.0f, 0.2f); glVertex2f(x + 14.0f, 32.0f);
        glColor3f(0.2f, 0.2f, 1.0f); glVertex2f(x + 2.0f, 50.0f);
        glColor3f(1.0f, 1.0f, 0.2f); glVertex2f(x + 15.0f, 52.0f);
        glColor3f(0.8f, 0.2f, 0.8f); glVertex2f(x + 1.0f, 62.0f);
        glEnd();
    }
    glBegin(GL_TRIANGLE_FAN);
    glColor3f(1.0f, 1.0f, 1.0f); glVertex2f(80.0f, 45.0f);
    glColor3f(1.0f, 0.0f, 0.0f); glVertex2f(95.0f, 35.0f);
    glColor3f(0.0f, 1.0f, 0.0f); glVertex2f(98.0f, 50.0f);
    glColor3f(0.0f, 0.0f, 1.0f); glVertex2f(85.0f, 62.0f);
    glEnd();
    glBegin(GL_POLYGON);
    glColor3f(0.9f, 0.5f, 0.1f); glVertex2f(105.0f, 35.0f);
    glColor3f(0.1f, 0.5f, 0.9f); glVertex2f(125.0f, 33.0f);
    glColor3f(0.9f, 0.9f, 0.9f); glVertex2f(130.0f, 55.0f);
    glColor3f(0.5f, 0.1f, 0.5f); glVertex2f(115.0f, 63.0f);
    glColor3f(0.1f, 0.9f, 0.1f); glVertex2f(103.0f, 52.0f);
    glEnd();
    glEndList();
    /* base+3: lit quads with glMaterial in and between primitives, inside push/pop attrib */
    glNewList(base + 3, GL_COMPILE);
    glPushAttrib(GL_LIGHTING_BIT | GL_ENABLE_BIT);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glLightModelf(GL_LIGHT_MODEL_TWO_SIDE, 0.0f);
    glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE, gold);
    glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, spec);
    glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 20.0f);
    glBegin(GL_QUADS);
    glNormal3f(-0.5f, 0.0f, 0.8f); glVertex2f(140.0f, 30.0f);
    glNormal3f(0.5f, 0.0f, 0.8f); glVertex2f(170.0f, 30.0f);
    glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE, teal);
    glNormal3f(0.5f, 0.5f, 0.7f); glVertex2f(170.0f, 60.0f);
    glNormal3f(-0.5f, 0.5f, 0.7f); glVertex2f(140.0f, 60.0f);
    glNormal3f(0.0f, -0.6f, 0.8f); glVertex2f(175.0f, 30.0f);
    glNormal3f(0.6f, 0.0f, 0.8f); glVertex2f(205.0f, 30.0f);
    glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE, gold);
    glNormal3f(0.0f, 0.6f, 0.8f); glVertex2f(205.0f, 60.0f);
    glNormal3f(-0.6f, 0.0f, 0.8f); glVertex2f(175.0f, 60.0f);
    glEnd();
    glPopAttrib();
    glEndList();
    /* base+4..: small coloured squares named through glCallLists */
    for (i = 0; i < 8; i++) {
        glNewList(base + 4 + (GLuint)i, GL_COMPILE);
        scene_color_ub((unsigned)i * 5u + 1u);
        glRectf(0.0f, 0.0f, 10.0f, 10.0f);
        glTranslatef(12.0f, 0.0f, 0.0f);
        glEndList();
    }
}

static void view(void)
{
    glViewport(0, 0, SCENE_WIDTH, SCENE_HEIGHT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0.0, SCENE_WIDTH, 0.0, SCENE_HEIGHT, -1.0, 1.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
}

static void draw(void)
{
    static const GLbyte bytes[3] = { 4, 5, 6 };
    static const GLushort shorts[2] = { 7, 8 };
    static const GLint ints[2] = { 9, 10 };
    static const GLfloat floats[2] = { 11.0f, 4.0f };
    GLubyte two[4], three[3], four[4];
    GLuint first = base + 4, l;
    glClearColor(0.05f, 0.05f, 0.05f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    view();
    glShadeModel(GL_SMOOTH);
    glPushMatrix();
    glTranslatef(4.0f, 4.0f, 0.0f);
    glCallList(base + 0);
    glCallList(base + 1);
    glPopMatrix();
    glCallList(base + 2);
    glCallList(base + 3);
    /* glCallLists with a list base: the names are relative to it */
    glListBase(first - 4);
    glPushMatrix();
    glTranslatef(4.0f, 75.0f, 0.0f);
    glCallLists(3, GL_BYTE, bytes);
    glCallLists(2, GL_UNSIGNED_SHORT, shorts);
    glCallLists(2, GL_INT, ints);
    glCallLists(2, GL_FLOAT, floats);
    glPopMatrix();
    glListBase(0);
    two[0] = (GLubyte)((first >> 8) & 255u); two[1] = (GLubyte)(first & 255u);
    two[2] = (GLubyte)(((first + 1) >> 8) & 255u); two[3] = (GLubyte)((first + 1) & 255u);
    three[0] = (GLubyte)((first + 2) >> 16); three[1] = (GLubyte)(((first + 2) >> 8) & 255u);
    three[2] = (GLubyte)((first + 2) & 255u);
    four[0] = 0; four[1] = (GLubyte)((first + 3) >> 16); four[2] = (GLubyte)(((first + 3) >> 8) & 255u);
    four[3] = (GLubyte)((first + 3) & 255u);
    glPushMatrix();
    glTranslatef(4.0f, 90.0f, 0.0f);
    glCallLists(2, GL_2_BYTES, two);
    glCallLists(1, GL_3_BYTES, three);
    glCallLists(1, GL_4_BYTES, four);
    glPopMatrix();
    /* COMPILE_AND_EXECUTE draws as immediate mode (v0-v2 diagonal); calling it again replays */
    l = base + 12;
    glPushMatrix();
    glTranslatef(4.0f, 110.0f, 0.0f);
    glNewList(l, GL_COMPILE_AND_EXECUTE);
    glBegin(GL_QUADS);
    hot_quad(0.0f, 0.0f, 24.0f);
    glEnd();
    glTranslatef(30.0f, 0.0f, 0.0f);
    glEndList();
    glCallList(l);
    glPopMatrix();
    /* a list called inside glBegin/glEnd holding only vertices */
    glNewList(base + 13, GL_COMPILE);
    hot_quad(100.0f, 110.0f, 24.0f);
    glEndList();
    glBegin(GL_QUADS);
    glCallList(base + 13);
    glEnd();
    /* nested deeper than the limit is cut off silently; an undefined list does nothing */
    glCallList(base + 15);
    glCallList(0);
    glFinish();
}

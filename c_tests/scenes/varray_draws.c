/* fixedgl-scene: size 256x160 budget_gt1_pct 0.02 */
/* Vertex arrays: glDrawArrays, glDrawElements with UNSIGNED_BYTE/SHORT/INT, glDrawRangeElements, glMultiDrawArrays, glArrayElement inside glBegin/glEnd, glInterleavedArrays (C4UB_V3F, C3F_V3F, N3F_V3F, T2F_C4F_N3F_V3F), colour and normal arrays under lighting with colour material, and arrays dereferenced into a display list at compile time (later changes to the array do not show). Smooth hot-corner quads show the route: linear draws split them along v0-v2, indexed ones (and lists) along v1-v3. */
#define GL_GLEXT_PROTOTYPES
#define SCENE_WIDTH 256
#define SCENE_HEIGHT 160
#include "../scene.h"

static GLfloat pos[16][2];
static GLfloat col[16][3];
static GLubyte col4[16][4];
static GLuint list;

static void fill(float x, float y)
{
    int q, i;
    const float cx[4] = { 0.0f, 1.0f, 1.0f, 0.0f }, cy[4] = { 0.0f, 0.0f, 1.0f, 1.0f };
    for (q = 0; q < 4; q++)
        for (i = 0; i < 4; i++) {
            int k = q * 4 + i;
            pos[k][0] = x + 26.0f * (float)q + cx[i] * 22.0f;
            pos[k][1] = y + cy[i] * 22.0f;
            col[k][0] = i == 1 ? 1.0f : 0.1f;
            col[k][1] = i == 1 ? 1.0f : 0.2f + 0.1f * (float)q;
            col[k][2] = i == 3 ? 0.9f : 0.4f;
            col4[k][0] = (GLubyte)(col[k][0] * 255.0f);
            col4[k][1] = (GLubyte)(col[k][1] * 255.0f);
            col4[k][2] = (GLubyte)(col[k][2] * 255.0f);
            col4[k][3] = 255;
        }
}

static void arrays_on(void)
{
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_COLOR_ARRAY);
    glVertexPointer(2, GL_FLOAT, 0, pos);
    glColorPointer(3, GL_FLOAT, 0, col);
}

static void setup(void)
{
    glViewport(0, 0, SCENE_WIDTH, SCENE_HEIGHT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0.0, SCENE_WIDTH, 0.0, SCENE_HEIGHT, -1.0, 1.0);
    glMatrixMode(GL_MODELVIEW);
    list = glGenLists(1);
    fill(140.0f, 4.0f);
    arrays_on();
    glNewList(list, GL_COMPILE);
    glDrawArrays(GL_QUADS, 0, 8);
    glEndList();
    /* changes after compilation must not show */
    pos[0][0] = 0.0f;
    glDisableClientState(GL_COLOR_ARRAY);
    glDisableClientState(GL_VERTEX_ARRAY);
}

static void draw(void)
{
    static const GLubyte ub[8] = { 0, 1, 2, 3, 4, 5, 6, 7 };
    static const GLushort us[8] = { 8, 9, 10, 11, 12, 13, 14, 15 };
    static const GLuint ui[4] = { 4, 5, 6, 7 };
    static const GLint firsts[2] = { 0, 8 };
    static const GLsizei counts[2] = { 4, 8 };
    static GLfloat inter[4][11];
    static GLfloat ncv[6][6];
    int i;
    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glLoadIdentity();
    glShadeModel(GL_SMOOTH);
    glPushClientAttrib(GL_CLIENT_VERTEX_ARRAY_BIT);
    /* row 1: linear draws */
    fill(4.0f, 4.0f);
    arrays_on();
    glDrawArrays(GL_QUADS, 0, 16);
    /* row 2: indexed draws of three index types */
    fill(4.0f, 30.0f);
    glDrawElements(GL_QUADS, 8, GL_UNSIGNED_BYTE, ub);
    glDrawRangeElements(GL_QUADS, 8, 15, 8, GL_UNSIGNED_SHORT, us);
    glTranslatef(0.0f, 26.0f, 0.0f);
    glDrawElements(GL_QUADS, 4, GL_UNSIGNED_INT, ui);
    glLoadIdentity();
    /* row 3: glArrayElement and glMultiDrawArrays, ubyte colours */
    fill(4.0f, 82.0f);
    glColorPointer(4, GL_UNSIGNED_BYTE, 0, col4);
    glBegin(GL_QUADS);
    for (i = 0; i < 8; i++)
        glArrayElement(i);
    glEnd();
    glTranslatef(0.0f, 26.0f, 0.0f);
    glMultiDrawArrays(GL_QUADS, firsts, counts, 2);
    glLoadIdentity();
    glPopClientAttrib();
    /* the list compiled in setup, with the arrays as they were then */
    glCallList(list);
    /* interleaved arrays: T2F_C4F_N3F_V3F triangle strip, lit with colour material */
    for (i = 0; i < 4; i++) {
        GLfloat *v = inter[i];
        v[0] = v[1] = 0.0f;
        v[2] = i & 1 ? 1.0f : 0.2f; v[3] = 0.5f; v[4] = i & 2 ? 1.0f : 0.1f; v[5] = 1.0f;
        v[6] = (float)(i & 1) - 0.5f; v[7] = 0.3f; v[8] = 0.8f;
        v[9] = 150.0f + 40.0f * (float)(i & 1); v[10] = 40.0f + 30.0f * (float)(i >> 1);
    }
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_COLOR_MATERIAL);
    glEnable(GL_NORMALIZE);
    glInterleavedArrays(GL_T2F_C4F_N3F_V3F, 0, inter);
    for (i = 0; i < 4; i++)
        inter[i][10] += 0.0f;
    glVertexPointer(2, GL_FLOAT, 11 * sizeof(GLfloat), &inter[0][9]);
    glDrawArrays(GL_TRIANGLE_STRIP, 0, 4);
    /* N3F_V3F with the current colour */
    for (i = 0; i < 6; i++) {
        ncv[i][0] = 0.2f * (float)i - 0.5f; ncv[i][1] = 0.1f; ncv[i][2] = 0.9f;
        ncv[i][3] = 200.0f + 8.0f * (float)i; ncv[i][4] = i & 1 ? 80.0f : 40.0f; ncv[i][5] = 0.0f;
    }
    glColor3f(0.9f, 0.6f, 0.2f);
    glInterleavedArrays(GL_N3F_V3F, 0, ncv);
    glDrawArrays(GL_QUAD_STRIP, 0, 6);
    glDisable(GL_COLOR_MATERIAL);
    glDisable(GL_LIGHTING);
    glDisableClientState(GL_NORMAL_ARRAY);
    glDisableClientState(GL_TEXTURE_COORD_ARRAY);
    glDisableClientState(GL_COLOR_ARRAY);
    glDisableClientState(GL_VERTEX_ARRAY);
}

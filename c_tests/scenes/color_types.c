/* fixedgl-scene: size 128x128 budget_gt1_pct 0.02 */
/* glColor with every integer and float type: 3b/4b, 3s/4s, 3i/4i, 3ub/4ub, 3us/4us, 3ui/4ui, 3f/4f, 3d/4d and the pointer (v) forms, with extreme, negative (clamped), middle and odd values; one 16x16 flat quad per call in an 8x8 grid; alpha is part of the compared image. */
#define SCENE_WIDTH 128
#define SCENE_HEIGHT 128
#include "../scene.h"
#include <limits.h>

static int cell_index;
static void cell(void)
{
    float x = (float)(cell_index % 8) * 16.0f, y = (float)(cell_index / 8) * 16.0f;
    cell_index++;
    glBegin(GL_QUADS);
    glVertex2f(x + 1.0f, y + 1.0f); glVertex2f(x + 15.0f, y + 1.0f);
    glVertex2f(x + 15.0f, y + 15.0f); glVertex2f(x + 1.0f, y + 15.0f);
    glEnd();
}

static void setup(void)
{
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0.0, 128.0, 0.0, 128.0, -1.0, 1.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glShadeModel(GL_FLAT);
}

static void draw(void)
{
    static const GLbyte bv[4] = {100, -5, 64, 33};
    static const GLshort sv[4] = {12345, 32767, -32768, 16384};
    static const GLint iv[4] = {INT_MAX / 3, INT_MAX, 1 << 30, INT_MAX / 2};
    static const GLubyte ubv[4] = {1, 128, 254, 77};
    static const GLushort usv[4] = {257, 32768, 65535, 1000};
    static const GLuint uiv[4] = {UINT_MAX / 5, UINT_MAX, 0x80000000u, 12345678u};
    static const GLfloat fv[4] = {0.3f, 0.6f, 0.9f, 0.45f};
    static const GLdouble dv[4] = {0.123, 0.456, 0.789, 0.333};
    glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    cell_index = 0;
    glColor3b(127, 0, -128); cell();
    glColor3b(64, 63, 1); cell();
    glColor4b(-1, 50, 127, 100); cell();
    glColor3bv(bv); cell();
    glColor4bv(bv); cell();
    glColor3s(32767, 16384, -1); cell();
    glColor4s(100, 8191, 20000, 30000); cell();
    glColor3sv(sv); cell();
    glColor4sv(sv); cell();
    glColor3i(INT_MAX, INT_MAX / 2, INT_MIN); cell();
    glColor4i(INT_MAX / 4, 0, INT_MAX / 8 * 7, INT_MAX / 3); cell();
    glColor3iv(iv); cell();
    glColor4iv(iv); cell();
    glColor3ub(255, 128, 1); cell();
    glColor4ub(10, 20, 30, 40); cell();
    glColor3ubv(ubv); cell();
    glColor4ubv(ubv); cell();
    glColor3us(65535, 32767, 257); cell();
    glColor4us(128, 32896, 65280, 49151); cell();
    glColor3usv(usv); cell();
    glColor4usv(usv); cell();
    glColor3ui(UINT_MAX, UINT_MAX / 2, 16843009u); cell();
    glColor4ui(UINT_MAX / 3, UINT_MAX / 7, 0u, UINT_MAX); cell();
    glColor3uiv(uiv); cell();
    glColor4uiv(uiv); cell();
    glColor3f(0.25f, 0.5f, 0.75f); cell();
    glColor4f(1.5f, -0.5f, 0.999f, 0.2f); cell(); /* out of range: clamped */
    glColor3fv(fv); cell();
    glColor4fv(fv); cell();
    glColor3d(0.1, 0.2, 0.3); cell();
    glColor4d(0.9, 0.8, 0.7, 0.6); cell();
    glColor3dv(dv); cell();
    glColor4dv(dv); cell();
    /* colours set inside glBegin/glEnd, smooth */
    glShadeModel(GL_SMOOTH);
    glBegin(GL_QUADS);
    glColor3b(127, 0, 0); glVertex2f(1.0f, 65.0f);
    glColor3s(0, 32767, 0); glVertex2f(127.0f, 65.0f);
    glColor3us(0, 0, 65535); glVertex2f(127.0f, 127.0f);
    glColor3ui(UINT_MAX, UINT_MAX, 0u); glVertex2f(1.0f, 127.0f);
    glEnd();
    glShadeModel(GL_FLAT);
}

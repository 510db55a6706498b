/* fixedgl-scene: size 256x256 budget_gt1_pct 0.02 */
/* Stencil: the eight functions with masks against a stencil pattern written with REPLACE, every glStencilOp action (INCR/DECR saturating and wrapping, INVERT through a write mask), an outline pass (draw where stencil != 1) and a shadow-volume-style pass (front faces INCR, back faces DECR on depth fail, then draw where stencil != 0). */
#define SCENE_WIDTH 256
#define SCENE_HEIGHT 256
#include "../scene.h"

static void setup(void)
{
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0.0, 64.0, 0.0, 64.0, -1.0, 1.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
}

static void quad(float x0, float y0, float x1, float y1, float z)
{
    glBegin(GL_QUADS);
    glVertex3f(x0, y0, z); glVertex3f(x1, y0, z); glVertex3f(x1, y1, z); glVertex3f(x0, y1, z);
    glEnd();
}

static void show_stencil(int levels)
{
    /* visualise stencil values 0..levels-1 as grey bands */
    int v;
    glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
    for (v = 0; v < levels; v++) {
        glStencilFunc(GL_EQUAL, v, 0xff);
        glColor3f((float)v / (float)levels, 0.5f, 1.0f - (float)v / (float)levels);
        quad(0.0f, 0.0f, 64.0f, 64.0f, 0.0f);
    }
}

static void draw(void)
{
    static const GLenum funcs[8] = {GL_NEVER, GL_LESS,    GL_EQUAL,  GL_LEQUAL,
                                    GL_GREATER, GL_NOTEQUAL, GL_GEQUAL, GL_ALWAYS};
    static const GLenum ops[8] = {GL_KEEP, GL_ZERO, GL_REPLACE, GL_INCR,
                                  GL_DECR, GL_INVERT, GL_INCR_WRAP, GL_DECR_WRAP};
    int p, k;
    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glClearStencil(0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
    glEnable(GL_STENCIL_TEST);
    /* row 0 and 1: functions; stencil 0..3 in four bands, then test against ref 2 / mask 3 */
    for (p = 0; p < 8; p++) {
        glViewport((p % 4) * 64, (p / 4) * 64, 64, 64);
        glStencilOp(GL_REPLACE, GL_REPLACE, GL_REPLACE);
        glStencilFunc(GL_ALWAYS, 0, 0xff);
        glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
        for (k = 0; k < 4; k++) {
            glStencilFunc(GL_ALWAYS, k + (k & 1) * 4, 0xff);
            quad(0.0f, 16.0f * (float)k, 64.0f, 16.0f * (float)k + 16.0f, 0.0f);
        }
        glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
        glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
        glStencilFunc(funcs[p], 2, 3);
        glBegin(GL_TRIANGLES);
        glColor3f(1.0f, 0.2f, 0.2f); glVertex2f(2.0f, 2.0f);
        glColor3f(0.2f, 1.0f, 0.2f); glVertex2f(62.0f, 5.0f);
        glColor3f(0.2f, 0.2f, 1.0f); glVertex2f(30.0f, 62.0f);
        glEnd();
    }
    /* row 2: stencil ops; start from 254 in the left half, 1 in the right, apply op three
     * times through write mask 0x7f (for INVERT) or 0xff, then show the low values */
    for (p = 0; p < 8; p++) {
        glViewport((p % 8) * 32, 128, 32, 64);
        glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
        glStencilMask(0xff);
        glStencilFunc(GL_ALWAYS, 254, 0xff);
        glStencilOp(GL_REPLACE, GL_REPLACE, GL_REPLACE);
        quad(0.0f, 0.0f, 32.0f, 64.0f, 0.0f);
        glStencilFunc(GL_ALWAYS, 1, 0xff);
        quad(32.0f, 0.0f, 64.0f, 64.0f, 0.0f);
        glStencilMask(ops[p] == GL_INVERT ? 0x7f : 0xff);
        glStencilFunc(GL_ALWAYS, 77, 0xff);
        glStencilOp(ops[p], ops[p], ops[p]);
        for (k = 0; k < 3; k++)
            quad(0.0f, 8.0f * (float)k, 64.0f, 64.0f, 0.0f);
        glStencilMask(0xff);
        glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
        glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
        for (k = 0; k < 8; k++) {
            static const int values[8] = {0, 1, 4, 77, 127, 128, 253, 255};
            glStencilFunc(GL_EQUAL, values[k], 0xff);
            glColor3f((float)k / 7.0f, 1.0f - (float)k / 7.0f, 0.5f);
            quad(0.0f, 0.0f, 64.0f, 64.0f, 0.0f);
        }
        glStencilFunc(GL_LESS, 128, 0xff); /* 128 < stored: the high values */
        glColor3f(1.0f, 1.0f, 1.0f);
        quad(0.0f, 56.0f, 64.0f, 64.0f, 0.0f);
    }
    /* row 3 left: outline; draw a disc-ish polygon writing 1, then a wide outline where != 1 */
    glViewport(0, 192, 128, 64);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0.0, 128.0, 0.0, 64.0, -1.0, 1.0);
    glMatrixMode(GL_MODELVIEW);
    glClear(GL_STENCIL_BUFFER_BIT);
    glStencilFunc(GL_ALWAYS, 1, 0xff);
    glStencilOp(GL_KEEP, GL_KEEP, GL_REPLACE);
    glColor3f(0.9f, 0.6f, 0.1f);
    glBegin(GL_POLYGON);
    for (k = 0; k < 12; k++) {
        float a = (float)k * 6.2831853f / 12.0f;
        glVertex2f(40.0f + 22.0f * __builtin_cosf(a), 32.0f + 22.0f * __builtin_sinf(a));
    }
    glEnd();
    glStencilFunc(GL_NOTEQUAL, 1, 0xff);
    glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
    glLineWidth(5.0f);
    glColor3f(1.0f, 1.0f, 1.0f);
    glBegin(GL_LINE_LOOP);
    for (k = 0; k < 12; k++) {
        float a = (float)k * 6.2831853f / 12.0f;
        glVertex2f(40.0f + 22.0f * __builtin_cosf(a), 32.0f + 22.0f * __builtin_sinf(a));
    }
    glEnd();
    glLineWidth(1.0f);
    /* row 3 right: shadow-volume style (z-fail): an occluder plane, a box volume */
    glViewport(128, 192, 128, 64);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-1.0, 1.0, -0.5, 0.5, 1.0, 10.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glEnable(GL_DEPTH_TEST);
    glClear(GL_STENCIL_BUFFER_BIT);
    glStencilFunc(GL_ALWAYS, 0, 0xff);
    glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
    glColor3f(0.3f, 0.7f, 0.3f);
    glBegin(GL_QUADS); /* receiver floor */
    glVertex3f(-3.0f, -0.8f, -2.0f); glVertex3f(3.0f, -0.8f, -2.0f);
    glVertex3f(3.0f, -0.8f, -9.0f); glVertex3f(-3.0f, -0.8f, -9.0f);
    glEnd();
    glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
    glDepthMask(GL_FALSE);
    glEnable(GL_CULL_FACE);
    for (k = 0; k < 2; k++) {
        glCullFace(k == 0 ? GL_FRONT : GL_BACK);
        glStencilOp(GL_KEEP, k == 0 ? GL_INCR_WRAP : GL_DECR_WRAP, GL_KEEP);
        glBegin(GL_QUADS); /* a box from y=-1.5 to 0, x -0.6..0.6, z -3..-5 */
        glVertex3f(-0.6f, -1.5f, -3.0f); glVertex3f(0.6f, -1.5f, -3.0f); glVertex3f(0.6f, 0.0f, -3.0f); glVertex3f(-0.6f, 0.0f, -3.0f);
        glVertex3f(0.6f, -1.5f, -5.0f); glVertex3f(-0.6f, -1.5f, -5.0f); glVertex3f(-0.6f, 0.0f, -5.0f); glVertex3f(0.6f, 0.0f, -5.0f);
        glVertex3f(-0.6f, -1.5f, -5.0f); glVertex3f(-0.6f, -1.5f, -3.0f); glVertex3f(-0.6f, 0.0f, -3.0f); glVertex3f(-0.6f, 0.0f, -5.0f);
        glVertex3f(0.6f, -1.5f, -3.0f); glVertex3f(0.6f, -1.5f, -5.0f); glVertex3f(0.6f, 0.0f, -5.0f); glVertex3f(0.6f, 0.0f, -3.0f);
        glVertex3f(-0.6f, 0.0f, -3.0f); glVertex3f(0.6f, 0.0f, -3.0f); glVertex3f(0.6f, 0.0f, -5.0f); glVertex3f(-0.6f, 0.0f, -5.0f);
        glVertex3f(-0.6f, -1.5f, -5.0f); glVertex3f(0.6f, -1.5f, -5.0f); glVertex3f(0.6f, -1.5f, -3.0f); glVertex3f(-0.6f, -1.5f, -3.0f);
        glEnd();
    }
    glDisable(GL_CULL_FACE);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glDepthMask(GL_TRUE);
    glDisable(GL_DEPTH_TEST);
    glStencilFunc(GL_NOTEQUAL, 0, 0xff);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0.0, 64.0, 0.0, 64.0, -1.0, 1.0);
    glMatrixMode(GL_MODELVIEW);
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    glColor4f(0.0f, 0.0f, 0.0f, 0.6f);
    quad(0.0f, 0.0f, 64.0f, 64.0f, 0.0f);
    glDisable(GL_BLEND);
    glDisable(GL_STENCIL_TEST);
    (void)show_stencil;
    glViewport(0, 0, SCENE_WIDTH, SCENE_HEIGHT);
}

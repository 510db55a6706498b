/* Extreme values at every entry point that takes numbers: NaN (both signs), +-inf, +-0,
 * denormals, +-FLT_MAX and the integer extremes, in every argument position, each followed
 * by drawing. Nothing may crash, hang or write outside the buffer (guard bytes around it are
 * checked), the context must stay usable, and NaN colours must come out as Mesa gives them
 * (0 for a NaN current colour unlit, 255 for a NaN lit colour), never as stray values. Then
 * OSMesaMakeCurrent with null buffers and absurd sizes, a destroyed current context, and a
 * context current on another thread. */
#define _POSIX_C_SOURCE 200809L
#include <GL/gl.h>
#include <GL/osmesa.h>
#include <float.h>
#include <limits.h>
#include <math.h>
#include <pthread.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "check.h"

#define W 32
#define H 24
#define GUARD 256
#define CANARY 0xA5

static unsigned char storage[GUARD + W * H * 4 + GUARD];
static unsigned char *const buf = storage + GUARD;

static float values[16];
static int nvalues;

static void init_values(void)
{
    uint32_t neg_nan_bits = 0xffc00000u;
    float neg_nan;
    memcpy(&neg_nan, &neg_nan_bits, sizeof neg_nan);
    nvalues = 0;
    values[nvalues++] = NAN;
    values[nvalues++] = neg_nan;
    values[nvalues++] = INFINITY;
    values[nvalues++] = -INFINITY;
    values[nvalues++] = 0.0f;
    values[nvalues++] = -0.0f;
    values[nvalues++] = 1e-45f;   /* smallest denormal */
    values[nvalues++] = -1e-40f;  /* a negative denormal */
    values[nvalues++] = FLT_MIN;
    values[nvalues++] = FLT_MAX;
    values[nvalues++] = -FLT_MAX;
    values[nvalues++] = 1e30f;
    values[nvalues++] = -1e7f;
    values[nvalues++] = 1.0f;
}

static void check_guards(void)
{
    int i, bad = 0;
    for (i = 0; i < GUARD; i++) {
        bad |= storage[i] != CANARY;
        bad |= storage[GUARD + W * H * 4 + i] != CANARY;
    }
    CHECK(!bad);
}

/* Any error code GL can return, never garbage. */
static void drain_errors(void)
{
    GLenum e;
    int n = 0;
    while ((e = glGetError()) != GL_NO_ERROR && n < 8) {
        CHECK(e == GL_INVALID_ENUM || e == GL_INVALID_VALUE || e == GL_INVALID_OPERATION ||
              e == GL_STACK_OVERFLOW || e == GL_STACK_UNDERFLOW || e == GL_OUT_OF_MEMORY);
        n++;
    }
    CHECK(n < 8);
}

static const GLenum light_pnames[] = { GL_AMBIENT, GL_DIFFUSE, GL_SPECULAR, GL_POSITION,
                                       GL_SPOT_DIRECTION, GL_SPOT_EXPONENT, GL_SPOT_CUTOFF,
                                       GL_CONSTANT_ATTENUATION, GL_LINEAR_ATTENUATION,
                                       GL_QUADRATIC_ATTENUATION };
static const GLenum material_pnames[] = { GL_AMBIENT, GL_DIFFUSE, GL_SPECULAR, GL_EMISSION,
                                          GL_SHININESS, GL_AMBIENT_AND_DIFFUSE,
                                          GL_COLOR_INDEXES };

/* Draw one of everything with the current state. */
static void draw_everything(float v)
{
    static const GLenum modes[] = { GL_POINTS, GL_LINES, GL_LINE_LOOP, GL_LINE_STRIP,
                                    GL_TRIANGLES, GL_TRIANGLE_STRIP, GL_TRIANGLE_FAN,
                                    GL_QUADS, GL_QUAD_STRIP, GL_POLYGON };
    size_t m;
    for (m = 0; m < sizeof modes / sizeof modes[0]; m++) {
        glBegin(modes[m]);
        glNormal3f(v, 0.0f, 1.0f);
        glColor4f(0.5f, v, 0.25f, 1.0f);
        glVertex2f(-0.8f, -0.7f);
        glVertex3f(v, 0.5f, 0.0f);
        glVertex4f(0.7f, 0.6f, 0.0f, v);
        glNormal3f(0.0f, 0.0f, v);
        glVertex2f(-0.5f, 0.8f);
        glVertex4f(v, v, v, v);
        glVertex2f(0.9f, -0.9f);
        glEnd();
    }
    glRectf(-0.5f, -0.5f, v, 0.5f);
    glRectf(v, v, v, v);
    glRectd(-1.0, v, 1.0, 0.5);
}

static void matrices(float v)
{
    int i, k;
    GLfloat m[16];
    GLdouble md[16];
    for (k = 0; k < 16; k++) {
        for (i = 0; i < 16; i++) {
            m[i] = (i % 5 == 0) ? 1.0f : 0.0f;
            md[i] = m[i];
        }
        m[k] = v;
        md[k] = (double)v;
        glMatrixMode((k & 1) ? GL_PROJECTION : GL_MODELVIEW);
        glLoadMatrixf(m);
        glMultMatrixf(m);
        glLoadTransposeMatrixf(m);
        glMultTransposeMatrixf(m);
        glMultMatrixd(md);
        glLoadTransposeMatrixd(md);
        glMultTransposeMatrixd(md);
        if (k % 4 == 0)
            draw_everything(0.3f);
        glLoadMatrixd(md);
        if (k % 4 == 1)
            draw_everything(v);
        glLoadIdentity();
    }
    glMatrixMode(GL_MODELVIEW);
    glTranslatef(v, 0.0f, 0.0f);
    glRotatef(v, 0.0f, 0.0f, 1.0f);
    glRotatef(30.0f, v, 1.0f, 0.0f);
    glScalef(v, 1.0f, v);
    draw_everything(0.2f);
    glLoadIdentity();
    glTranslated(0.0, (double)v, 0.0);
    glRotated((double)v, 1.0, 1.0, 1.0);
    glRotated(10.0, 0.0, 0.0, 0.0);
    glScaled(1.0, (double)v, 1.0);
    draw_everything(v);
    glLoadIdentity();
    glMatrixMode(GL_PROJECTION);
    glFrustum(v, 1.0, -1.0, 1.0, 0.1, 10.0);
    glFrustum(-1.0, 1.0, v, v, 0.1, 10.0);
    glFrustum(-1.0, 1.0, -1.0, 1.0, v, 10.0);
    glFrustum(-1.0, 1.0, -1.0, 1.0, 0.1, v);
    draw_everything(0.1f);
    glLoadIdentity();
    glOrtho(v, 1.0, -1.0, 1.0, -1.0, 1.0);
    glOrtho(-1.0, 1.0, -1.0, v, -1.0, 1.0);
    glOrtho(-1.0, 1.0, -1.0, 1.0, v, v);
    draw_everything(v);
    glLoadIdentity();
    glMatrixMode(GL_MODELVIEW);
    drain_errors();
}

static void lighting(float v)
{
    size_t p, k;
    GLfloat a[4];
    GLint ia[4];
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_LIGHT7);
    for (p = 0; p < sizeof light_pnames / sizeof light_pnames[0]; p++) {
        for (k = 0; k < 4; k++) {
            a[0] = a[1] = a[2] = 0.5f;
            a[3] = 1.0f;
            a[k] = v;
            glLightfv(GL_LIGHT0, light_pnames[p], a);
            glLightfv(GL_LIGHT7, light_pnames[p], a);
        }
        glLightf(GL_LIGHT0, light_pnames[p], v);
        glLighti(GL_LIGHT7, light_pnames[p], (GLint)(v > 0 ? INT_MAX : INT_MIN));
        ia[0] = INT_MIN; ia[1] = INT_MAX; ia[2] = 0; ia[3] = -1;
        glLightiv(GL_LIGHT7, light_pnames[p], ia);
    }
    drain_errors();
    draw_everything(v);
    for (p = 0; p < sizeof material_pnames / sizeof material_pnames[0]; p++) {
        for (k = 0; k < 4; k++) {
            a[0] = a[1] = a[2] = 0.5f;
            a[3] = 1.0f;
            a[k] = v;
            glMaterialfv(GL_FRONT_AND_BACK, material_pnames[p], a);
            glMaterialfv(GL_BACK, material_pnames[p], a);
        }
        glMaterialf(GL_FRONT, material_pnames[p], v);
        glMateriali(GL_FRONT, material_pnames[p], INT_MAX);
        ia[0] = INT_MIN; ia[1] = INT_MAX; ia[2] = 0; ia[3] = -1;
        glMaterialiv(GL_FRONT_AND_BACK, material_pnames[p], ia);
    }
    a[0] = v; a[1] = v; a[2] = 0.1f; a[3] = v;
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, a);
    glLightModelf(GL_LIGHT_MODEL_LOCAL_VIEWER, v);
    glLightModelf(GL_LIGHT_MODEL_TWO_SIDE, v);
    glLightModelf(GL_LIGHT_MODEL_COLOR_CONTROL, v);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, INT_MIN);
    ia[0] = INT_MAX; ia[1] = INT_MIN; ia[2] = 0; ia[3] = 1;
    glLightModeliv(GL_LIGHT_MODEL_AMBIENT, ia);
    drain_errors();
    glEnable(GL_NORMALIZE);
    draw_everything(v);
    glDisable(GL_NORMALIZE);
    glEnable(GL_RESCALE_NORMAL);
    glEnable(GL_COLOR_MATERIAL);
    glColor4f(v, v, 0.5f, v);
    draw_everything(v);
    glDisable(GL_COLOR_MATERIAL);
    glDisable(GL_RESCALE_NORMAL);
    glDisable(GL_LIGHTING);
    drain_errors();
}

static void attributes(float v)
{
    double d = (double)v;
    GLfloat f4[4];
    GLdouble d4[4];
    f4[0] = v; f4[1] = -v; f4[2] = v; f4[3] = v;
    d4[0] = d; d4[1] = -d; d4[2] = d; d4[3] = d;
    glBegin(GL_TRIANGLES);
    glColor3f(v, v, v); glColor4f(v, v, v, v); glColor3fv(f4); glColor4fv(f4);
    glColor3d(d, d, d); glColor4d(d, d, d, d); glColor3dv(d4); glColor4dv(d4);
    glColor4i(INT_MIN, INT_MAX, 0, -1); glColor4ui(UINT_MAX, 0, 1, UINT_MAX);
    glColor4s(SHRT_MIN, SHRT_MAX, 0, -1); glColor4b(-128, 127, 0, -1);
    glNormal3f(v, -v, v); glNormal3fv(f4); glNormal3d(d, d, -d); glNormal3dv(d4);
    glNormal3i(INT_MIN, INT_MAX, 0); glNormal3s(SHRT_MIN, SHRT_MAX, 1);
    glVertex2f(v, v); glVertex3fv(f4); glVertex4fv(f4);
    glVertex2d(d, 0.0); glVertex3d(0.0, d, 0.0); glVertex4d(0.0, 0.0, d, 1.0);
    glVertex2dv(d4); glVertex3dv(d4); glVertex4dv(d4);
    glVertex4i(INT_MIN, INT_MAX, INT_MIN, 1); glVertex4i(INT_MAX, INT_MAX, 0, INT_MIN);
    glVertex4i(0, 0, 0, 0);
    glVertex4s(SHRT_MIN, SHRT_MAX, 0, 1);
    glEnd();
    glRectfv(f4, f4 + 2);
    glRectdv(d4, d4 + 2);
    glRecti(INT_MIN, INT_MIN, INT_MAX, INT_MAX);
    drain_errors();
}

static void raster_state(float v)
{
    glClearColor(v, 0.5f, v, v);
    glClearDepth((double)v);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
    glDepthRange((double)v, 1.0);
    glDepthRange(0.0, (double)v);
    glEnable(GL_DEPTH_TEST);
    draw_everything(0.5f);
    glDepthRange(0.0, 1.0);
    glClearDepth(1.0);
    glDisable(GL_DEPTH_TEST);
    glLineWidth(v);
    glPointSize(v);
    draw_everything(v);
    glLineWidth(1.0f);
    glPointSize(1.0f);
    glPixelStoref(GL_PACK_ALIGNMENT, v);
    glPixelStoref(GL_UNPACK_ALIGNMENT, v);
    glPixelStorei(GL_PACK_ALIGNMENT, 4);
    glViewport(INT_MIN / 2, INT_MIN / 2, INT_MAX, INT_MAX);
    draw_everything(v);
    glViewport(INT_MAX - 5, INT_MAX - 5, INT_MAX, INT_MAX);
    draw_everything(0.5f);
    glViewport(-100000, -100000, 5, 5);
    draw_everything(0.5f);
    glScissor(INT_MIN / 2, INT_MIN / 2, INT_MAX, INT_MAX);
    glEnable(GL_SCISSOR_TEST);
    draw_everything(v);
    glScissor(INT_MAX - 1, INT_MAX - 1, INT_MAX, INT_MAX);
    glClear(GL_COLOR_BUFFER_BIT);
    glDisable(GL_SCISSOR_TEST);
    glViewport(0, 0, W, H);
    drain_errors();
    {
        GLfloat out[32];
        GLdouble dout[32];
        GLint iout[32];
        glGetFloatv(GL_COLOR_CLEAR_VALUE, out);
        glGetDoublev(GL_DEPTH_RANGE, dout);
        glGetIntegerv(GL_COLOR_CLEAR_VALUE, iout);
        glGetFloatv(GL_MODELVIEW_MATRIX, out);
        glGetIntegerv(GL_MODELVIEW_MATRIX, iout);
        glGetLightfv(GL_LIGHT0, GL_POSITION, out);
        glGetLightiv(GL_LIGHT0, GL_SPOT_CUTOFF, iout);
        glGetLightiv(GL_LIGHT0, GL_AMBIENT, iout);
        glGetMaterialiv(GL_FRONT, GL_EMISSION, iout);
        glGetMaterialfv(GL_BACK, GL_SHININESS, out);
    }
    drain_errors();
    glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
}

/* Reset everything that the storm touched and check a plain quad renders. */
static void reset_and_check(const char *what)
{
    unsigned char px[4] = { 0, 0, 0, 0 };
    (void)what;
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glViewport(0, 0, W, H);
    glDisable(GL_LIGHTING);
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_SCISSOR_TEST);
    glDisable(GL_COLOR_MATERIAL);
    glClearColor(0.0f, 0.0f, 1.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glColor4f(1.0f, 0.0f, 0.0f, 1.0f);
    glRectf(-0.5f, -0.5f, 0.5f, 0.5f);
    glFinish();
    CHECK(buf[(H / 2 * W + W / 2) * 4] == 255 && buf[(H / 2 * W + W / 2) * 4 + 2] == 0);
    CHECK(buf[0] == 0 && buf[2] == 255);
    glReadPixels(W / 2, H / 2, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px);
    CHECK(px[0] == 255 && px[1] == 0 && px[3] == 255);
    drain_errors();
    check_guards();
}

/* NaN colours reach the framebuffer as Mesa gives them, never as stray values. */
static void nan_colours(void)
{
    int i, stray = 0;
    GLfloat e[4];
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glColor4f(NAN, 0.5f, 0.5f, 1.0f); /* current colour, unlit: NaN -> 0 */
    glRectf(-1.0f, -1.0f, 1.0f, 1.0f);
    glFinish();
    for (i = 0; i < W * H; i++)
        stray |= buf[i * 4] != 0 || buf[i * 4 + 1] != 128;
    CHECK(!stray);
    glEnable(GL_LIGHTING); /* lit: a NaN emission saturates to 1 */
    e[0] = NAN; e[1] = 0.0f; e[2] = 0.0f; e[3] = 1.0f;
    glMaterialfv(GL_FRONT, GL_EMISSION, e);
    glClear(GL_COLOR_BUFFER_BIT);
    glRectf(-1.0f, -1.0f, 1.0f, 1.0f);
    glFinish();
    stray = 0;
    for (i = 0; i < W * H; i++)
        stray |= buf[i * 4] != 255;
    CHECK(!stray);
    e[0] = 0.0f;
    glMaterialfv(GL_FRONT, GL_EMISSION, e);
    glDisable(GL_LIGHTING);
    drain_errors();
}

static void make_current_abuse(OSMesaContext ctx)
{
    static unsigned char small[4 * 4 * 4];
    CHECK(OSMesaMakeCurrent(ctx, NULL, GL_UNSIGNED_BYTE, W, H) == GL_FALSE);
    CHECK(OSMesaMakeCurrent(ctx, small, GL_UNSIGNED_BYTE, 0, 4) == GL_FALSE);
    CHECK(OSMesaMakeCurrent(ctx, small, GL_UNSIGNED_BYTE, 4, -1) == GL_FALSE);
    CHECK(OSMesaMakeCurrent(ctx, small, GL_UNSIGNED_BYTE, INT_MIN, INT_MIN) == GL_FALSE);
    CHECK(OSMesaMakeCurrent(ctx, small, GL_UNSIGNED_BYTE, INT_MAX, INT_MAX) == GL_FALSE);
    CHECK(OSMesaMakeCurrent(ctx, small, GL_UNSIGNED_BYTE, 16385, 1) == GL_FALSE);
    CHECK(OSMesaMakeCurrent(ctx, small, GL_UNSIGNED_BYTE, 1, 1 << 20) == GL_FALSE);
    CHECK(OSMesaMakeCurrent(ctx, small, 0x7fff, 4, 4) == GL_FALSE);
    CHECK(OSMesaMakeCurrent(NULL, small, GL_UNSIGNED_BYTE, 4, 4) == GL_FALSE);
    /* After the failures the original binding still draws into the guarded buffer. */
    CHECK(OSMesaMakeCurrent(ctx, buf, GL_UNSIGNED_BYTE, W, H) == GL_TRUE);
    reset_and_check("after MakeCurrent abuse");
    {
        OSMesaContext odd = OSMesaCreateContextExt(OSMESA_RGBA, -5, 1000, INT_MAX, NULL);
        if (odd)
            OSMesaDestroyContext(odd);
        odd = OSMesaCreateContextExt(0x7fff, 24, 8, 0, NULL);
        CHECK(odd == NULL);
        CHECK(OSMesaGetCurrentContext() == ctx);
    }
}

struct thread_arg {
    OSMesaContext shared;
    int make_current_refused;
    int own_rendered;
};

/* Another thread: the main thread's context cannot become current here, GL calls without
 * a current context are no-ops, and a context of its own renders while the main one does. */
static void *other_thread(void *p)
{
    struct thread_arg *arg = (struct thread_arg *)p;
    static unsigned char tbuf[8 * 8 * 4];
    OSMesaContext own;
    arg->make_current_refused =
        OSMesaMakeCurrent(arg->shared, tbuf, GL_UNSIGNED_BYTE, 8, 8) == GL_FALSE;
    glClearColor(NAN, 1.0f, 1.0f, 1.0f); /* no current context here: ignored */
    glClear(GL_COLOR_BUFFER_BIT);
    glFinish();
    own = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, NULL);
    if (own && OSMesaMakeCurrent(own, tbuf, GL_UNSIGNED_BYTE, 8, 8)) {
        glClearColor(0.0f, 1.0f, 0.0f, 1.0f);
        glClear(GL_COLOR_BUFFER_BIT);
        glFinish();
        arg->own_rendered = tbuf[1] == 255 && tbuf[0] == 0;
        OSMesaMakeCurrent(NULL, NULL, 0, 0, 0);
    }
    if (own)
        OSMesaDestroyContext(own);
    return NULL;
}

static void threads(OSMesaContext ctx)
{
    pthread_t t;
    struct thread_arg arg;
    arg.shared = ctx;
    arg.make_current_refused = 0;
    arg.own_rendered = 0;
    CHECK(pthread_create(&t, NULL, other_thread, &arg) == 0);
    CHECK(pthread_join(t, NULL) == 0);
    CHECK(arg.make_current_refused);
    CHECK(arg.own_rendered);
    reset_and_check("after the other thread");
}

int main(void)
{
    OSMesaContext ctx;
    int i;
    memset(storage, CANARY, sizeof storage);
    init_values();
    ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, NULL);
    CHECK(ctx != NULL);
    if (!ctx)
        return check_summary();
    CHECK(OSMesaMakeCurrent(ctx, buf, GL_UNSIGNED_BYTE, W, H) == GL_TRUE);
    for (i = 0; i < nvalues; i++) {
        float v = values[i];
        matrices(v);
        lighting(v);
        attributes(v);
        raster_state(v);
        glFinish();
        check_guards();
        reset_and_check("after a value");
    }
    nan_colours();
    make_current_abuse(ctx);
    threads(ctx);

    /* Destroying the current context unbinds it; later calls are no-ops. */
    OSMesaDestroyContext(ctx);
    CHECK(OSMesaGetCurrentContext() == NULL);
    glClearColor(1.0f, 1.0f, 1.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glRectf(-1.0f, -1.0f, 1.0f, 1.0f);
    glFinish();
    CHECK(glGetError() == GL_NO_ERROR);
    CHECK(OSMesaMakeCurrent(NULL, NULL, 0, 0, 0) == GL_TRUE);
    check_guards();
    return check_summary();
}

/* Every core entry point with bad enums, bad values, null pointers, calls between
 * glBegin/glEnd and without a current context: each must record the GL error the spec
 * names (or, for null pointers, GL_INVALID_VALUE where Mesa would crash) and leave the
 * state as it was. */
#include <GL/gl.h>
#include <GL/osmesa.h>
#include <stdlib.h>
#include <string.h>

#include "check.h"

#define BAD_ENUM 0x7fff

static GLint get_int(GLenum pname)
{
    GLint v = -12345;
    glGetIntegerv(pname, &v);
    return v;
}

static void bad_enums(void)
{
    GLint before;
    glEnable(BAD_ENUM);
    CHECK_ERROR(GL_INVALID_ENUM);
    glDisable(BAD_ENUM);
    CHECK_ERROR(GL_INVALID_ENUM);
    CHECK(glIsEnabled(BAD_ENUM) == GL_FALSE);
    CHECK_ERROR(GL_INVALID_ENUM);

    before = get_int(GL_MATRIX_MODE);
    glMatrixMode(BAD_ENUM);
    CHECK_ERROR(GL_INVALID_ENUM);
    CHECK(get_int(GL_MATRIX_MODE) == before);

    glDepthFunc(BAD_ENUM);
    CHECK_ERROR(GL_INVALID_ENUM);
    CHECK(get_int(GL_DEPTH_FUNC) == GL_LESS);

    glCullFace(BAD_ENUM);
    CHECK_ERROR(GL_INVALID_ENUM);
    CHECK(get_int(GL_CULL_FACE_MODE) == GL_BACK);

    glFrontFace(BAD_ENUM);
    CHECK_ERROR(GL_INVALID_ENUM);
    CHECK(get_int(GL_FRONT_FACE) == GL_CCW);

    glPolygonMode(BAD_ENUM, GL_LINE);
    CHECK_ERROR(GL_INVALID_ENUM);
    glPolygonMode(GL_FRONT, BAD_ENUM);
    CHECK_ERROR(GL_INVALID_ENUM);
    {
        GLint modes[2] = { 0, 0 };
        glGetIntegerv(GL_POLYGON_MODE, modes);
        CHECK(modes[0] == GL_FILL && modes[1] == GL_FILL);
    }

    glShadeModel(BAD_ENUM);
    CHECK_ERROR(GL_INVALID_ENUM);
    CHECK(get_int(GL_SHADE_MODEL) == GL_SMOOTH);

    glHint(BAD_ENUM, GL_NICEST);
    CHECK_ERROR(GL_INVALID_ENUM);
    glHint(GL_PERSPECTIVE_CORRECTION_HINT, BAD_ENUM);
    CHECK_ERROR(GL_INVALID_ENUM);
    CHECK(get_int(GL_PERSPECTIVE_CORRECTION_HINT) == GL_DONT_CARE);

    glPixelStorei(BAD_ENUM, 1);
    CHECK_ERROR(GL_INVALID_ENUM);

    glBegin(BAD_ENUM);
    CHECK_ERROR(GL_INVALID_ENUM);
    glEnd(); /* not inside a glBegin: INVALID_OPERATION */
    CHECK_ERROR(GL_INVALID_OPERATION);

    CHECK(glGetString(BAD_ENUM) == NULL);
    CHECK_ERROR(GL_INVALID_ENUM);

    {
        GLint sentinel = 77;
        GLfloat fsentinel = 77.0f;
        GLdouble dsentinel = 77.0;
        GLboolean bsentinel = 77;
        glGetIntegerv(BAD_ENUM, &sentinel);
        CHECK_ERROR(GL_INVALID_ENUM);
        CHECK(sentinel == 77);
        glGetFloatv(BAD_ENUM, &fsentinel);
        CHECK_ERROR(GL_INVALID_ENUM);
        CHECK(fsentinel == 77.0f);
        glGetDoublev(BAD_ENUM, &dsentinel);
        CHECK_ERROR(GL_INVALID_ENUM);
        CHECK(dsentinel == 77.0);
        glGetBooleanv(BAD_ENUM, &bsentinel);
        CHECK_ERROR(GL_INVALID_ENUM);
        CHECK(bsentinel == 77);
    }

    {
        unsigned char pixel[4] = { 9, 9, 9, 9 };
        glReadPixels(0, 0, 1, 1, BAD_ENUM, GL_UNSIGNED_BYTE, pixel);
        CHECK_ERROR(GL_INVALID_ENUM);
        glReadPixels(0, 0, 1, 1, GL_RGBA, BAD_ENUM, pixel);
        CHECK_ERROR(GL_INVALID_ENUM);
        CHECK(pixel[0] == 9);
    }
}

static void bad_values(void)
{
    GLint viewport[4];
    GLfloat width;
    glGetIntegerv(GL_VIEWPORT, viewport);
    glViewport(0, 0, -1, 10);
    CHECK_ERROR(GL_INVALID_VALUE);
    {
        GLint now[4];
        glGetIntegerv(GL_VIEWPORT, now);
        CHECK(memcmp(now, viewport, sizeof now) == 0);
    }
    glScissor(0, 0, 10, -1);
    CHECK_ERROR(GL_INVALID_VALUE);

    glLineWidth(0.0f);
    CHECK_ERROR(GL_INVALID_VALUE);
    glLineWidth(-2.0f);
    CHECK_ERROR(GL_INVALID_VALUE);
    glGetFloatv(GL_LINE_WIDTH, &width);
    CHECK(width == 1.0f);
    glPointSize(0.0f);
    CHECK_ERROR(GL_INVALID_VALUE);
    glGetFloatv(GL_POINT_SIZE, &width);
    CHECK(width == 1.0f);

    glPixelStorei(GL_PACK_ALIGNMENT, 3);
    CHECK_ERROR(GL_INVALID_VALUE);
    CHECK(get_int(GL_PACK_ALIGNMENT) == 4);
    glPixelStorei(GL_UNPACK_ROW_LENGTH, -1);
    CHECK_ERROR(GL_INVALID_VALUE);

    glClear(0x80000000u);
    CHECK_ERROR(GL_INVALID_VALUE);

    glMatrixMode(GL_PROJECTION);
    glFrustum(-1, 1, -1, 1, 0.0, 10.0); /* near must be positive */
    CHECK_ERROR(GL_INVALID_VALUE);
    glFrustum(-1, 1, -1, 1, 1.0, 1.0);
    CHECK_ERROR(GL_INVALID_VALUE);
    glOrtho(1, 1, -1, 1, -1, 1);
    CHECK_ERROR(GL_INVALID_VALUE);
    {
        GLfloat m[16];
        int i, identity = 1;
        glGetFloatv(GL_PROJECTION_MATRIX, m);
        for (i = 0; i < 16; i++)
            identity &= m[i] == ((i % 5 == 0) ? 1.0f : 0.0f);
        CHECK(identity);
    }
    glMatrixMode(GL_MODELVIEW);

    {
        unsigned char pixel[4] = { 9, 9, 9, 9 };
        glReadPixels(0, 0, -1, 1, GL_RGBA, GL_UNSIGNED_BYTE, pixel);
        CHECK_ERROR(GL_INVALID_VALUE);
    }
}

static void stacks(void)
{
    int i;
    GLint max_depth = get_int(GL_MAX_MODELVIEW_STACK_DEPTH);
    CHECK(max_depth >= 32);
    glPopMatrix();
    CHECK_ERROR(GL_STACK_UNDERFLOW);
    CHECK(get_int(GL_MODELVIEW_STACK_DEPTH) == 1);
    for (i = 1; i < max_depth; i++)
        glPushMatrix();
    CHECK(glGetError() == GL_NO_ERROR);
    CHECK(get_int(GL_MODELVIEW_STACK_DEPTH) == max_depth);
    glPushMatrix();
    CHECK_ERROR(GL_STACK_OVERFLOW);
    CHECK(get_int(GL_MODELVIEW_STACK_DEPTH) == max_depth);
    for (i = 1; i < max_depth; i++)
        glPopMatrix();
    CHECK(get_int(GL_MODELVIEW_STACK_DEPTH) == 1);

    glMatrixMode(GL_PROJECTION);
    glPopMatrix();
    CHECK_ERROR(GL_STACK_UNDERFLOW);
    glMatrixMode(GL_MODELVIEW);
}

static void null_pointers(void)
{
    glVertex3fv(NULL);
    CHECK_ERROR(GL_INVALID_VALUE);
    glColor4fv(NULL);
    CHECK_ERROR(GL_INVALID_VALUE);
    glColor3ubv(NULL);
    CHECK_ERROR(GL_INVALID_VALUE);
    glNormal3fv(NULL);
    CHECK_ERROR(GL_INVALID_VALUE);
    glRectfv(NULL, NULL);
    CHECK_ERROR(GL_INVALID_VALUE);
    glLoadMatrixf(NULL);
    CHECK_ERROR(GL_INVALID_VALUE);
    glMultMatrixd(NULL);
    CHECK_ERROR(GL_INVALID_VALUE);
    glLoadTransposeMatrixf(NULL);
    CHECK_ERROR(GL_INVALID_VALUE);
    glGetIntegerv(GL_VIEWPORT, NULL);
    CHECK_ERROR(GL_INVALID_VALUE);
    glGetFloatv(GL_MODELVIEW_MATRIX, NULL);
    CHECK_ERROR(GL_INVALID_VALUE);
    glGetBooleanv(GL_DEPTH_TEST, NULL);
    CHECK_ERROR(GL_INVALID_VALUE);
    glGetDoublev(GL_DEPTH_RANGE, NULL);
    CHECK_ERROR(GL_INVALID_VALUE);
    glReadPixels(0, 0, 2, 2, GL_RGBA, GL_UNSIGNED_BYTE, NULL);
    CHECK_ERROR(GL_INVALID_VALUE);
    {
        GLfloat m[16];
        int i, identity = 1;
        glGetFloatv(GL_MODELVIEW_MATRIX, m);
        for (i = 0; i < 16; i++)
            identity &= m[i] == ((i % 5 == 0) ? 1.0f : 0.0f);
        CHECK(identity);
    }
    CHECK(OSMesaGetProcAddress(NULL) == NULL);
    CHECK(OSMesaGetProcAddress("glNoSuchFunction") == NULL);
    CHECK(OSMesaGetProcAddress("glClear") != NULL);
    CHECK(OSMesaGetProcAddress("OSMesaMakeCurrent") != NULL);
    CHECK(OSMesaGetProcAddress("malloc") == NULL);
}

/* Every core command that is not an attribute or vertex call, with valid arguments. */
#define FOR_EACH_STATE_COMMAND(X) \
    X(glEnable(GL_DEPTH_TEST)) \
    X(glDisable(GL_DEPTH_TEST)) \
    X((void)glIsEnabled(GL_DEPTH_TEST)) \
    X((void)glGetString(GL_VENDOR)) \
    X(glHint(GL_FOG_HINT, GL_NICEST)) \
    X(glFlush()) \
    X(glFinish()) \
    X(glPixelStorei(GL_PACK_ALIGNMENT, 1)) \
    X(glPixelStoref(GL_PACK_ALIGNMENT, 1.0f)) \
    X(glGetBooleanv(GL_DEPTH_TEST, b)) \
    X(glGetIntegerv(GL_VIEWPORT, i)) \
    X(glGetFloatv(GL_MODELVIEW_MATRIX, f)) \
    X(glGetDoublev(GL_DEPTH_RANGE, d)) \
    X(glViewport(0, 0, 1, 1)) \
    X(glDepthRange(0.25, 0.75)) \
    X(glClearColor(1, 1, 1, 1)) \
    X(glClearDepth(0.5)) \
    X(glClearStencil(3)) \
    X(glClear(GL_COLOR_BUFFER_BIT)) \
    X(glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE)) \
    X(glDepthMask(GL_FALSE)) \
    X(glDepthFunc(GL_ALWAYS)) \
    X(glStencilMask(0)) \
    X(glScissor(1, 1, 2, 2)) \
    X(glReadPixels(0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px)) \
    X(glMatrixMode(GL_PROJECTION)) \
    X(glLoadIdentity()) \
    X(glLoadMatrixf(f)) \
    X(glLoadMatrixd(d)) \
    X(glMultMatrixf(f)) \
    X(glMultMatrixd(d)) \
    X(glLoadTransposeMatrixf(f)) \
    X(glLoadTransposeMatrixd(d)) \
    X(glMultTransposeMatrixf(f)) \
    X(glMultTransposeMatrixd(d)) \
    X(glPushMatrix()) \
    X(glPopMatrix()) \
    X(glTranslatef(1, 2, 3)) \
    X(glTranslated(1, 2, 3)) \
    X(glRotatef(30, 0, 0, 1)) \
    X(glRotated(30, 0, 0, 1)) \
    X(glScalef(2, 2, 2)) \
    X(glScaled(2, 2, 2)) \
    X(glFrustum(-1, 1, -1, 1, 1, 10)) \
    X(glOrtho(-1, 1, -1, 1, -1, 1)) \
    X(glFrontFace(GL_CW)) \
    X(glCullFace(GL_FRONT)) \
    X(glPolygonMode(GL_FRONT_AND_BACK, GL_LINE)) \
    X(glShadeModel(GL_FLAT)) \
    X(glLineWidth(2)) \
    X(glPointSize(2)) \
    X(glRectf(0, 0, 1, 1)) \
    X(glRecti(0, 0, 1, 1)) \
    X(glRects(0, 0, 1, 1)) \
    X(glRectd(0, 0, 1, 1)) \
    X(glRectfv(f, f)) \
    X(glRectiv(i, i)) \
    X(glRectsv(sh, sh)) \
    X(glRectdv(d, d))

/* Each state command between glBegin and glEnd is GL_INVALID_OPERATION, one at a time. */
static void each_command_inside_begin_end(void)
{
    GLboolean b[16];
    GLint i[16] = { 0 };
    GLfloat f[16] = { 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1 };
    GLdouble d[16] = { 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1 };
    GLshort sh[4] = { 0, 0, 1, 1 };
    unsigned char px[4];
    GLint depth_before = get_int(GL_DEPTH_FUNC);
#define INSIDE(call)                             \
    glBegin(GL_POINTS);                          \
    call;                                        \
    glEnd();                                     \
    CHECK_ERROR(GL_INVALID_OPERATION);
    FOR_EACH_STATE_COMMAND(INSIDE)
#undef INSIDE
    CHECK(get_int(GL_DEPTH_FUNC) == depth_before);
    CHECK(get_int(GL_MATRIX_MODE) == GL_MODELVIEW);
    CHECK(get_int(GL_SHADE_MODEL) == GL_SMOOTH);
    (void)b;
    (void)i;
}

/* Without a current context every command is a no-op and nothing crashes. */
static void each_command_without_context(void)
{
    GLboolean b[16];
    GLint i[16] = { 0 };
    GLfloat f[16] = { 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1 };
    GLdouble d[16] = { 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1 };
    GLshort sh[4] = { 0, 0, 1, 1 };
    unsigned char px[4] = { 7, 7, 7, 7 };
#define PLAIN(call) call;
    FOR_EACH_STATE_COMMAND(PLAIN)
#undef PLAIN
    glBegin(GL_TRIANGLES);
    glColor4f(1, 0, 0, 1);
    glNormal3f(0, 0, 1);
    glVertex3f(0, 0, 0);
    glEnd();
    CHECK(px[0] == 7);
    (void)b;
}

/* Commands not allowed between glBegin and glEnd: GL_INVALID_OPERATION, nothing changes. */
static void inside_begin_end(void)
{
    GLint value;
    glBegin(GL_TRIANGLES);
    glEnable(GL_DEPTH_TEST);
    glBegin(GL_POINTS);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glPushMatrix();
    glTranslatef(1, 2, 3);
    glViewport(0, 0, 1, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glDepthFunc(GL_ALWAYS);
    glShadeModel(GL_FLAT);
    glCullFace(GL_FRONT);
    glLineWidth(3.0f);
    glRectf(0, 0, 1, 1);
    glFinish();
    glGetIntegerv(GL_VIEWPORT, &value);
    /* Allowed inside: attribute calls. */
    glColor3f(1, 0, 0);
    glNormal3f(0, 1, 0);
    glVertex2f(0, 0);
    glEnd();
    /* Only the first error is kept. */
    CHECK_ERROR(GL_INVALID_OPERATION);
    CHECK(glIsEnabled(GL_DEPTH_TEST) == GL_FALSE);
    CHECK(get_int(GL_MATRIX_MODE) == GL_MODELVIEW);
    CHECK(get_int(GL_DEPTH_FUNC) == GL_LESS);
    CHECK(get_int(GL_SHADE_MODEL) == GL_SMOOTH);
    CHECK(get_int(GL_CULL_FACE_MODE) == GL_BACK);
    CHECK(get_int(GL_PROJECTION_STACK_DEPTH) == 1);
    {
        GLfloat color[4];
        glGetFloatv(GL_CURRENT_COLOR, color);
        CHECK(color[0] == 1.0f && color[1] == 0.0f && color[2] == 0.0f);
    }

    /* glGetError itself is not allowed inside: it returns 0 and records the error. */
    glBegin(GL_LINES);
    CHECK(glGetError() == GL_NO_ERROR);
    glEnd();
    CHECK_ERROR(GL_INVALID_OPERATION);
}

static void no_context(void)
{
    GLint v = 5;
    OSMesaMakeCurrent(NULL, NULL, 0, 0, 0);
    CHECK(OSMesaGetCurrentContext() == NULL);
    each_command_without_context();
    /* Every call is a no-op: no crash, nothing recorded anywhere. */
    glEnable(BAD_ENUM);
    glClear(GL_COLOR_BUFFER_BIT);
    glBegin(GL_TRIANGLES);
    glVertex3f(0, 0, 0);
    glEnd();
    glGetIntegerv(GL_VIEWPORT, &v);
    CHECK(v == 5);
    CHECK(glGetError() == GL_NO_ERROR);
    CHECK(glGetString(GL_VENDOR) == NULL);
    CHECK(glIsEnabled(GL_DITHER) == GL_FALSE);
    glFinish();
    glVertex3fv(NULL);
    glLoadMatrixf(NULL);
    glReadPixels(0, 0, 4, 4, GL_RGBA, GL_UNSIGNED_BYTE, NULL);
}

static void osmesa_bad_input(unsigned char *buffer)
{
    OSMesaContext ctx;
    CHECK(OSMesaCreateContextExt(OSMESA_COLOR_INDEX, 24, 8, 0, NULL) == NULL);
    CHECK(OSMesaCreateContext(0x7777, NULL) == NULL);
    ctx = OSMesaCreateContext(OSMESA_RGBA, NULL);
    CHECK(ctx != NULL);
    CHECK(OSMesaMakeCurrent(ctx, NULL, GL_UNSIGNED_BYTE, 4, 4) == GL_FALSE);
    CHECK(OSMesaMakeCurrent(NULL, buffer, GL_UNSIGNED_BYTE, 4, 4) == GL_FALSE);
    CHECK(OSMesaMakeCurrent(ctx, buffer, GL_UNSIGNED_BYTE, 0, 4) == GL_FALSE);
    CHECK(OSMesaMakeCurrent(ctx, buffer, GL_UNSIGNED_BYTE, 4, -4) == GL_FALSE);
    CHECK(OSMesaMakeCurrent(ctx, buffer, GL_UNSIGNED_BYTE, 1 << 30, 1 << 30) == GL_FALSE);
    CHECK(OSMesaMakeCurrent(ctx, buffer, GL_FLOAT, 4, 4) == GL_FALSE);
    CHECK(OSMesaMakeCurrent(ctx, buffer, GL_UNSIGNED_BYTE, 4, 4) == GL_TRUE);
    CHECK(OSMesaGetCurrentContext() == ctx);
    {
        GLint w = 0, h = 0, bytes = 0;
        void *depth = NULL;
        CHECK(OSMesaGetDepthBuffer(ctx, &w, &h, &bytes, &depth) == GL_TRUE);
        CHECK(w == 4 && h == 4 && bytes == 4 && depth != NULL);
        CHECK(OSMesaGetDepthBuffer(NULL, &w, &h, &bytes, &depth) == GL_FALSE);
        CHECK(OSMesaGetColorBuffer(ctx, NULL, NULL, NULL, NULL) == GL_TRUE);
    }
    OSMesaGetIntegerv(OSMESA_WIDTH, NULL);
    OSMesaPixelStore(0x7777, 1);
    CHECK_ERROR(GL_INVALID_ENUM);
    OSMesaDestroyContext(ctx); /* destroying the current context unbinds it */
    CHECK(OSMesaGetCurrentContext() == NULL);
    glClear(GL_COLOR_BUFFER_BIT);
    OSMesaDestroyContext(NULL);
}

int main(void)
{
    unsigned char *buffer = calloc(64 * 64 * 4, 1);
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, NULL);
    CHECK(ctx != NULL);
    CHECK(OSMesaMakeCurrent(ctx, buffer, GL_UNSIGNED_BYTE, 64, 64));
    CHECK(glGetError() == GL_NO_ERROR);

    bad_enums();
    bad_values();
    stacks();
    null_pointers();
    inside_begin_end();
    each_command_inside_begin_end();
    no_context();

    /* The context survives being unbound with its state intact. */
    CHECK(OSMesaMakeCurrent(ctx, buffer, GL_UNSIGNED_BYTE, 64, 64));
    CHECK(glGetError() == GL_NO_ERROR);
    CHECK(get_int(GL_DEPTH_FUNC) == GL_LESS);

    osmesa_bad_input(buffer);
    OSMesaDestroyContext(ctx);
    free(buffer);
    return check_summary();
}

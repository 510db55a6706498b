/* The fragment state and the draw and read buffers under glPushAttrib/glPopAttrib (each value
 * in its GL 1.5 attribute group, table 6.x) and under glNewList(GL_COMPILE) (compiled, not
 * run; the queries run at once), as Mesa 22.3 gives them. */
#define GL_GLEXT_PROTOTYPES
#include <GL/gl.h>
#include <GL/osmesa.h>
#include <string.h>
#include "check.h"

/* GL 2.0 names of the separate blend equations (not in every gl.h). */
#ifndef GL_BLEND_EQUATION_RGB
#define GL_BLEND_EQUATION_RGB 0x8009
#endif
#ifndef GL_BLEND_EQUATION_ALPHA
#define GL_BLEND_EQUATION_ALPHA 0x883D
#endif

static GLint geti(GLenum pname)
{
    GLint v = -12345;
    glGetIntegerv(pname, &v);
    return v;
}

static GLfloat getf(GLenum pname)
{
    GLfloat v[4] = { -1.0f, -1.0f, -1.0f, -1.0f };
    glGetFloatv(pname, v);
    return v[0];
}

/* Set every value this test looks at to a non-default one. */
static void set_all(void)
{
    static const GLfloat fog_color[4] = { 0.5f, 0.25f, 0.75f, 1.0f };
    static const GLdouble plane[4] = { 1.0, 2.0, 3.0, 4.0 };
    static GLubyte stipple[128];
    memset(stipple, 0x5A, sizeof stipple);
    glFogi(GL_FOG_MODE, GL_LINEAR);
    glFogf(GL_FOG_DENSITY, 2.0f);
    glFogf(GL_FOG_START, 3.0f);
    glFogf(GL_FOG_END, 4.0f);
    glFogfv(GL_FOG_COLOR, fog_color);
    glAlphaFunc(GL_LESS, 0.5f);
    glBlendFuncSeparate(GL_SRC_ALPHA, GL_DST_COLOR, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
    glBlendEquationSeparate(GL_FUNC_SUBTRACT, GL_MAX);
    glBlendColor(0.25f, 0.5f, 0.75f, 1.0f);
    glLogicOp(GL_XOR);
    glStencilFunc(GL_EQUAL, 3, 0x0fu);
    glStencilOp(GL_INCR, GL_DECR, GL_INVERT);
    glStencilMask(0x3u);
    glClearStencil(2);
    glPolygonOffset(1.5f, 2.5f);
    glPolygonStipple(stipple);
    glLineStipple(3, 0xF0F0);
    glClipPlane(GL_CLIP_PLANE2, plane);
    glEnable(GL_CLIP_PLANE2);
    glDrawBuffer(GL_BACK);
    glReadBuffer(GL_BACK_LEFT);
}

/* Whether every value is as set_all leaves it (`set`) or at its initial value. */
static int fog_is(int set)
{
    return geti(GL_FOG_MODE) == (set ? GL_LINEAR : GL_EXP) && getf(GL_FOG_DENSITY) == (set ? 2.0f : 1.0f) &&
           getf(GL_FOG_START) == (set ? 3.0f : 0.0f) && getf(GL_FOG_END) == (set ? 4.0f : 1.0f);
}

static int color_buffer_is(int set)
{
    GLfloat c[4];
    glGetFloatv(GL_BLEND_COLOR, c);
    return geti(GL_ALPHA_TEST_FUNC) == (set ? GL_LESS : GL_ALWAYS) &&
           getf(GL_ALPHA_TEST_REF) == (set ? 0.5f : 0.0f) &&
           geti(GL_BLEND_SRC_RGB) == (set ? GL_SRC_ALPHA : GL_ONE) &&
           geti(GL_BLEND_DST_RGB) == (set ? GL_DST_COLOR : GL_ZERO) &&
           geti(GL_BLEND_SRC_ALPHA) == GL_ONE &&
           geti(GL_BLEND_DST_ALPHA) == (set ? GL_ONE_MINUS_SRC_ALPHA : GL_ZERO) &&
           geti(GL_BLEND_EQUATION_RGB) == (set ? GL_FUNC_SUBTRACT : GL_FUNC_ADD) &&
           geti(GL_BLEND_EQUATION_ALPHA) == (set ? GL_MAX : GL_FUNC_ADD) &&
           c[1] == (set ? 0.5f : 0.0f) && geti(GL_LOGIC_OP_MODE) == (set ? GL_XOR : GL_COPY) &&
           geti(GL_DRAW_BUFFER) == (set ? GL_BACK : GL_FRONT);
}

static int stencil_is(int set)
{
    return geti(GL_STENCIL_FUNC) == (set ? GL_EQUAL : GL_ALWAYS) && geti(GL_STENCIL_REF) == (set ? 3 : 0) &&
           geti(GL_STENCIL_VALUE_MASK) == (set ? 0x0f : 0xff) &&
           geti(GL_STENCIL_FAIL) == (set ? GL_INCR : GL_KEEP) &&
           geti(GL_STENCIL_PASS_DEPTH_FAIL) == (set ? GL_DECR : GL_KEEP) &&
           geti(GL_STENCIL_PASS_DEPTH_PASS) == (set ? GL_INVERT : GL_KEEP) &&
           geti(GL_STENCIL_WRITEMASK) == (set ? 0x3 : 0xff) && geti(GL_STENCIL_CLEAR_VALUE) == (set ? 2 : 0);
}

static int polygon_is(int set)
{
    return getf(GL_POLYGON_OFFSET_FACTOR) == (set ? 1.5f : 0.0f) &&
           getf(GL_POLYGON_OFFSET_UNITS) == (set ? 2.5f : 0.0f);
}

static int stipple_is(int set)
{
    GLubyte mask[128];
    int i;
    memset(mask, 0, sizeof mask);
    glGetPolygonStipple(mask);
    for (i = 0; i < 128; i++)
        if (mask[i] != (set ? 0x5A : 0xFF))
            return 0;
    return 1;
}

static int line_is(int set)
{
    return geti(GL_LINE_STIPPLE_PATTERN) == (set ? 0xF0F0 : 0xFFFF) &&
           geti(GL_LINE_STIPPLE_REPEAT) == (set ? 3 : 1);
}

static int transform_is(int set)
{
    GLdouble eq[4] = { -1.0, -1.0, -1.0, -1.0 };
    glGetClipPlane(GL_CLIP_PLANE2, eq);
    return (set ? eq[0] == 1.0 && eq[3] == 4.0 : eq[0] == 0.0 && eq[3] == 0.0) &&
           glIsEnabled(GL_CLIP_PLANE2) == (set ? GL_TRUE : GL_FALSE);
}

static int read_buffer_is(int set)
{
    return geti(GL_READ_BUFFER) == (set ? GL_BACK_LEFT : GL_FRONT);
}

static int all_are(int set)
{
    return fog_is(set) && color_buffer_is(set) && stencil_is(set) && polygon_is(set) && stipple_is(set) &&
           line_is(set) && transform_is(set) && read_buffer_is(set);
}

/* Set every value back to its initial one (explicitly: Mesa's glPopAttrib restores only the
 * groups changed since the matching glPushAttrib, and forgets the changes made inside a
 * nested push/pop to groups the inner mask does not hold). */
static void reset_all(void)
{
    static const GLfloat black[4] = { 0.0f, 0.0f, 0.0f, 0.0f };
    static const GLdouble zero[4] = { 0.0, 0.0, 0.0, 0.0 };
    static GLubyte ones[128];
    memset(ones, 0xFF, sizeof ones);
    glFogi(GL_FOG_MODE, GL_EXP);
    glFogf(GL_FOG_DENSITY, 1.0f);
    glFogf(GL_FOG_START, 0.0f);
    glFogf(GL_FOG_END, 1.0f);
    glFogfv(GL_FOG_COLOR, black);
    glAlphaFunc(GL_ALWAYS, 0.0f);
    glBlendFunc(GL_ONE, GL_ZERO);
    glBlendEquation(GL_FUNC_ADD);
    glBlendColor(0.0f, 0.0f, 0.0f, 0.0f);
    glLogicOp(GL_COPY);
    glStencilFunc(GL_ALWAYS, 0, 0xffu);
    glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
    glStencilMask(0xffu);
    glClearStencil(0);
    glPolygonOffset(0.0f, 0.0f);
    glPolygonStipple(ones);
    glLineStipple(1, 0xFFFF);
    glClipPlane(GL_CLIP_PLANE2, zero);
    glDisable(GL_CLIP_PLANE2);
    glDrawBuffer(GL_FRONT);
    glReadBuffer(GL_FRONT);
}

int main(void)
{
    static unsigned char buf[16 * 16 * 4];
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, NULL);
    static const GLbitfield groups[8] = {
        GL_FOG_BIT,     GL_COLOR_BUFFER_BIT,     GL_STENCIL_BUFFER_BIT, GL_POLYGON_BIT,
        GL_LINE_BIT,    GL_POLYGON_STIPPLE_BIT,  GL_TRANSFORM_BIT,      GL_PIXEL_MODE_BIT,
    };
    int (*const tests[8])(int) = {
        fog_is, color_buffer_is, stencil_is, polygon_is, line_is, stipple_is, transform_is, read_buffer_is,
    };
    GLuint list;
    GLdouble eq[4];
    int g, t;
    CHECK(ctx && OSMesaMakeCurrent(ctx, buf, GL_UNSIGNED_BYTE, 16, 16));

    /* initial values; OSMesa is single-buffered: both buffers are GL_FRONT */
    CHECK(all_are(0));
    CHECK(geti(GL_DRAW_BUFFER) == GL_FRONT && geti(GL_READ_BUFFER) == GL_FRONT);
    CHECK_ERROR(GL_NO_ERROR);

    /* Mesa's stencil masks start at 0xff and keep what is set (glGetIntegerv saturates) */
    glStencilMask(0x1ffu);
    glStencilFunc(GL_ALWAYS, 0, 0xffffffffu);
    CHECK(geti(GL_STENCIL_WRITEMASK) == 0x1ff && geti(GL_STENCIL_VALUE_MASK) == 0x7fffffff);
    glStencilMask(0xffu);
    glStencilFunc(GL_ALWAYS, 0, 0xffu);

    /* each group restores its own values and no other group's */
    for (g = 0; g < 8; g++) {
        glPushAttrib(groups[g]);
        set_all();
        CHECK(all_are(1));
        glPopAttrib();
        for (t = 0; t < 8; t++) {
            if (!tests[t](t == g ? 0 : 1))
                fprintf(stderr, "group 0x%x, values of group 0x%x wrong after glPopAttrib\n",
                        (unsigned)groups[g], (unsigned)groups[t]);
            CHECK(tests[t](t == g ? 0 : 1));
        }
        reset_all();
        CHECK(all_are(0));
    }
    CHECK_ERROR(GL_NO_ERROR);

    /* GL_ENABLE_BIT restores the clip plane enables, not the planes */
    set_all();
    glPushAttrib(GL_ENABLE_BIT);
    glDisable(GL_CLIP_PLANE2);
    glPopAttrib();
    CHECK(glIsEnabled(GL_CLIP_PLANE2));
    reset_all();

    /* glDrawBuffer / glReadBuffer keep the name as given; an error changes nothing */
    glDrawBuffer(GL_FRONT_LEFT);
    glReadBuffer(GL_FRONT_AND_BACK);
    CHECK(geti(GL_DRAW_BUFFER) == GL_FRONT_LEFT && geti(GL_READ_BUFFER) == GL_FRONT_AND_BACK);
    glDrawBuffer(GL_FRONT_RIGHT);
    CHECK_ERROR(GL_INVALID_OPERATION);
    glReadBuffer(0x1234);
    CHECK_ERROR(GL_INVALID_ENUM);
    CHECK(geti(GL_DRAW_BUFFER) == GL_FRONT_LEFT && geti(GL_READ_BUFFER) == GL_FRONT_AND_BACK);
    glBegin(GL_POINTS);
    glDrawBuffer(GL_FRONT);
    glEnd();
    CHECK_ERROR(GL_INVALID_OPERATION);
    reset_all();

    /* GL_COMPILE records the setters without running them; the queries run at once */
    list = glGenLists(1);
    glNewList(list, GL_COMPILE);
    set_all();
    CHECK(all_are(0));
    glGetClipPlane(GL_CLIP_PLANE2, eq);
    glEndList();
    CHECK_ERROR(GL_NO_ERROR);
    CHECK(all_are(0));
    glCallList(list);
    CHECK(all_are(1));
    CHECK_ERROR(GL_NO_ERROR);
    reset_all();
    /* a list's errors are recorded when it runs */
    glNewList(list, GL_COMPILE);
    glBlendFunc(GL_ONE, 0x1234);
    glEndList();
    CHECK_ERROR(GL_NO_ERROR);
    glCallList(list);
    CHECK_ERROR(GL_INVALID_ENUM);
    /* GL_COMPILE_AND_EXECUTE runs them too */
    glNewList(list, GL_COMPILE_AND_EXECUTE);
    set_all();
    glEndList();
    CHECK(all_are(1));
    reset_all();
    CHECK(all_are(0));
    CHECK_ERROR(GL_NO_ERROR);

    OSMesaDestroyContext(ctx);
    return check_summary();
}

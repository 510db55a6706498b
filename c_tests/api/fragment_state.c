/* The fragment-state entry points (fog, alpha test, blending, stencil, logic op, polygon
 * offset, clip planes, line and polygon stipple): their initial values, the errors they
 * record and that an error leaves the state unchanged. Everything but the null-pointer
 * checks (run on fixedgl only) holds on Mesa too. */
#define GL_GLEXT_PROTOTYPES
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

static GLfloat get_float(GLenum pname)
{
    GLfloat v = -12345.0f;
    glGetFloatv(pname, &v);
    return v;
}

static void defaults(void)
{
    GLfloat c[4] = {-1, -1, -1, -1};
    GLdouble eq[4] = {-1, -1, -1, -1};
    GLubyte stipple[128];
    int i, all_ones = 1;
    CHECK(get_int(GL_FOG_MODE) == GL_EXP);
    CHECK(get_float(GL_FOG_DENSITY) == 1.0f);
    CHECK(get_float(GL_FOG_START) == 0.0f);
    CHECK(get_float(GL_FOG_END) == 1.0f);
    glGetFloatv(GL_FOG_COLOR, c);
    CHECK(c[0] == 0.0f && c[1] == 0.0f && c[2] == 0.0f && c[3] == 0.0f);
    CHECK(get_int(GL_ALPHA_TEST_FUNC) == GL_ALWAYS);
    CHECK(get_float(GL_ALPHA_TEST_REF) == 0.0f);
    CHECK(get_int(GL_BLEND_SRC) == GL_ONE && get_int(GL_BLEND_DST) == GL_ZERO);
    CHECK(get_int(GL_BLEND_SRC_ALPHA) == GL_ONE && get_int(GL_BLEND_DST_ALPHA) == GL_ZERO);
    CHECK(get_int(GL_BLEND_EQUATION) == GL_FUNC_ADD);
    glGetFloatv(GL_BLEND_COLOR, c);
    CHECK(c[0] == 0.0f && c[3] == 0.0f);
    CHECK(get_int(GL_STENCIL_FUNC) == GL_ALWAYS && get_int(GL_STENCIL_REF) == 0);
    CHECK(get_int(GL_STENCIL_FAIL) == GL_KEEP);
    CHECK(get_int(GL_STENCIL_PASS_DEPTH_FAIL) == GL_KEEP);
    CHECK(get_int(GL_STENCIL_PASS_DEPTH_PASS) == GL_KEEP);
    CHECK(get_int(GL_STENCIL_BITS) == 8);
    CHECK(get_int(GL_LOGIC_OP_MODE) == GL_COPY);
    CHECK(get_float(GL_POLYGON_OFFSET_FACTOR) == 0.0f);
    CHECK(get_float(GL_POLYGON_OFFSET_UNITS) == 0.0f);
    CHECK(get_int(GL_MAX_CLIP_PLANES) >= 6);
    CHECK(get_int(GL_LINE_STIPPLE_PATTERN) == 0xffff);
    CHECK(get_int(GL_LINE_STIPPLE_REPEAT) == 1);
    glGetClipPlane(GL_CLIP_PLANE3, eq);
    CHECK(eq[0] == 0.0 && eq[1] == 0.0 && eq[2] == 0.0 && eq[3] == 0.0);
    glGetPolygonStipple(stipple);
    for (i = 0; i < 128; i++)
        all_ones &= stipple[i] == 0xff;
    CHECK(all_ones);
    CHECK(!glIsEnabled(GL_FOG) && !glIsEnabled(GL_BLEND) && !glIsEnabled(GL_ALPHA_TEST));
    CHECK(!glIsEnabled(GL_STENCIL_TEST) && !glIsEnabled(GL_COLOR_LOGIC_OP));
    CHECK(!glIsEnabled(GL_CLIP_PLANE0) && !glIsEnabled(GL_CLIP_PLANE5));
    CHECK(!glIsEnabled(GL_LINE_STIPPLE) && !glIsEnabled(GL_POLYGON_STIPPLE));
    CHECK(!glIsEnabled(GL_POLYGON_OFFSET_FILL));
    CHECK_ERROR(GL_NO_ERROR);
}

static void values_and_errors(void)
{
    static const GLfloat fog_color[4] = {0.25f, 2.0f, -1.0f, 0.5f};
    GLfloat c[4];
    GLdouble eq[4];
    static const GLdouble plane[4] = {1.0, 2.0, 3.0, 4.0};
    GLubyte in[128], out[128];
    int i;

    glFogi(GL_FOG_MODE, GL_LINEAR);
    CHECK(get_int(GL_FOG_MODE) == GL_LINEAR);
    glFogi(GL_FOG_MODE, BAD_ENUM);
    CHECK_ERROR(GL_INVALID_ENUM);
    CHECK(get_int(GL_FOG_MODE) == GL_LINEAR);
    glFogf(GL_FOG_DENSITY, -1.0f);
    CHECK_ERROR(GL_INVALID_VALUE);
    CHECK(get_float(GL_FOG_DENSITY) == 1.0f);
    glFogf(GL_FOG_START, -3.5f);
    glFogf(GL_FOG_END, 40.0f);
    CHECK(get_float(GL_FOG_START) == -3.5f && get_float(GL_FOG_END) == 40.0f);
    glFogfv(GL_FOG_COLOR, fog_color);
    glGetFloatv(GL_FOG_COLOR, c);
    CHECK(c[0] == 0.25f && c[1] == 1.0f && c[2] == 0.0f && c[3] == 0.5f); /* clamped */
    glFogf(BAD_ENUM, 1.0f);
    CHECK_ERROR(GL_INVALID_ENUM);

    glAlphaFunc(GL_GEQUAL, 1.5f);
    CHECK(get_int(GL_ALPHA_TEST_FUNC) == GL_GEQUAL && get_float(GL_ALPHA_TEST_REF) == 1.0f);
    glAlphaFunc(BAD_ENUM, 0.5f);
    CHECK_ERROR(GL_INVALID_ENUM);
    CHECK(get_int(GL_ALPHA_TEST_FUNC) == GL_GEQUAL);

    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    CHECK(get_int(GL_BLEND_SRC) == GL_SRC_ALPHA && get_int(GL_BLEND_DST_ALPHA) == GL_ONE_MINUS_SRC_ALPHA);
    glBlendFunc(GL_SRC_ALPHA, BAD_ENUM);
    CHECK_ERROR(GL_INVALID_ENUM);
    CHECK(get_int(GL_BLEND_DST) == GL_ONE_MINUS_SRC_ALPHA);
    glBlendFuncSeparate(GL_ONE, GL_ZERO, GL_DST_ALPHA, GL_ONE);
    CHECK(get_int(GL_BLEND_SRC_RGB) == GL_ONE && get_int(GL_BLEND_DST_RGB) == GL_ZERO);
    CHECK(get_int(GL_BLEND_SRC_ALPHA) == GL_DST_ALPHA && get_int(GL_BLEND_DST_ALPHA) == GL_ONE);
    glBlendEquation(GL_MAX);
    CHECK(get_int(GL_BLEND_EQUATION) == GL_MAX);
    glBlendEquation(BAD_ENUM);
    CHECK_ERROR(GL_INVALID_ENUM);
    glBlendEquationSeparate(GL_FUNC_SUBTRACT, GL_MIN);
    CHECK(get_int(GL_BLEND_EQUATION) == GL_FUNC_SUBTRACT);
    CHECK(get_int(0x883D /* GL_BLEND_EQUATION_ALPHA */) == GL_MIN);
    glBlendColor(0.5f, -1.0f, 2.0f, 0.25f);
    glGetFloatv(GL_BLEND_COLOR, c);
    CHECK(c[0] == 0.5f && c[3] == 0.25f);

    glStencilFunc(GL_LEQUAL, 3, 0x0f);
    CHECK(get_int(GL_STENCIL_FUNC) == GL_LEQUAL && get_int(GL_STENCIL_REF) == 3);
    CHECK(get_int(GL_STENCIL_VALUE_MASK) == 0x0f);
    glStencilFunc(BAD_ENUM, 1, 1);
    CHECK_ERROR(GL_INVALID_ENUM);
    CHECK(get_int(GL_STENCIL_FUNC) == GL_LEQUAL);
    glStencilOp(GL_INCR_WRAP, GL_DECR, GL_INVERT);
    CHECK(get_int(GL_STENCIL_FAIL) == GL_INCR_WRAP);
    CHECK(get_int(GL_STENCIL_PASS_DEPTH_FAIL) == GL_DECR);
    CHECK(get_int(GL_STENCIL_PASS_DEPTH_PASS) == GL_INVERT);
    glStencilOp(GL_KEEP, BAD_ENUM, GL_KEEP);
    CHECK_ERROR(GL_INVALID_ENUM);
    CHECK(get_int(GL_STENCIL_FAIL) == GL_INCR_WRAP);

    glLogicOp(GL_XOR);
    CHECK(get_int(GL_LOGIC_OP_MODE) == GL_XOR);
    glLogicOp(BAD_ENUM);
    CHECK_ERROR(GL_INVALID_ENUM);
    CHECK(get_int(GL_LOGIC_OP_MODE) == GL_XOR);

    glPolygonOffset(1.5f, -2.0f);
    CHECK(get_float(GL_POLYGON_OFFSET_FACTOR) == 1.5f);
    CHECK(get_float(GL_POLYGON_OFFSET_UNITS) == -2.0f);

    /* identity modelview: the eye-space plane is the equation itself */
    glClipPlane(GL_CLIP_PLANE2, plane);
    glGetClipPlane(GL_CLIP_PLANE2, eq);
    CHECK(eq[0] == 1.0 && eq[1] == 2.0 && eq[2] == 3.0 && eq[3] == 4.0);
    /* under a translation by (0, 0, -2) the plane z = -1 in object space is z = -3 */
    glMatrixMode(GL_MODELVIEW);
    glTranslatef(0.0f, 0.0f, -2.0f);
    {
        static const GLdouble zplane[4] = {0.0, 0.0, 1.0, 1.0};
        glClipPlane(GL_CLIP_PLANE1, zplane);
    }
    glLoadIdentity();
    glGetClipPlane(GL_CLIP_PLANE1, eq);
    CHECK(eq[0] == 0.0 && eq[1] == 0.0 && eq[2] == 1.0 && eq[3] == 3.0);
    glClipPlane(GL_CLIP_PLANE0 + 8, plane);
    CHECK_ERROR(GL_INVALID_ENUM);
    glGetClipPlane(BAD_ENUM, eq);
    CHECK_ERROR(GL_INVALID_ENUM);
    glEnable(GL_CLIP_PLANE4);
    CHECK(glIsEnabled(GL_CLIP_PLANE4));
    glDisable(GL_CLIP_PLANE4);
    CHECK(!glIsEnabled(GL_CLIP_PLANE4));

    glLineStipple(3, 0xACE1);
    CHECK(get_int(GL_LINE_STIPPLE_PATTERN) == 0xACE1 && get_int(GL_LINE_STIPPLE_REPEAT) == 3);
    glLineStipple(0, 0x1234);
    CHECK(get_int(GL_LINE_STIPPLE_REPEAT) == 1); /* clamped to [1, 256] */
    glLineStipple(1000, 0x1234);
    CHECK(get_int(GL_LINE_STIPPLE_REPEAT) == 256);

    for (i = 0; i < 128; i++)
        in[i] = (GLubyte)(i * 13 + 7);
    glPolygonStipple(in);
    memset(out, 0, sizeof out);
    glGetPolygonStipple(out);
    CHECK(memcmp(in, out, sizeof in) == 0);
    glPixelStorei(GL_PACK_LSB_FIRST, GL_TRUE);
    glGetPolygonStipple(out);
    glPixelStorei(GL_PACK_LSB_FIRST, GL_FALSE);
    {
        int ok = 1;
        for (i = 0; i < 128; i++) {
            GLubyte r = 0;
            int b;
            for (b = 0; b < 8; b++)
                if (in[i] & (1 << b))
                    r |= (GLubyte)(0x80 >> b);
            ok &= out[i] == r;
        }
        CHECK(ok);
    }
    CHECK_ERROR(GL_NO_ERROR);
}

static void inside_begin_end(void)
{
    glBegin(GL_TRIANGLES);
    glFogf(GL_FOG_START, 5.0f);
    glEnd();
    CHECK_ERROR(GL_INVALID_OPERATION);
    CHECK(get_float(GL_FOG_START) == -3.5f);
    glBegin(GL_TRIANGLES);
    glBlendFunc(GL_ONE, GL_ONE);
    glEnd();
    CHECK_ERROR(GL_INVALID_OPERATION);
    glBegin(GL_POINTS);
    glStencilFunc(GL_NEVER, 0, 0);
    glEnd();
    CHECK_ERROR(GL_INVALID_OPERATION);
    CHECK(get_int(GL_STENCIL_FUNC) == GL_LEQUAL);
}

static void null_pointers(void)
{
    glFogfv(GL_FOG_COLOR, NULL);
    CHECK_ERROR(GL_INVALID_VALUE);
    glClipPlane(GL_CLIP_PLANE0, NULL);
    CHECK_ERROR(GL_INVALID_VALUE);
    glGetClipPlane(GL_CLIP_PLANE0, NULL);
    CHECK_ERROR(GL_INVALID_VALUE);
    glPolygonStipple(NULL);
    CHECK_ERROR(GL_INVALID_VALUE);
    glGetPolygonStipple(NULL);
    CHECK_ERROR(GL_INVALID_VALUE);
}

int main(void)
{
    static unsigned char buffer[16 * 16 * 4];
    OSMesaContext ctx = OSMesaCreateContext(OSMESA_RGBA, NULL);
    const char *vendor;
    if (!ctx || !OSMesaMakeCurrent(ctx, buffer, GL_UNSIGNED_BYTE, 16, 16)) {
        fprintf(stderr, "no context\n");
        return 1;
    }
    defaults();
    values_and_errors();
    inside_begin_end();
    vendor = (const char *)glGetString(GL_VENDOR);
    if (vendor && strcmp(vendor, "fixedgl") == 0)
        null_pointers();
    OSMesaDestroyContext(ctx);
    return check_summary();
}

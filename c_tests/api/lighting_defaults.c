/* Lighting state through glGet*: every default of the spec's lighting tables (all eight
 * lights, both materials, the light model, colour material, the caps, the current normal and
 * colour) in float and integer form; light position and spot direction taken into eye space by
 * the modelview at glLight time; and the bad values, bad enums, null pointers and calls between
 * glBegin/glEnd of every lighting entry point, each with the state read back unchanged.
 * Integer queries of colours use Mesa's FLOAT_TO_INT, (GLint)(2147483647.0 * x).
 * Everything but null_pointers() also holds on Mesa's OSMesa (build with
 * -DSKIP_NULL_POINTER_CHECKS -lOSMesa to see it: Mesa crashes on null pointers). */
#include <GL/gl.h>
#include <GL/osmesa.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "check.h"

#define BAD_ENUM 0x7fff
#define BAD_LIGHT (GL_LIGHT0 + 8)

static GLint float_to_int(float x)
{
    return (GLint)(2147483647.0 * (double)x);
}

static int near(float a, float b)
{
    return fabsf(a - b) <= 1e-6f;
}

/* glGetLightfv(light, pname) has exactly `n` values equal to `want` (within 1e-6) and writes
 * nothing past them; glGetLightiv gives `want` converted (colours by FLOAT_TO_INT, the rest
 * truncated). */
static int light_is(GLenum light, GLenum pname, int n, const float *want)
{
    GLfloat f[8];
    GLint iv[8];
    int i, ok = 1, color = pname == GL_AMBIENT || pname == GL_DIFFUSE || pname == GL_SPECULAR;
    for (i = 0; i < 8; i++) {
        f[i] = -777.0f;
        iv[i] = -777;
    }
    glGetLightfv(light, pname, f);
    glGetLightiv(light, pname, iv);
    for (i = 0; i < n; i++) {
        GLint wi = color ? float_to_int(want[i]) : (GLint)want[i];
        ok &= near(f[i], want[i]);
        ok &= iv[i] == wi;
    }
    for (i = n; i < 8; i++)
        ok &= f[i] == -777.0f && iv[i] == -777;
    ok &= glGetError() == GL_NO_ERROR;
    return ok;
}

static int light_is4(GLenum light, GLenum pname, float a, float b, float c, float d)
{
    float v[4];
    v[0] = a; v[1] = b; v[2] = c; v[3] = d;
    return light_is(light, pname, 4, v);
}

static int light_is3(GLenum light, GLenum pname, float a, float b, float c)
{
    float v[3];
    v[0] = a; v[1] = b; v[2] = c;
    return light_is(light, pname, 3, v);
}

static int light_is1(GLenum light, GLenum pname, float a)
{
    return light_is(light, pname, 1, &a);
}

/* glGetMaterialfv/iv(face, pname): colours by FLOAT_TO_INT, shininess and indexes rounded. */
static int material_is(GLenum face, GLenum pname, int n, const float *want)
{
    GLfloat f[8];
    GLint iv[8];
    int i, ok = 1, color = pname != GL_SHININESS && pname != GL_COLOR_INDEXES;
    for (i = 0; i < 8; i++) {
        f[i] = -777.0f;
        iv[i] = -777;
    }
    glGetMaterialfv(face, pname, f);
    glGetMaterialiv(face, pname, iv);
    for (i = 0; i < n; i++) {
        GLint wi = color ? float_to_int(want[i]) : (GLint)lroundf(want[i]);
        ok &= near(f[i], want[i]);
        ok &= iv[i] == wi;
    }
    for (i = n; i < 8; i++)
        ok &= f[i] == -777.0f && iv[i] == -777;
    ok &= glGetError() == GL_NO_ERROR;
    return ok;
}

static int material_is4(GLenum face, GLenum pname, float a, float b, float c, float d)
{
    float v[4];
    v[0] = a; v[1] = b; v[2] = c; v[3] = d;
    return material_is(face, pname, 4, v);
}

static int material_is1(GLenum face, GLenum pname, float a)
{
    return material_is(face, pname, 1, &a);
}

static GLint get_int(GLenum pname)
{
    GLint v = -12345;
    glGetIntegerv(pname, &v);
    return v;
}

static GLboolean get_bool(GLenum pname)
{
    GLboolean v = 77;
    glGetBooleanv(pname, &v);
    return v;
}

static void set4(GLenum light, GLenum pname, float a, float b, float c, float d)
{
    GLfloat v[4];
    v[0] = a; v[1] = b; v[2] = c; v[3] = d;
    glLightfv(light, pname, v);
}

static void defaults(void)
{
    int i;
    static const GLenum faces[2] = { GL_FRONT, GL_BACK };

    for (i = 0; i < 8; i++) {
        GLenum l = (GLenum)(GL_LIGHT0 + i);
        float on = i == 0 ? 1.0f : 0.0f;
        CHECK(light_is4(l, GL_AMBIENT, 0.0f, 0.0f, 0.0f, 1.0f));
        CHECK(light_is4(l, GL_DIFFUSE, on, on, on, 1.0f));
        CHECK(light_is4(l, GL_SPECULAR, on, on, on, 1.0f));
        CHECK(light_is4(l, GL_POSITION, 0.0f, 0.0f, 1.0f, 0.0f));
        CHECK(light_is3(l, GL_SPOT_DIRECTION, 0.0f, 0.0f, -1.0f));
        CHECK(light_is1(l, GL_SPOT_EXPONENT, 0.0f));
        CHECK(light_is1(l, GL_SPOT_CUTOFF, 180.0f));
        CHECK(light_is1(l, GL_CONSTANT_ATTENUATION, 1.0f));
        CHECK(light_is1(l, GL_LINEAR_ATTENUATION, 0.0f));
        CHECK(light_is1(l, GL_QUADRATIC_ATTENUATION, 0.0f));
        CHECK(glIsEnabled(l) == GL_FALSE);
        CHECK(get_bool(l) == GL_FALSE);
    }

    for (i = 0; i < 2; i++) {
        float indexes[3] = { 0.0f, 1.0f, 1.0f };
        CHECK(material_is4(faces[i], GL_AMBIENT, 0.2f, 0.2f, 0.2f, 1.0f));
        CHECK(material_is4(faces[i], GL_DIFFUSE, 0.8f, 0.8f, 0.8f, 1.0f));
        CHECK(material_is4(faces[i], GL_SPECULAR, 0.0f, 0.0f, 0.0f, 1.0f));
        CHECK(material_is4(faces[i], GL_EMISSION, 0.0f, 0.0f, 0.0f, 1.0f));
        CHECK(material_is1(faces[i], GL_SHININESS, 0.0f));
        CHECK(material_is(faces[i], GL_COLOR_INDEXES, 3, indexes));
    }

    {
        GLfloat f[4] = { -1, -1, -1, -1 };
        GLint iv[4] = { -1, -1, -1, -1 };
        GLboolean b[4] = { 77, 77, 77, 77 };
        glGetFloatv(GL_LIGHT_MODEL_AMBIENT, f);
        glGetIntegerv(GL_LIGHT_MODEL_AMBIENT, iv);
        glGetBooleanv(GL_LIGHT_MODEL_AMBIENT, b);
        CHECK(f[0] == 0.2f && f[1] == 0.2f && f[2] == 0.2f && f[3] == 1.0f);
        CHECK(iv[0] == float_to_int(0.2f) && iv[1] == float_to_int(0.2f) &&
              iv[2] == float_to_int(0.2f) && iv[3] == 2147483647);
        CHECK(b[0] == GL_TRUE && b[1] == GL_TRUE && b[2] == GL_TRUE && b[3] == GL_TRUE);
    }
    CHECK(get_bool(GL_LIGHT_MODEL_LOCAL_VIEWER) == GL_FALSE);
    CHECK(get_int(GL_LIGHT_MODEL_LOCAL_VIEWER) == 0);
    CHECK(get_bool(GL_LIGHT_MODEL_TWO_SIDE) == GL_FALSE);
    CHECK(get_int(GL_LIGHT_MODEL_TWO_SIDE) == 0);
    CHECK(get_int(GL_LIGHT_MODEL_COLOR_CONTROL) == GL_SINGLE_COLOR);
    {
        GLfloat f = 0.0f;
        glGetFloatv(GL_LIGHT_MODEL_COLOR_CONTROL, &f);
        CHECK(f == (GLfloat)GL_SINGLE_COLOR);
    }

    CHECK(get_int(GL_COLOR_MATERIAL_FACE) == GL_FRONT_AND_BACK);
    CHECK(get_int(GL_COLOR_MATERIAL_PARAMETER) == GL_AMBIENT_AND_DIFFUSE);
    CHECK(get_int(GL_MAX_LIGHTS) == 8);
    CHECK(get_int(GL_SHADE_MODEL) == GL_SMOOTH);

    CHECK(glIsEnabled(GL_LIGHTING) == GL_FALSE);
    CHECK(get_bool(GL_LIGHTING) == GL_FALSE);
    CHECK(glIsEnabled(GL_NORMALIZE) == GL_FALSE);
    CHECK(get_bool(GL_NORMALIZE) == GL_FALSE);
    CHECK(glIsEnabled(GL_RESCALE_NORMAL) == GL_FALSE);
    CHECK(glIsEnabled(GL_COLOR_MATERIAL) == GL_FALSE);
    CHECK(get_bool(GL_COLOR_MATERIAL) == GL_FALSE);

    {
        GLfloat n[3] = { -1, -1, -1 };
        GLint ni[3] = { -1, -1, -1 };
        GLfloat c[4] = { -1, -1, -1, -1 };
        GLint ci[4] = { -1, -1, -1, -1 };
        glGetFloatv(GL_CURRENT_NORMAL, n);
        glGetIntegerv(GL_CURRENT_NORMAL, ni);
        glGetFloatv(GL_CURRENT_COLOR, c);
        glGetIntegerv(GL_CURRENT_COLOR, ci);
        CHECK(n[0] == 0.0f && n[1] == 0.0f && n[2] == 1.0f);
        CHECK(ni[0] == 0 && ni[1] == 0 && ni[2] == 2147483647);
        CHECK(c[0] == 1.0f && c[1] == 1.0f && c[2] == 1.0f && c[3] == 1.0f);
        CHECK(ci[0] == 2147483647 && ci[1] == 2147483647 && ci[2] == 2147483647 &&
              ci[3] == 2147483647);
    }
    CHECK(glGetError() == GL_NO_ERROR);
}

/* Position and spot direction go through the modelview current at the glLight call. */
static void eye_space(void)
{
    glMatrixMode(GL_MODELVIEW);
    glPushMatrix();
    glLoadIdentity();
    glRotatef(90.0f, 1.0f, 0.0f, 0.0f); /* y -> z */
    set4(GL_LIGHT1, GL_POSITION, 0.0f, 1.0f, 0.0f, 0.0f);
    CHECK(light_is4(GL_LIGHT1, GL_POSITION, 0.0f, 0.0f, 1.0f, 0.0f));
    {
        GLfloat d[3] = { 0.0f, 0.0f, -1.0f }; /* z -> -y */
        glLightfv(GL_LIGHT1, GL_SPOT_DIRECTION, d);
        CHECK(light_is3(GL_LIGHT1, GL_SPOT_DIRECTION, 0.0f, 1.0f, 0.0f));
    }

    /* full 4x4 transform: the translation scales with w; no division by w is stored */
    glLoadIdentity();
    glTranslatef(1.0f, 2.0f, 3.0f);
    set4(GL_LIGHT2, GL_POSITION, 1.0f, 1.0f, 1.0f, 1.0f);
    CHECK(light_is4(GL_LIGHT2, GL_POSITION, 2.0f, 3.0f, 4.0f, 1.0f));
    set4(GL_LIGHT3, GL_POSITION, 2.0f, 4.0f, 6.0f, 2.0f);
    CHECK(light_is4(GL_LIGHT3, GL_POSITION, 4.0f, 8.0f, 12.0f, 2.0f));
    set4(GL_LIGHT4, GL_POSITION, 1.0f, 0.0f, 0.0f, 0.0f); /* directions ignore translation */
    CHECK(light_is4(GL_LIGHT4, GL_POSITION, 1.0f, 0.0f, 0.0f, 0.0f));
    {
        GLfloat d[3] = { 1.0f, 1.0f, 1.0f };
        glLightfv(GL_LIGHT2, GL_SPOT_DIRECTION, d); /* the translation does not move it */
        CHECK(light_is3(GL_LIGHT2, GL_SPOT_DIRECTION, 1.0f, 1.0f, 1.0f));
        glLoadIdentity();
        glScalef(2.0f, 3.0f, 4.0f); /* upper 3x3 of the modelview itself, not normalized */
        glLightfv(GL_LIGHT2, GL_SPOT_DIRECTION, d);
        CHECK(light_is3(GL_LIGHT2, GL_SPOT_DIRECTION, 2.0f, 3.0f, 4.0f));
    }

    /* later modelview changes do not move a light already set */
    glLoadIdentity();
    CHECK(light_is4(GL_LIGHT2, GL_POSITION, 2.0f, 3.0f, 4.0f, 1.0f));

    /* the projection matrix plays no part, whatever the matrix mode */
    glMatrixMode(GL_PROJECTION);
    glPushMatrix();
    glTranslatef(10.0f, 20.0f, 30.0f);
    set4(GL_LIGHT5, GL_POSITION, 0.5f, 0.5f, 0.5f, 1.0f);
    glPopMatrix();
    glMatrixMode(GL_MODELVIEW);
    CHECK(light_is4(GL_LIGHT5, GL_POSITION, 0.5f, 0.5f, 0.5f, 1.0f));

    /* integer forms: position and spot values are plain integers (truncated) */
    set4(GL_LIGHT6, GL_POSITION, 1.7f, -2.7f, 0.5f, 1.0f);
    {
        GLint iv[4] = { 9, 9, 9, 9 };
        glGetLightiv(GL_LIGHT6, GL_POSITION, iv);
        CHECK(iv[0] == 1 && iv[1] == -2 && iv[2] == 0 && iv[3] == 1);
    }
    {
        GLint p[4] = { 3, -4, 5, 1 };
        glLightiv(GL_LIGHT6, GL_POSITION, p);
        CHECK(light_is4(GL_LIGHT6, GL_POSITION, 3.0f, -4.0f, 5.0f, 1.0f));
    }
    glPopMatrix();
    CHECK(glGetError() == GL_NO_ERROR);
}

/* Values set through every form read back as expected. */
static void set_and_get(void)
{
    GLint big[4] = { 2147483647, 0, 2147483647, 2147483647 };
    GLfloat f[4];

    glLightf(GL_LIGHT7, GL_SPOT_EXPONENT, 128.0f);
    glLighti(GL_LIGHT7, GL_SPOT_CUTOFF, 90);
    glLightf(GL_LIGHT7, GL_LINEAR_ATTENUATION, 0.0f);
    glLightf(GL_LIGHT7, GL_QUADRATIC_ATTENUATION, 2.5f);
    CHECK(glGetError() == GL_NO_ERROR);
    CHECK(light_is1(GL_LIGHT7, GL_SPOT_EXPONENT, 128.0f));
    CHECK(light_is1(GL_LIGHT7, GL_SPOT_CUTOFF, 90.0f));
    CHECK(light_is1(GL_LIGHT7, GL_QUADRATIC_ATTENUATION, 2.5f));
    glLightf(GL_LIGHT7, GL_SPOT_CUTOFF, 0.0f);
    CHECK(light_is1(GL_LIGHT7, GL_SPOT_CUTOFF, 0.0f));
    glLightf(GL_LIGHT7, GL_SPOT_CUTOFF, 180.0f);
    CHECK(light_is1(GL_LIGHT7, GL_SPOT_CUTOFF, 180.0f));

    set4(GL_LIGHT7, GL_DIFFUSE, 0.5f, 0.25f, -0.5f, 1.0f);
    {
        GLint iv[4] = { 0, 0, 0, 0 };
        glGetLightiv(GL_LIGHT7, GL_DIFFUSE, iv);
        CHECK(iv[0] == 1073741823 && iv[1] == 536870911 && iv[2] == -1073741823 &&
              iv[3] == 2147483647);
    }
    /* glLightiv colours map the integer range to [-1, 1] */
    glLightiv(GL_LIGHT7, GL_AMBIENT, big);
    glGetLightfv(GL_LIGHT7, GL_AMBIENT, f);
    CHECK(near(f[0], 1.0f) && near(f[1], 0.0f) && near(f[2], 1.0f) && near(f[3], 1.0f));
    /* the scalar form of a vector pname sets (v, 0, 0, 0), as in Mesa */
    glLightf(GL_LIGHT7, GL_SPECULAR, 0.5f);
    CHECK(glGetError() == GL_NO_ERROR);
    CHECK(light_is4(GL_LIGHT7, GL_SPECULAR, 0.5f, 0.0f, 0.0f, 0.0f));

    /* light model */
    {
        GLfloat amb[4] = { 0.1f, 0.3f, 0.5f, 0.7f };
        GLfloat got[4];
        glLightModelfv(GL_LIGHT_MODEL_AMBIENT, amb);
        glGetFloatv(GL_LIGHT_MODEL_AMBIENT, got);
        CHECK(memcmp(amb, got, sizeof got) == 0);
        glLightModeliv(GL_LIGHT_MODEL_AMBIENT, big);
        glGetFloatv(GL_LIGHT_MODEL_AMBIENT, got);
        CHECK(near(got[0], 1.0f) && near(got[1], 0.0f) && near(got[2], 1.0f));
        amb[0] = amb[1] = amb[2] = 0.2f;
        amb[3] = 1.0f;
        glLightModelfv(GL_LIGHT_MODEL_AMBIENT, amb);
    }
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, 5);
    CHECK(get_bool(GL_LIGHT_MODEL_TWO_SIDE) == GL_TRUE);
    glLightModelf(GL_LIGHT_MODEL_TWO_SIDE, 0.0f);
    CHECK(get_bool(GL_LIGHT_MODEL_TWO_SIDE) == GL_FALSE);
    glLightModelf(GL_LIGHT_MODEL_LOCAL_VIEWER, 0.25f);
    CHECK(get_bool(GL_LIGHT_MODEL_LOCAL_VIEWER) == GL_TRUE);
    glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, GL_FALSE);
    glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SEPARATE_SPECULAR_COLOR);
    CHECK(get_int(GL_LIGHT_MODEL_COLOR_CONTROL) == GL_SEPARATE_SPECULAR_COLOR);
    glLightModelf(GL_LIGHT_MODEL_COLOR_CONTROL, (GLfloat)GL_SINGLE_COLOR);
    CHECK(get_int(GL_LIGHT_MODEL_COLOR_CONTROL) == GL_SINGLE_COLOR);

    /* materials: faces separately, shininess rounding in the integer query */
    {
        GLfloat c[4] = { 0.1f, 0.2f, 0.3f, 0.4f };
        glMaterialfv(GL_BACK, GL_EMISSION, c);
        CHECK(material_is4(GL_BACK, GL_EMISSION, 0.1f, 0.2f, 0.3f, 0.4f));
        CHECK(material_is4(GL_FRONT, GL_EMISSION, 0.0f, 0.0f, 0.0f, 1.0f));
        glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE, c);
        CHECK(material_is4(GL_FRONT, GL_AMBIENT, 0.1f, 0.2f, 0.3f, 0.4f));
        CHECK(material_is4(GL_BACK, GL_DIFFUSE, 0.1f, 0.2f, 0.3f, 0.4f));
    }
    glMaterialf(GL_FRONT, GL_SHININESS, 12.5f);
    CHECK(material_is1(GL_FRONT, GL_SHININESS, 12.5f));
    glMaterialf(GL_FRONT, GL_SHININESS, 12.4f);
    CHECK(material_is1(GL_FRONT, GL_SHININESS, 12.4f));
    glMateriali(GL_BACK, GL_SHININESS, 128);
    CHECK(material_is1(GL_BACK, GL_SHININESS, 128.0f));
    glMaterialiv(GL_FRONT, GL_SPECULAR, big);
    glGetMaterialfv(GL_FRONT, GL_SPECULAR, f);
    CHECK(near(f[0], 1.0f) && near(f[1], 0.0f) && near(f[2], 1.0f) && near(f[3], 1.0f));

    /* glColorMaterial face and mode read back */
    glColorMaterial(GL_BACK, GL_SPECULAR);
    CHECK(get_int(GL_COLOR_MATERIAL_FACE) == GL_BACK);
    CHECK(get_int(GL_COLOR_MATERIAL_PARAMETER) == GL_SPECULAR);
    glColorMaterial(GL_FRONT, GL_EMISSION);
    CHECK(get_int(GL_COLOR_MATERIAL_FACE) == GL_FRONT);
    CHECK(get_int(GL_COLOR_MATERIAL_PARAMETER) == GL_EMISSION);
    glColorMaterial(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE);
    CHECK(glGetError() == GL_NO_ERROR);

    /* the caps */
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT3);
    glEnable(GL_NORMALIZE);
    glEnable(GL_RESCALE_NORMAL);
    CHECK(glIsEnabled(GL_LIGHTING) && glIsEnabled(GL_LIGHT3) && glIsEnabled(GL_NORMALIZE) &&
          glIsEnabled(GL_RESCALE_NORMAL) && !glIsEnabled(GL_LIGHT2));
    glDisable(GL_LIGHTING);
    glDisable(GL_LIGHT3);
    glDisable(GL_NORMALIZE);
    glDisable(GL_RESCALE_NORMAL);
    CHECK(glGetError() == GL_NO_ERROR);
}

/* Out-of-range values: GL_INVALID_VALUE, state unchanged. */
static void bad_values(void)
{
    static const float bad_exponents[] = { -1.0f, -0.001f, 128.001f, 129.0f, 1000.0f };
    static const float bad_cutoffs[] = { -1.0f, -0.01f, 90.01f, 91.0f, 179.0f, 180.5f, 360.0f };
    static const GLenum atten[3] = { GL_CONSTANT_ATTENUATION, GL_LINEAR_ATTENUATION,
                                     GL_QUADRATIC_ATTENUATION };
    unsigned i;

    glLightf(GL_LIGHT0, GL_SPOT_EXPONENT, 7.0f);
    glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 45.0f);
    for (i = 0; i < sizeof bad_exponents / sizeof bad_exponents[0]; i++) {
        glLightf(GL_LIGHT0, GL_SPOT_EXPONENT, bad_exponents[i]);
        CHECK_ERROR(GL_INVALID_VALUE);
        glLightfv(GL_LIGHT0, GL_SPOT_EXPONENT, &bad_exponents[i]);
        CHECK_ERROR(GL_INVALID_VALUE);
        CHECK(light_is1(GL_LIGHT0, GL_SPOT_EXPONENT, 7.0f));
    }
    glLighti(GL_LIGHT0, GL_SPOT_EXPONENT, 129);
    CHECK_ERROR(GL_INVALID_VALUE);
    glLighti(GL_LIGHT0, GL_SPOT_EXPONENT, -1);
    CHECK_ERROR(GL_INVALID_VALUE);
    CHECK(light_is1(GL_LIGHT0, GL_SPOT_EXPONENT, 7.0f));

    for (i = 0; i < sizeof bad_cutoffs / sizeof bad_cutoffs[0]; i++) {
        glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, bad_cutoffs[i]);
        CHECK_ERROR(GL_INVALID_VALUE);
        glLightfv(GL_LIGHT0, GL_SPOT_CUTOFF, &bad_cutoffs[i]);
        CHECK_ERROR(GL_INVALID_VALUE);
        CHECK(light_is1(GL_LIGHT0, GL_SPOT_CUTOFF, 45.0f));
    }
    {
        GLint c = 91;
        glLightiv(GL_LIGHT0, GL_SPOT_CUTOFF, &c);
        CHECK_ERROR(GL_INVALID_VALUE);
        glLighti(GL_LIGHT0, GL_SPOT_CUTOFF, 179);
        CHECK_ERROR(GL_INVALID_VALUE);
        CHECK(light_is1(GL_LIGHT0, GL_SPOT_CUTOFF, 45.0f));
    }

    for (i = 0; i < 3; i++) {
        float neg = -0.5f;
        glLightf(GL_LIGHT1, atten[i], 0.75f);
        glLightf(GL_LIGHT1, atten[i], -0.001f);
        CHECK_ERROR(GL_INVALID_VALUE);
        glLightfv(GL_LIGHT1, atten[i], &neg);
        CHECK_ERROR(GL_INVALID_VALUE);
        glLighti(GL_LIGHT1, atten[i], -1);
        CHECK_ERROR(GL_INVALID_VALUE);
        CHECK(light_is1(GL_LIGHT1, atten[i], 0.75f));
        glLightf(GL_LIGHT1, atten[i], 0.0f); /* zero is allowed */
        CHECK(glGetError() == GL_NO_ERROR);
        CHECK(light_is1(GL_LIGHT1, atten[i], 0.0f));
    }
    glLightf(GL_LIGHT1, GL_CONSTANT_ATTENUATION, 1.0f);

    glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 30.0f);
    glMaterialf(GL_FRONT, GL_SHININESS, 128.5f);
    CHECK_ERROR(GL_INVALID_VALUE);
    glMaterialf(GL_BACK, GL_SHININESS, -0.5f);
    CHECK_ERROR(GL_INVALID_VALUE);
    glMateriali(GL_FRONT_AND_BACK, GL_SHININESS, 129);
    CHECK_ERROR(GL_INVALID_VALUE);
    {
        GLfloat s = 200.0f;
        GLint si = -3;
        glMaterialfv(GL_FRONT, GL_SHININESS, &s);
        CHECK_ERROR(GL_INVALID_VALUE);
        glMaterialiv(GL_BACK, GL_SHININESS, &si);
        CHECK_ERROR(GL_INVALID_VALUE);
    }
    CHECK(material_is1(GL_FRONT, GL_SHININESS, 30.0f));
    CHECK(material_is1(GL_BACK, GL_SHININESS, 30.0f));
    glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 0.0f);
}

/* Bad light, pname, face or mode: GL_INVALID_ENUM, nothing written or changed. */
static void bad_enums(void)
{
    GLfloat fs[4] = { 55.0f, 55.0f, 55.0f, 55.0f };
    GLint is[4] = { 55, 55, 55, 55 };
    GLfloat one[4] = { 0.5f, 0.5f, 0.5f, 0.5f };
    GLint ione[4] = { 1, 1, 1, 1 };

    glLightf(BAD_LIGHT, GL_SPOT_EXPONENT, 1.0f);
    CHECK_ERROR(GL_INVALID_ENUM);
    glLighti(BAD_LIGHT, GL_SPOT_EXPONENT, 1);
    CHECK_ERROR(GL_INVALID_ENUM);
    glLightfv(BAD_LIGHT, GL_AMBIENT, one);
    CHECK_ERROR(GL_INVALID_ENUM);
    glLightiv(BAD_LIGHT, GL_AMBIENT, ione);
    CHECK_ERROR(GL_INVALID_ENUM);
    glLightf(GL_LIGHT0 - 1, GL_SPOT_EXPONENT, 1.0f);
    CHECK_ERROR(GL_INVALID_ENUM);
    glGetLightfv(BAD_LIGHT, GL_AMBIENT, fs);
    CHECK_ERROR(GL_INVALID_ENUM);
    glGetLightiv(BAD_LIGHT, GL_AMBIENT, is);
    CHECK_ERROR(GL_INVALID_ENUM);
    CHECK(fs[0] == 55.0f && is[0] == 55);

    glLightf(GL_LIGHT0, GL_SHININESS, 1.0f);
    CHECK_ERROR(GL_INVALID_ENUM);
    glLightf(GL_LIGHT0, BAD_ENUM, 1.0f);
    CHECK_ERROR(GL_INVALID_ENUM);
    glLighti(GL_LIGHT0, GL_EMISSION, 1);
    CHECK_ERROR(GL_INVALID_ENUM);
    glLightfv(GL_LIGHT0, GL_EMISSION, one);
    CHECK_ERROR(GL_INVALID_ENUM);
    glLightiv(GL_LIGHT0, BAD_ENUM, ione);
    CHECK_ERROR(GL_INVALID_ENUM);
    glGetLightfv(GL_LIGHT0, GL_SHININESS, fs);
    CHECK_ERROR(GL_INVALID_ENUM);
    glGetLightiv(GL_LIGHT0, BAD_ENUM, is);
    CHECK_ERROR(GL_INVALID_ENUM);
    CHECK(fs[0] == 55.0f && is[0] == 55);
    CHECK(light_is4(GL_LIGHT0, GL_AMBIENT, 0.0f, 0.0f, 0.0f, 1.0f));

    glEnable(BAD_LIGHT);
    CHECK_ERROR(GL_INVALID_ENUM);
    CHECK(glIsEnabled(BAD_LIGHT) == GL_FALSE);
    CHECK_ERROR(GL_INVALID_ENUM);

    glLightModelf(BAD_ENUM, 1.0f);
    CHECK_ERROR(GL_INVALID_ENUM);
    glLightModeli(GL_SHININESS, 1);
    CHECK_ERROR(GL_INVALID_ENUM);
    glLightModelfv(BAD_ENUM, one);
    CHECK_ERROR(GL_INVALID_ENUM);
    glLightModeliv(GL_AMBIENT, ione);
    CHECK_ERROR(GL_INVALID_ENUM);
    glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, BAD_ENUM);
    CHECK_ERROR(GL_INVALID_ENUM);
    glLightModelf(GL_LIGHT_MODEL_COLOR_CONTROL, 0.0f);
    CHECK_ERROR(GL_INVALID_ENUM);
    {
        GLint cc = GL_SMOOTH;
        glLightModeliv(GL_LIGHT_MODEL_COLOR_CONTROL, &cc);
        CHECK_ERROR(GL_INVALID_ENUM);
    }
    CHECK(get_int(GL_LIGHT_MODEL_COLOR_CONTROL) == GL_SINGLE_COLOR);

    glMaterialf(BAD_ENUM, GL_SHININESS, 1.0f);
    CHECK_ERROR(GL_INVALID_ENUM);
    glMateriali(GL_LEFT, GL_SHININESS, 1);
    CHECK_ERROR(GL_INVALID_ENUM);
    glMaterialfv(GL_FRONT_LEFT, GL_DIFFUSE, one);
    CHECK_ERROR(GL_INVALID_ENUM);
    glMaterialiv(BAD_ENUM, GL_DIFFUSE, ione);
    CHECK_ERROR(GL_INVALID_ENUM);
    glMaterialf(GL_FRONT, GL_SPOT_EXPONENT, 1.0f);
    CHECK_ERROR(GL_INVALID_ENUM);
    glMaterialfv(GL_FRONT, GL_POSITION, one);
    CHECK_ERROR(GL_INVALID_ENUM);
    glMaterialiv(GL_BACK, BAD_ENUM, ione);
    CHECK_ERROR(GL_INVALID_ENUM);
    CHECK(material_is4(GL_FRONT, GL_DIFFUSE, 0.1f, 0.2f, 0.3f, 0.4f));

    glGetMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, fs);
    CHECK_ERROR(GL_INVALID_ENUM);
    glGetMaterialiv(GL_FRONT_AND_BACK, GL_DIFFUSE, is);
    CHECK_ERROR(GL_INVALID_ENUM);
    glGetMaterialfv(BAD_ENUM, GL_DIFFUSE, fs);
    CHECK_ERROR(GL_INVALID_ENUM);
    glGetMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, fs);
    CHECK_ERROR(GL_INVALID_ENUM);
    glGetMaterialiv(GL_BACK, GL_POSITION, is);
    CHECK_ERROR(GL_INVALID_ENUM);
    CHECK(fs[0] == 55.0f && is[0] == 55);

    glColorMaterial(BAD_ENUM, GL_DIFFUSE);
    CHECK_ERROR(GL_INVALID_ENUM);
    glColorMaterial(GL_FRONT, GL_SHININESS);
    CHECK_ERROR(GL_INVALID_ENUM);
    glColorMaterial(GL_FRONT, GL_COLOR_INDEXES);
    CHECK_ERROR(GL_INVALID_ENUM);
    glColorMaterial(GL_FRONT, BAD_ENUM);
    CHECK_ERROR(GL_INVALID_ENUM);
    CHECK(get_int(GL_COLOR_MATERIAL_FACE) == GL_FRONT_AND_BACK);
    CHECK(get_int(GL_COLOR_MATERIAL_PARAMETER) == GL_AMBIENT_AND_DIFFUSE);
}

#ifndef SKIP_NULL_POINTER_CHECKS
/* Null pointers: GL_INVALID_VALUE, nothing changed (Mesa would crash). */
static void null_pointers(void)
{
    glLightfv(GL_LIGHT0, GL_AMBIENT, NULL);
    CHECK_ERROR(GL_INVALID_VALUE);
    glLightiv(GL_LIGHT0, GL_POSITION, NULL);
    CHECK_ERROR(GL_INVALID_VALUE);
    glGetLightfv(GL_LIGHT0, GL_DIFFUSE, NULL);
    CHECK_ERROR(GL_INVALID_VALUE);
    glGetLightiv(GL_LIGHT0, GL_SPOT_CUTOFF, NULL);
    CHECK_ERROR(GL_INVALID_VALUE);
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, NULL);
    CHECK_ERROR(GL_INVALID_VALUE);
    glLightModeliv(GL_LIGHT_MODEL_TWO_SIDE, NULL);
    CHECK_ERROR(GL_INVALID_VALUE);
    glMaterialfv(GL_FRONT, GL_SHININESS, NULL);
    CHECK_ERROR(GL_INVALID_VALUE);
    glMaterialiv(GL_BACK, GL_AMBIENT, NULL);
    CHECK_ERROR(GL_INVALID_VALUE);
    glGetMaterialfv(GL_FRONT, GL_EMISSION, NULL);
    CHECK_ERROR(GL_INVALID_VALUE);
    glGetMaterialiv(GL_BACK, GL_SHININESS, NULL);
    CHECK_ERROR(GL_INVALID_VALUE);
    /* the enum is checked before the pointer */
    glLightfv(BAD_LIGHT, GL_AMBIENT, NULL);
    CHECK_ERROR(GL_INVALID_ENUM);
    glMaterialfv(GL_FRONT, BAD_ENUM, NULL);
    CHECK_ERROR(GL_INVALID_ENUM);
    CHECK(light_is4(GL_LIGHT0, GL_AMBIENT, 0.0f, 0.0f, 0.0f, 1.0f));
    CHECK(light_is4(GL_LIGHT0, GL_POSITION, 0.0f, 0.0f, 1.0f, 0.0f));
    CHECK(material_is1(GL_FRONT, GL_SHININESS, 0.0f));
    CHECK(get_bool(GL_LIGHT_MODEL_TWO_SIDE) == GL_FALSE);
}
#endif

/* Between glBegin and glEnd only glMaterial is allowed. */
static void inside_begin_end(void)
{
    GLfloat v[4] = { 0.9f, 0.9f, 0.9f, 0.9f };
    GLfloat fs[4] = { 55.0f, 55.0f, 55.0f, 55.0f };
    GLint is[4] = { 55, 55, 55, 55 };

    glBegin(GL_POINTS);
    glLightf(GL_LIGHT0, GL_SPOT_EXPONENT, 3.0f);
    glEnd();
    CHECK_ERROR(GL_INVALID_OPERATION);
    glBegin(GL_POINTS);
    glLightfv(GL_LIGHT0, GL_AMBIENT, v);
    glEnd();
    CHECK_ERROR(GL_INVALID_OPERATION);
    glBegin(GL_POINTS);
    glLighti(GL_LIGHT0, GL_SPOT_CUTOFF, 10);
    glEnd();
    CHECK_ERROR(GL_INVALID_OPERATION);
    CHECK(light_is1(GL_LIGHT0, GL_SPOT_EXPONENT, 7.0f));
    CHECK(light_is1(GL_LIGHT0, GL_SPOT_CUTOFF, 45.0f));
    CHECK(light_is4(GL_LIGHT0, GL_AMBIENT, 0.0f, 0.0f, 0.0f, 1.0f));

    glBegin(GL_TRIANGLES);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, 1);
    glEnd();
    CHECK_ERROR(GL_INVALID_OPERATION);
    glBegin(GL_TRIANGLES);
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, v);
    glEnd();
    CHECK_ERROR(GL_INVALID_OPERATION);
    CHECK(get_bool(GL_LIGHT_MODEL_TWO_SIDE) == GL_FALSE);
    {
        GLfloat a[4];
        glGetFloatv(GL_LIGHT_MODEL_AMBIENT, a);
        CHECK(a[0] == 0.2f && a[3] == 1.0f);
    }

    glBegin(GL_LINES);
    glColorMaterial(GL_BACK, GL_EMISSION);
    glEnd();
    CHECK_ERROR(GL_INVALID_OPERATION);
    CHECK(get_int(GL_COLOR_MATERIAL_FACE) == GL_FRONT_AND_BACK);
    CHECK(get_int(GL_COLOR_MATERIAL_PARAMETER) == GL_AMBIENT_AND_DIFFUSE);

    glBegin(GL_POINTS);
    glGetLightfv(GL_LIGHT0, GL_DIFFUSE, fs);
    glEnd();
    CHECK_ERROR(GL_INVALID_OPERATION);
    glBegin(GL_POINTS);
    glGetLightiv(GL_LIGHT0, GL_DIFFUSE, is);
    glEnd();
    CHECK_ERROR(GL_INVALID_OPERATION);
    glBegin(GL_POINTS);
    glGetMaterialfv(GL_FRONT, GL_DIFFUSE, fs);
    glEnd();
    CHECK_ERROR(GL_INVALID_OPERATION);
    glBegin(GL_POINTS);
    glGetMaterialiv(GL_FRONT, GL_DIFFUSE, is);
    glEnd();
    CHECK_ERROR(GL_INVALID_OPERATION);
    CHECK(fs[0] == 55.0f && is[0] == 55);

    /* glMaterial is allowed inside; the last value is current after glEnd */
    glBegin(GL_POINTS);
    glMaterialf(GL_FRONT, GL_SHININESS, 33.0f);
    glVertex2f(0.0f, 0.0f);
    glMaterialfv(GL_BACK, GL_EMISSION, v);
    glVertex2f(0.5f, 0.0f);
    glEnd();
    CHECK(glGetError() == GL_NO_ERROR);
    CHECK(material_is1(GL_FRONT, GL_SHININESS, 33.0f));
    CHECK(material_is4(GL_BACK, GL_EMISSION, 0.9f, 0.9f, 0.9f, 0.9f));
    /* and its range check still applies there */
    glBegin(GL_POINTS);
    glMaterialf(GL_FRONT, GL_SHININESS, 300.0f);
    glVertex2f(0.0f, 0.0f);
    glEnd();
    CHECK_ERROR(GL_INVALID_VALUE);
    CHECK(material_is1(GL_FRONT, GL_SHININESS, 33.0f));
}

int main(void)
{
    unsigned char *buffer = calloc(32 * 32 * 4, 1);
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, NULL);
    CHECK(ctx != NULL);
    CHECK(OSMesaMakeCurrent(ctx, buffer, GL_UNSIGNED_BYTE, 32, 32));
    CHECK(glGetError() == GL_NO_ERROR);

    defaults();
    eye_space();
    set_and_get();
    bad_values();
    bad_enums();
#ifndef SKIP_NULL_POINTER_CHECKS
    null_pointers();
#endif
    inside_begin_end();

    OSMesaDestroyContext(ctx);
    free(buffer);
    return check_summary();
}

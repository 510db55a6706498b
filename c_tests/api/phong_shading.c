/* GL_WIN_phong_shading and GL_FIXEDGL_torrance_sparrow through the C API: both named in
 * GL_EXTENSIONS; glShadeModel(GL_PHONG_WIN) and glHint(GL_PHONG_HINT_WIN) set and read back;
 * the specular and Fresnel models and the per-face roughness and F0 set, clamped and read back
 * in float and integer form; bad enums rejected with the state unchanged; unlit Phong draws
 * the same bytes as GL_SMOOTH; a lit Phong quad draws a highlight Gouraud misses.
 * Our own enums are defined here when Mesa's headers lack them (the file must compile there). */
#include <GL/gl.h>
#include <GL/osmesa.h>
#include <stdlib.h>
#include <string.h>

#include "check.h"

#ifndef GL_PHONG_WIN
#define GL_PHONG_WIN 0x80EA
#define GL_PHONG_HINT_WIN 0x80EB
#endif
#ifndef GL_FIXEDGL_SPECULAR_MODEL
#define GL_FIXEDGL_SPECULAR_MODEL 0xF1D0
#define GL_FIXEDGL_BLINN_PHONG 0xF1D1
#define GL_FIXEDGL_TORRANCE_SPARROW 0xF1D2
#define GL_FIXEDGL_ROUGHNESS 0xF1D3
#define GL_FIXEDGL_FRESNEL_F0 0xF1D4
#define GL_FIXEDGL_FRESNEL_MODEL 0xF1D5
#define GL_FIXEDGL_FRESNEL_SCHLICK 0xF1D6
#define GL_FIXEDGL_FRESNEL_EXACT 0xF1D7
#endif

#define SIZE 32

static GLint get_int(GLenum pname)
{
    GLint v = -777;
    glGetIntegerv(pname, &v);
    return v;
}

static GLfloat material(GLenum face, GLenum pname)
{
    GLfloat v[4] = {-777.0f, -777.0f, -777.0f, -777.0f};
    glGetMaterialfv(face, pname, v);
    return v[1] == -777.0f ? v[0] : -888.0f;
}

static void extensions(void)
{
    const char *ext = (const char *)glGetString(GL_EXTENSIONS);
    CHECK(ext != NULL && strstr(ext, "GL_WIN_phong_shading") != NULL);
    CHECK(ext != NULL && strstr(ext, "GL_FIXEDGL_torrance_sparrow") != NULL);
}

static void state(void)
{
    GLint iv[2] = {-777, -777};
    CHECK(get_int(GL_SHADE_MODEL) == GL_SMOOTH);
    glShadeModel(GL_PHONG_WIN);
    CHECK(get_int(GL_SHADE_MODEL) == GL_PHONG_WIN);
    glShadeModel(0x7fff);
    CHECK_ERROR(GL_INVALID_ENUM);
    CHECK(get_int(GL_SHADE_MODEL) == GL_PHONG_WIN);
    glShadeModel(GL_SMOOTH);

    CHECK(get_int(GL_PHONG_HINT_WIN) == GL_DONT_CARE);
    glHint(GL_PHONG_HINT_WIN, GL_NICEST);
    CHECK(get_int(GL_PHONG_HINT_WIN) == GL_NICEST);

    CHECK(get_int(GL_FIXEDGL_SPECULAR_MODEL) == GL_FIXEDGL_BLINN_PHONG);
    CHECK(get_int(GL_FIXEDGL_FRESNEL_MODEL) == GL_FIXEDGL_FRESNEL_SCHLICK);
    glLightModeli(GL_FIXEDGL_SPECULAR_MODEL, GL_FIXEDGL_FRESNEL_EXACT);
    CHECK_ERROR(GL_INVALID_ENUM);
    glLightModeli(GL_FIXEDGL_FRESNEL_MODEL, GL_FIXEDGL_TORRANCE_SPARROW);
    CHECK_ERROR(GL_INVALID_ENUM);
    glLightModeli(GL_FIXEDGL_SPECULAR_MODEL, GL_FIXEDGL_TORRANCE_SPARROW);
    glLightModelf(GL_FIXEDGL_FRESNEL_MODEL, (GLfloat)GL_FIXEDGL_FRESNEL_EXACT);
    CHECK(glGetError() == GL_NO_ERROR);
    CHECK(get_int(GL_FIXEDGL_SPECULAR_MODEL) == GL_FIXEDGL_TORRANCE_SPARROW);
    CHECK(get_int(GL_FIXEDGL_FRESNEL_MODEL) == GL_FIXEDGL_FRESNEL_EXACT);

    CHECK(material(GL_FRONT, GL_FIXEDGL_ROUGHNESS) == 0.3f);
    CHECK(material(GL_BACK, GL_FIXEDGL_FRESNEL_F0) == 0.04f);
    glMaterialf(GL_FRONT, GL_FIXEDGL_ROUGHNESS, 7.0f);
    CHECK(material(GL_FRONT, GL_FIXEDGL_ROUGHNESS) == 1.0f);
    glMaterialf(GL_FRONT, GL_FIXEDGL_ROUGHNESS, 0.0f);
    CHECK(material(GL_FRONT, GL_FIXEDGL_ROUGHNESS) == 1e-4f);
    CHECK(material(GL_BACK, GL_FIXEDGL_ROUGHNESS) == 0.3f);
    glMaterialf(GL_FRONT_AND_BACK, GL_FIXEDGL_FRESNEL_F0, -1.0f);
    CHECK(material(GL_BACK, GL_FIXEDGL_FRESNEL_F0) == 0.0f);
    glMateriali(GL_FRONT_AND_BACK, GL_FIXEDGL_FRESNEL_F0, 1);
    glGetMaterialiv(GL_FRONT, GL_FIXEDGL_FRESNEL_F0, iv);
    CHECK(iv[0] == 1 && iv[1] == -777);
    CHECK(glGetError() == GL_NO_ERROR);

    /* GL_LIGHTING_BIT carries all of it. */
    glPushAttrib(GL_LIGHTING_BIT);
    glLightModeli(GL_FIXEDGL_SPECULAR_MODEL, GL_FIXEDGL_BLINN_PHONG);
    glMaterialf(GL_FRONT, GL_FIXEDGL_ROUGHNESS, 0.5f);
    glShadeModel(GL_PHONG_WIN);
    glPopAttrib();
    CHECK(get_int(GL_FIXEDGL_SPECULAR_MODEL) == GL_FIXEDGL_TORRANCE_SPARROW);
    CHECK(material(GL_FRONT, GL_FIXEDGL_ROUGHNESS) == 1e-4f);
    CHECK(get_int(GL_SHADE_MODEL) == GL_SMOOTH);
    glLightModeli(GL_FIXEDGL_SPECULAR_MODEL, GL_FIXEDGL_BLINN_PHONG);
    CHECK(glGetError() == GL_NO_ERROR);
}

static void quad(float z)
{
    glBegin(GL_QUADS);
    glColor3f(1.0f, 0.2f, 0.2f);
    glVertex3f(-0.9f, -0.9f, z);
    glColor3f(0.2f, 1.0f, 0.2f);
    glVertex3f(0.9f, -0.9f, z);
    glColor3f(0.2f, 0.2f, 1.0f);
    glVertex3f(0.9f, 0.9f, z);
    glColor3f(1.0f, 1.0f, 0.2f);
    glVertex3f(-0.9f, 0.9f, z);
    glEnd();
}

static void draw(unsigned char *buffer, GLenum mode, int lit, unsigned char *out)
{
    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glShadeModel(mode);
    if (lit) {
        /* A close light over the middle of a 1-quad plane: the highlight falls inside the
         * quad, where Gouraud's vertex colours cannot show it. */
        GLfloat position[4] = {0.0f, 0.0f, 0.4f, 1.0f};
        GLfloat white[4] = {1.0f, 1.0f, 1.0f, 1.0f};
        glEnable(GL_LIGHTING);
        glEnable(GL_LIGHT0);
        glLightfv(GL_LIGHT0, GL_POSITION, position);
        glMaterialfv(GL_FRONT, GL_SPECULAR, white);
        glMaterialf(GL_FRONT, GL_SHININESS, 60.0f);
        glNormal3f(0.0f, 0.0f, 1.0f);
    } else {
        glDisable(GL_LIGHTING);
    }
    quad(0.0f);
    glFinish();
    memcpy(out, buffer, SIZE * SIZE * 4);
}

static void rendering(unsigned char *buffer)
{
    unsigned char *smooth = malloc(SIZE * SIZE * 4), *phong = malloc(SIZE * SIZE * 4);
    int centre = ((SIZE / 2) * SIZE + SIZE / 2) * 4;
    draw(buffer, GL_SMOOTH, 0, smooth);
    draw(buffer, GL_PHONG_WIN, 0, phong);
    CHECK(memcmp(smooth, phong, SIZE * SIZE * 4) == 0);
    draw(buffer, GL_SMOOTH, 1, smooth);
    draw(buffer, GL_PHONG_WIN, 1, phong);
    /* The highlight at the centre: white with Phong, dim with Gouraud. */
    CHECK(phong[centre] == 255 && phong[centre + 1] == 255 && phong[centre + 2] == 255);
    CHECK(smooth[centre] < 128);
    CHECK(glGetError() == GL_NO_ERROR);
    free(smooth);
    free(phong);
}

int main(void)
{
    unsigned char *buffer = calloc(SIZE * SIZE * 4, 1);
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, NULL);
    CHECK(ctx != NULL);
    CHECK(OSMesaMakeCurrent(ctx, buffer, GL_UNSIGNED_BYTE, SIZE, SIZE));
    CHECK(glGetError() == GL_NO_ERROR);

    extensions();
    state();
    rendering(buffer);

    OSMesaDestroyContext(ctx);
    free(buffer);
    return check_summary();
}

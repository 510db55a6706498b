/*
 * light_common.h - shared helpers for the light_* scenes (include after ../scene.h).
 *
 * Geometry with per-vertex normals: a latitude/longitude sphere drawn as triangle strips
 * (counter-clockwise seen from outside, normal = unit position), a tessellated plane in z = 0
 * facing +z, an open cylinder around the y axis and a twisted ribbon. Plus short forms of
 * glLightfv/glMaterialfv with four values and a reset of every light, material and
 * light-model parameter to the GL defaults, so that draw() gives the same image on every
 * frame whatever the previous frame left behind.
 */
#ifndef FIXEDGL_LIGHT_COMMON_H
#define FIXEDGL_LIGHT_COMMON_H

#include <math.h>

#define LIGHT_PI 3.14159265358979323846f

static inline void light4(GLenum light, GLenum pname, float a, float b, float c, float d)
{
    GLfloat v[4];
    v[0] = a; v[1] = b; v[2] = c; v[3] = d;
    glLightfv(light, pname, v);
}

static inline void light3(GLenum light, GLenum pname, float a, float b, float c)
{
    GLfloat v[3];
    v[0] = a; v[1] = b; v[2] = c;
    glLightfv(light, pname, v);
}

static inline void mat4(GLenum face, GLenum pname, float a, float b, float c, float d)
{
    GLfloat v[4];
    v[0] = a; v[1] = b; v[2] = c; v[3] = d;
    glMaterialfv(face, pname, v);
}

static inline void model_ambient(float r, float g, float b)
{
    GLfloat v[4];
    v[0] = r; v[1] = g; v[2] = b; v[3] = 1.0f;
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, v);
}

/* Every light back to its default (set under an identity modelview) and disabled. */
static inline void light_reset_lights(void)
{
    int i;
    glMatrixMode(GL_MODELVIEW);
    glPushMatrix();
    glLoadIdentity();
    for (i = 0; i < 8; i++) {
        GLenum l = (GLenum)(GL_LIGHT0 + i);
        float on = i == 0 ? 1.0f : 0.0f;
        light4(l, GL_AMBIENT, 0.0f, 0.0f, 0.0f, 1.0f);
        light4(l, GL_DIFFUSE, on, on, on, 1.0f);
        light4(l, GL_SPECULAR, on, on, on, 1.0f);
        light4(l, GL_POSITION, 0.0f, 0.0f, 1.0f, 0.0f);
        light3(l, GL_SPOT_DIRECTION, 0.0f, 0.0f, -1.0f);
        glLightf(l, GL_SPOT_EXPONENT, 0.0f);
        glLightf(l, GL_SPOT_CUTOFF, 180.0f);
        glLightf(l, GL_CONSTANT_ATTENUATION, 1.0f);
        glLightf(l, GL_LINEAR_ATTENUATION, 0.0f);
        glLightf(l, GL_QUADRATIC_ATTENUATION, 0.0f);
        glDisable(l);
    }
    glPopMatrix();
}

/* Front and back material back to the defaults (colour material must be off). */
static inline void light_reset_material(void)
{
    mat4(GL_FRONT_AND_BACK, GL_AMBIENT, 0.2f, 0.2f, 0.2f, 1.0f);
    mat4(GL_FRONT_AND_BACK, GL_DIFFUSE, 0.8f, 0.8f, 0.8f, 1.0f);
    mat4(GL_FRONT_AND_BACK, GL_SPECULAR, 0.0f, 0.0f, 0.0f, 1.0f);
    mat4(GL_FRONT_AND_BACK, GL_EMISSION, 0.0f, 0.0f, 0.0f, 1.0f);
    glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 0.0f);
}

/* All lighting state to the defaults (lighting itself left enabled or not as it was). */
static inline void light_reset_all(void)
{
    glDisable(GL_COLOR_MATERIAL);
    glColorMaterial(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE);
    light_reset_lights();
    light_reset_material();
    model_ambient(0.2f, 0.2f, 0.2f);
    glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, GL_FALSE);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_FALSE);
    glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SINGLE_COLOR);
    glDisable(GL_NORMALIZE);
    glDisable(GL_RESCALE_NORMAL);
    glColor4f(1.0f, 1.0f, 1.0f, 1.0f);
    glNormal3f(0.0f, 0.0f, 1.0f);
}

/* Vertex of the sphere of radius r at latitude stack i of `stacks` (0 = south pole) and
 * longitude slice j of `slices` (longitude 0 faces +z, increasing towards +x). The normal is
 * the unit position times nscale; with `colored` the vertex also gets the colour
 * (0.5 + 0.5 n) * cscale with alpha 1. */
static inline void light_sphere_point(int i, int stacks, int j, int slices, float r,
                                      float nscale, int colored, float cscale)
{
    float lat = -0.5f * LIGHT_PI + LIGHT_PI * (float)i / (float)stacks;
    float lon = 2.0f * LIGHT_PI * (float)(j % slices) / (float)slices;
    float cl = cosf(lat);
    float nx = cl * sinf(lon), ny = sinf(lat), nz = cl * cosf(lon);
    if (colored)
        glColor4f((0.5f + 0.5f * nx) * cscale, (0.5f + 0.5f * ny) * cscale,
                  (0.5f + 0.5f * nz) * cscale, 1.0f);
    glNormal3f(nx * nscale, ny * nscale, nz * nscale);
    glVertex3f(r * nx, r * ny, r * nz);
}

/* Sphere of radius r at the origin: one triangle strip per stack, counter-clockwise seen
 * from outside. With GL_FLAT each triangle takes the normal of its last vertex. */
static inline void light_sphere_ex(float r, int slices, int stacks, float nscale, int colored,
                                   float cscale)
{
    int i, j;
    for (i = 0; i < stacks; i++) {
        glBegin(GL_TRIANGLE_STRIP);
        for (j = 0; j <= slices; j++) {
            light_sphere_point(i + 1, stacks, j, slices, r, nscale, colored, cscale);
            light_sphere_point(i, stacks, j, slices, r, nscale, colored, cscale);
        }
        glEnd();
    }
}

static inline void light_sphere(float r, int slices, int stacks)
{
    light_sphere_ex(r, slices, stacks, 1.0f, 0, 1.0f);
}

/* Plane [x0,x1]x[y0,y1] in z = 0 with normal (0,0,1), n x n cells, one triangle strip per
 * row of cells, counter-clockwise seen from +z. */
static inline void light_plane(float x0, float y0, float x1, float y1, int n)
{
    int i, j;
    glNormal3f(0.0f, 0.0f, 1.0f);
    for (j = 0; j < n; j++) {
        float ya = y0 + (y1 - y0) * (float)j / (float)n;
        float yb = y0 + (y1 - y0) * (float)(j + 1) / (float)n;
        glBegin(GL_TRIANGLE_STRIP);
        for (i = 0; i <= n; i++) {
            float x = x0 + (x1 - x0) * (float)i / (float)n;
            glVertex3f(x, yb, 0.0f);
            glVertex3f(x, ya, 0.0f);
        }
        glEnd();
    }
}

/* Open cylinder of radius r around the y axis from y0 to y1, outward normals, `slices`
 * segments around and `rings` along; counter-clockwise seen from outside. */
static inline void light_cylinder(float r, float y0, float y1, int slices, int rings)
{
    int i, j;
    for (i = 0; i < rings; i++) {
        float ya = y0 + (y1 - y0) * (float)i / (float)rings;
        float yb = y0 + (y1 - y0) * (float)(i + 1) / (float)rings;
        glBegin(GL_QUAD_STRIP);
        for (j = 0; j <= slices; j++) {
            float a = 2.0f * LIGHT_PI * (float)(j % slices) / (float)slices;
            float s = sinf(a), c = cosf(a);
            glNormal3f(s, 0.0f, c);
            glVertex3f(r * s, yb, r * c);
            glVertex3f(r * s, ya, r * c);
        }
        glEnd();
    }
}

#endif /* FIXEDGL_LIGHT_COMMON_H */

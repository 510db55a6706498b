/*
 * extreme_common.h - shared helpers for the extreme_* scenes (include after ../scene.h).
 *
 * Tiles (a viewport per case, each with its own identity projection), a "normal disc": a
 * tessellated square whose per-vertex normals sweep a whole sphere of directions (front
 * hemisphere inside the unit disc, back hemisphere outside it), so that one tile shows every
 * value of n.L and n.h a light can produce, and a reset of the lighting state to GL defaults
 * so that draw() gives the same image on every frame.
 */
#ifndef FIXEDGL_EXTREME_COMMON_H
#define FIXEDGL_EXTREME_COMMON_H

#include <math.h>

static inline void ex_light4(GLenum light, GLenum pname, float a, float b, float c, float d)
{
    GLfloat v[4];
    v[0] = a; v[1] = b; v[2] = c; v[3] = d;
    glLightfv(light, pname, v);
}

static inline void ex_mat4(GLenum face, GLenum pname, float a, float b, float c, float d)
{
    GLfloat v[4];
    v[0] = a; v[1] = b; v[2] = c; v[3] = d;
    glMaterialfv(face, pname, v);
}

/* Viewport tile (col, row) of a grid of n x n tiles over the scene. */
static inline void ex_tile(int col, int row, int n)
{
    int w = SCENE_WIDTH / n, h = SCENE_HEIGHT / n;
    glViewport(col * w, row * h, w, h);
    glScissor(col * w, row * h, w, h);
}

/* Lights, materials and light model to the GL defaults (under an identity modelview), all
 * lights disabled, lighting, normalize and colour material off. */
static inline void ex_reset(void)
{
    int i;
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    for (i = 0; i < 8; i++) {
        GLenum l = (GLenum)(GL_LIGHT0 + i);
        float on = i == 0 ? 1.0f : 0.0f;
        ex_light4(l, GL_AMBIENT, 0.0f, 0.0f, 0.0f, 1.0f);
        ex_light4(l, GL_DIFFUSE, on, on, on, 1.0f);
        ex_light4(l, GL_SPECULAR, on, on, on, 1.0f);
        ex_light4(l, GL_POSITION, 0.0f, 0.0f, 1.0f, 0.0f);
        ex_light4(l, GL_SPOT_DIRECTION, 0.0f, 0.0f, -1.0f, 0.0f);
        glLightf(l, GL_SPOT_EXPONENT, 0.0f);
        glLightf(l, GL_SPOT_CUTOFF, 180.0f);
        glLightf(l, GL_CONSTANT_ATTENUATION, 1.0f);
        glLightf(l, GL_LINEAR_ATTENUATION, 0.0f);
        glLightf(l, GL_QUADRATIC_ATTENUATION, 0.0f);
        glDisable(l);
    }
    ex_mat4(GL_FRONT_AND_BACK, GL_AMBIENT, 0.2f, 0.2f, 0.2f, 1.0f);
    ex_mat4(GL_FRONT_AND_BACK, GL_DIFFUSE, 0.8f, 0.8f, 0.8f, 1.0f);
    ex_mat4(GL_FRONT_AND_BACK, GL_SPECULAR, 0.0f, 0.0f, 0.0f, 1.0f);
    ex_mat4(GL_FRONT_AND_BACK, GL_EMISSION, 0.0f, 0.0f, 0.0f, 1.0f);
    glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 0.0f);
    {
        GLfloat a[4] = { 0.2f, 0.2f, 0.2f, 1.0f };
        glLightModelfv(GL_LIGHT_MODEL_AMBIENT, a);
    }
    glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, 0);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, 0);
    glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SINGLE_COLOR);
    glDisable(GL_COLOR_MATERIAL);
    glDisable(GL_NORMALIZE);
    glDisable(GL_RESCALE_NORMAL);
    glDisable(GL_LIGHTING);
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_CULL_FACE);
    glShadeModel(GL_SMOOTH);
}

/* The normal of grid point (u, v) in [-1, 1]^2: inside the unit disc the front hemisphere
 * (z >= 0), outside it the back hemisphere folded in, so every direction appears. */
static inline void ex_disc_normal(float u, float v, float out[3])
{
    float r2 = u * u + v * v;
    if (r2 <= 1.0f) {
        out[0] = u; out[1] = v; out[2] = sqrtf(1.0f - r2);
    } else {
        float r = sqrtf(r2), s = (2.0f - r) / r; /* radius 1..sqrt2 -> back, rim to pole */
        float q = s * s * r2;
        if (q > 1.0f) q = 1.0f;
        out[0] = u * s; out[1] = v * s; out[2] = -sqrtf(1.0f - q);
    }
}

/* The square [x0,x1]x[y0,y1] at depth z in `cells` x `cells` quads, normals from
 * ex_disc_normal scaled by `nscale` (to test unnormalised and extreme normals). */
static inline void ex_normal_disc(float x0, float y0, float x1, float y1, float z, int cells,
                                  float nscale)
{
    int i, j;
    for (j = 0; j < cells; j++) {
        glBegin(GL_QUAD_STRIP);
        for (i = 0; i <= cells; i++) {
            float u = -1.0f + 2.0f * (float)i / (float)cells;
            int k;
            for (k = 1; k >= 0; k--) {
                float v = -1.0f + 2.0f * (float)(j + k) / (float)cells;
                float n[3];
                ex_disc_normal(u, v, n);
                glNormal3f(n[0] * nscale, n[1] * nscale, n[2] * nscale);
                glVertex3f(x0 + (x1 - x0) * (u + 1.0f) * 0.5f, y0 + (y1 - y0) * (v + 1.0f) * 0.5f,
                           z);
            }
        }
        glEnd();
    }
}

/* A flat plane facing +z over [x0,x1]x[y0,y1] at depth z, in `cells` x `cells` quads. */
static inline void ex_plane(float x0, float y0, float x1, float y1, float z, int cells)
{
    int i, j;
    glNormal3f(0.0f, 0.0f, 1.0f);
    for (j = 0; j < cells; j++) {
        float ya = y0 + (y1 - y0) * (float)j / (float)cells;
        float yb = y0 + (y1 - y0) * (float)(j + 1) / (float)cells;
        glBegin(GL_QUAD_STRIP);
        for (i = 0; i <= cells; i++) {
            float x = x0 + (x1 - x0) * (float)i / (float)cells;
            glVertex3f(x, yb, z);
            glVertex3f(x, ya, z);
        }
        glEnd();
    }
}

#endif /* FIXEDGL_EXTREME_COMMON_H */

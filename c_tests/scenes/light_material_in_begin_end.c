/* fixedgl-scene: size 256x256 budget_gt1_pct 0.02 */
/* glMaterial between glBegin and glEnd, changing per vertex: a 32x16 sphere whose diffuse colour follows the longitude and whose specular colour and shininess (4 to 100) change per stack; a sphere with GL_COLOR_MATERIAL tracking DIFFUSE from per-vertex glColor, where the per-vertex glMaterial(DIFFUSE) calls are ignored but glMaterial(SPECULAR/SHININESS) are honoured; a flat-shaded plane whose emission changes per vertex (the provoking vertex's material wins); and a smooth strip with per-vertex AMBIENT_AND_DIFFUSE. */
#define SCENE_WIDTH 256
#define SCENE_HEIGHT 256
#include "../scene.h"
#include "light_common.h"

static void setup(void)
{
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0.0, 2.0, 0.0, 2.0, -3.0, 3.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
}

static void hue(int j, int n, float *rgb)
{
    float a = 2.0f * LIGHT_PI * (float)j / (float)n;
    rgb[0] = 0.5f + 0.45f * cosf(a);
    rgb[1] = 0.5f + 0.45f * cosf(a - 2.0944f);
    rgb[2] = 0.5f + 0.45f * cosf(a + 2.0944f);
}

static void material_vertex(int i, int stacks, int j, int slices, int with_color)
{
    float c[3];
    float t = (float)i / (float)stacks;
    hue(j, slices, c);
    if (with_color)
        glColor3f(0.2f + 0.6f * t, 0.4f, 0.9f - 0.6f * t);
    mat4(GL_FRONT, GL_DIFFUSE, c[0], c[1], c[2], 1.0f);
    mat4(GL_FRONT, GL_SPECULAR, t, 0.8f, 1.0f - t, 1.0f);
    glMaterialf(GL_FRONT, GL_SHININESS, 4.0f + 96.0f * t);
    light_sphere_point(i, stacks, j, slices, 0.45f, 1.0f, 0, 1.0f);
}

static void material_sphere(int with_color)
{
    int i, j, slices = 32, stacks = 16;
    for (i = 0; i < stacks; i++) {
        glBegin(GL_TRIANGLE_STRIP);
        for (j = 0; j <= slices; j++) {
            material_vertex(i + 1, stacks, j, slices, with_color);
            material_vertex(i, stacks, j, slices, with_color);
        }
        glEnd();
    }
}

static void draw(void)
{
    int i, j;
    glClearColor(0.1f, 0.1f, 0.15f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glShadeModel(GL_SMOOTH);
    glEnable(GL_CULL_FACE);
    glLoadIdentity();
    light_reset_all();
    glEnable(GL_LIGHTING);
    light4(GL_LIGHT0, GL_POSITION, -1.0f, 1.0f, 1.0f, 0.0f);
    glEnable(GL_LIGHT0);

    glPushMatrix();
    glTranslatef(0.5f, 1.5f, 0.0f);
    glRotatef(20.0f, 1.0f, 0.0f, 0.0f);
    material_sphere(0);
    glPopMatrix();
    light_reset_material();

    /* colour material tracks DIFFUSE: the glMaterial(DIFFUSE) calls have no effect; the colour
     * is given per vertex inside the batch (with the colour set only before glBegin, Mesa's
     * vbo would feed the batch the DIFFUSE value of the preceding glMaterial instead) */
    glColorMaterial(GL_FRONT, GL_DIFFUSE);
    glEnable(GL_COLOR_MATERIAL);
    glPushMatrix();
    glTranslatef(1.5f, 1.5f, 0.0f);
    glRotatef(20.0f, 1.0f, 0.0f, 0.0f);
    material_sphere(1);
    glPopMatrix();
    glDisable(GL_COLOR_MATERIAL);
    glColorMaterial(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE);
    glColor3f(1.0f, 1.0f, 1.0f);
    light_reset_material();

    /* flat-shaded plane, emission per vertex */
    glShadeModel(GL_FLAT);
    mat4(GL_FRONT, GL_DIFFUSE, 0.4f, 0.4f, 0.4f, 1.0f);
    glNormal3f(0.0f, 0.0f, 1.0f);
    for (j = 0; j < 8; j++) {
        glBegin(GL_TRIANGLE_STRIP);
        for (i = 0; i <= 8; i++) {
            float x = 0.05f + 0.9f * (float)i / 8.0f;
            float ya = 0.05f + 0.9f * (float)j / 8.0f, yb = 0.05f + 0.9f * (float)(j + 1) / 8.0f;
            mat4(GL_FRONT, GL_EMISSION, 0.06f * (float)i, 0.0f, 0.06f * (float)j, 1.0f);
            glVertex2f(x, yb);
            mat4(GL_FRONT, GL_EMISSION, 0.0f, 0.07f * (float)i, 0.05f * (float)(8 - j), 1.0f);
            glVertex2f(x, ya);
        }
        glEnd();
    }
    glShadeModel(GL_SMOOTH);
    light_reset_material();

    /* smooth strip, ambient and diffuse per vertex, under a positional light */
    light4(GL_LIGHT1, GL_POSITION, 1.5f, 0.5f, 0.4f, 1.0f);
    light4(GL_LIGHT1, GL_DIFFUSE, 1.0f, 1.0f, 1.0f, 1.0f);
    glEnable(GL_LIGHT1);
    glDisable(GL_LIGHT0);
    for (j = 0; j < 6; j++) {
        glBegin(GL_QUAD_STRIP);
        for (i = 0; i <= 12; i++) {
            float x = 1.05f + 0.9f * (float)i / 12.0f;
            float c[3];
            hue(i + 2 * j, 12, c);
            mat4(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, c[0], c[1], c[2], 1.0f);
            glVertex2f(x, 0.05f + 0.15f * (float)(j + 1));
            mat4(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, c[2], c[0], c[1], 1.0f);
            glVertex2f(x, 0.05f + 0.15f * (float)j);
        }
        glEnd();
    }
    light_reset_material();
}

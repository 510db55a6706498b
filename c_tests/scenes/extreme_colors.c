/* fixedgl-scene: size 256x256 budget_gt1_pct 0.02 */
/* Colours far outside [0, 1], one case per 64x64 tile: smooth triangles with vertex colours of +-1e30, +-3.4e38, +-inf, 2 and -1 (clamped per vertex before interpolation), NaN colours unlit from the current colour (0) and lit (lit colours saturate NaN to 1 on llvmpipe), colour material with out-of-range colours, materials and lights with components of 1e30 and -1e30, emission -1e30 with a light of 1e30 (inf - inf = NaN), glClearColor outside [0, 1] and with NaN/inf, out-of-range alphas. */
#define SCENE_WIDTH 256
#define SCENE_HEIGHT 256
#include "../scene.h"
#include "extreme_common.h"

static void setup(void)
{
    glEnable(GL_SCISSOR_TEST);
}

static void begin_case(int index)
{
    ex_reset();
    ex_tile(index % 4, index / 4, 4);
}

static void ctri(const float c[3][4])
{
    glBegin(GL_TRIANGLES);
    glColor4fv(c[0]);
    glNormal3f(0.0f, 0.0f, 1.0f);
    glVertex2f(-0.9f, -0.9f);
    glColor4fv(c[1]);
    glNormal3f(0.5f, 0.0f, 1.0f);
    glVertex2f(0.9f, -0.8f);
    glColor4fv(c[2]);
    glNormal3f(0.0f, 0.5f, 1.0f);
    glVertex2f(0.1f, 0.9f);
    glEnd();
}

static void lit_disc(void)
{
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    ex_light4(GL_LIGHT0, GL_POSITION, 0.3f, 0.2f, 1.0f, 0.0f);
    ex_normal_disc(-1, -1, 1, 1, 0, 24, 1.0f);
}

static void draw(void)
{
    int c = 0;
    const float inf = INFINITY, nan = NAN;
    glDisable(GL_SCISSOR_TEST);
    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glEnable(GL_SCISSOR_TEST);

    {
        const float a[3][4] = { { 2.0f, -1.0f, 0.5f, 1.0f }, { -1.0f, 2.0f, 0.5f, 1.0f },
                                { 0.5f, 0.5f, 3.0f, 1.0f } };
        begin_case(c++);
        ctri(a);
    }
    {
        const float a[3][4] = { { 1e30f, -1e30f, 0.25f, 1.0f }, { -1e30f, 1e30f, 0.75f, 1.0f },
                                { 3.4e38f, -3.4e38f, 1e-40f, 1.0f } };
        begin_case(c++);
        ctri(a);
    }
    {
        const float a[3][4] = { { inf, -inf, 0.5f, 1.0f }, { -inf, inf, 0.5f, 1.0f },
                                { 0.5f, 0.5f, inf, 1.0f } };
        begin_case(c++);
        ctri(a);
    }
    /* 3: a NaN unlit colour taken from the current colour (set before glBegin right after
     * state changes, so a constant over the draw): the channel becomes 0. A NaN colour that
     * Mesa's vbo holds per vertex (given inside glBegin/glEnd, or outside while vertices are
     * still buffered) becomes 1 on llvmpipe instead; fixedgl does not model that vbo state
     * yet, so those cases are left out (see the issue 5 report). Then infinite colours. */
    begin_case(c++);
    glColor4f(nan, 0.5f, 0.9f, 1.0f);
    glRectf(-0.9f, -0.9f, 0.0f, 0.0f);
    glColor4f(0.3f, inf, 0.9f, -inf);
    glBegin(GL_TRIANGLES);
    glVertex2f(0.0f, 0.0f); glVertex2f(0.9f, 0.0f); glVertex2f(0.45f, 0.9f);
    glEnd();
    glColor4f(-3e38f, -inf, inf, 1.0f);
    glShadeModel(GL_FLAT);
    glBegin(GL_TRIANGLES);
    glVertex2f(-0.9f, 0.9f); glVertex2f(-0.9f, 0.2f); glVertex2f(-0.2f, 0.9f);
    glEnd();

    /* 4: colour material with out-of-range colours (ambient and diffuse from the colour). */
    begin_case(c++);
    glEnable(GL_COLOR_MATERIAL);
    glColor4f(5.0f, -3.0f, 0.5f, 2.0f);
    lit_disc();

    /* 5: light diffuse 1e30, material diffuse 1e-30 (product 1, finite). */
    begin_case(c++);
    ex_mat4(GL_FRONT, GL_DIFFUSE, 1e-30f, 0.5e-30f, 1e-31f, 1.0f);
    ex_light4(GL_LIGHT0, GL_DIFFUSE, 1e30f, 1e30f, 1e30f, 1.0f);
    lit_disc();

    /* 6: light diffuse -1e30 with material 1: negative colours clamp to 0. */
    begin_case(c++);
    ex_mat4(GL_FRONT, GL_AMBIENT, 0.5f, 0.5f, 0.5f, 1.0f);
    ex_light4(GL_LIGHT0, GL_DIFFUSE, -1e30f, 0.3f, -1e30f, 1.0f);
    lit_disc();

    /* 7: emission -1e30 plus light 1e30 x material 1e10 (overflow to inf, inf - inf). */
    begin_case(c++);
    ex_mat4(GL_FRONT, GL_EMISSION, -1e30f, 0.0f, 0.2f, 1.0f);
    ex_mat4(GL_FRONT, GL_DIFFUSE, 1e10f, 0.5f, 0.5f, 1.0f);
    ex_light4(GL_LIGHT0, GL_DIFFUSE, 1e30f, 1.0f, 1.0f, 1.0f);
    lit_disc();

    /* 8: NaN in a lit material (NaN colours saturate to 1) and a NaN light specular. */
    begin_case(c++);
    ex_mat4(GL_FRONT, GL_EMISSION, nan, 0.0f, 0.0f, 1.0f);
    ex_mat4(GL_FRONT, GL_SPECULAR, 1.0f, 1.0f, 1.0f, 1.0f);
    glMaterialf(GL_FRONT, GL_SHININESS, 10.0f);
    ex_light4(GL_LIGHT0, GL_SPECULAR, 0.0f, nan, 0.0f, 1.0f);
    lit_disc();

    /* 9: lit alpha from a material diffuse alpha of -1e30 and 1e30 (two halves). */
    begin_case(c++);
    ex_mat4(GL_FRONT, GL_DIFFUSE, 0.8f, 0.6f, 0.2f, -1e30f);
    lit_disc();
    ex_mat4(GL_FRONT, GL_DIFFUSE, 0.2f, 0.6f, 0.8f, 1e30f);
    glRectf(-0.5f, -0.5f, 0.5f, 0.0f);

    /* 10: out-of-range colours and alphas with flat shading (the provoking vertex). */
    begin_case(c++);
    glShadeModel(GL_FLAT);
    {
        const float a[3][4] = { { 4.0f, -4.0f, 0.5f, 0.5f }, { -4.0f, 4.0f, 0.5f, -2.0f },
                                { 0.5f, 8.0f, -1e30f, 3.0f } };
        ctri(a);
    }

    /* 11: separate specular with a specular product of 1e30 (secondary saturates). */
    begin_case(c++);
    glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SEPARATE_SPECULAR_COLOR);
    ex_mat4(GL_FRONT, GL_SPECULAR, 1e30f, 0.0f, -1e30f, 1.0f);
    glMaterialf(GL_FRONT, GL_SHININESS, 64.0f);
    lit_disc();

    /* 12: model ambient of 1e38 and -1e38. */
    begin_case(c++);
    {
        GLfloat a[4] = { 1e38f, -1e38f, 0.3f, 1.0f };
        glLightModelfv(GL_LIGHT_MODEL_AMBIENT, a);
    }
    lit_disc();

    /* 13: glClearColor outside [0, 1] in this tile (scissored clear). */
    begin_case(c++);
    glClearColor(2.0f, -1.0f, 1e30f, -3e38f);
    glClear(GL_COLOR_BUFFER_BIT);
    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);

    /* 14: glClearColor with NaN and inf. */
    begin_case(c++);
    glClearColor(nan, inf, -inf, 0.5f);
    glClear(GL_COLOR_BUFFER_BIT);
    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);

    /* 15: colour material tracking the specular with colours of 1e30, shininess 128. */
    begin_case(c++);
    glColorMaterial(GL_FRONT, GL_SPECULAR);
    glEnable(GL_COLOR_MATERIAL);
    glColor4f(1e30f, 0.5f, -1e30f, 1.0f);
    glMaterialf(GL_FRONT, GL_SHININESS, 128.0f);
    lit_disc();
    glColorMaterial(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE);
}

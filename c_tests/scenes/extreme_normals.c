/* fixedgl-scene: size 256x256 budget_gt1_pct 0.02 */
/* Degenerate normals and matrices, one case per 64x64 tile: zero-length normals under GL_NORMALIZE (0 * inf = NaN dots, so ambient only), normals of length 1e20 and 1e-20 with and without GL_NORMALIZE (n.n overflows to inf / underflows to 0), denormal normals, NaN and infinite normal components, GL_RESCALE_NORMAL under a scale of 1e-20, and a singular modelview (glScalef(0, 0, 0) and glScalef(1, 0, 1)) with lit points and lines (the normal matrix inverse divides by zero). */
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
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    ex_light4(GL_LIGHT0, GL_POSITION, 0.3f, 0.4f, 1.0f, 0.0f);
    ex_mat4(GL_FRONT_AND_BACK, GL_SPECULAR, 0.7f, 0.6f, 0.5f, 1.0f);
    glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 30.0f);
}

/* A plane whose every vertex has the normal (nx, ny, nz). */
static void plane_with_normal(float nx, float ny, float nz)
{
    int i, j;
    for (j = 0; j < 8; j++) {
        glBegin(GL_QUAD_STRIP);
        for (i = 0; i <= 8; i++) {
            float x = -1.0f + 0.25f * (float)i;
            glNormal3f(nx, ny, nz);
            glVertex2f(x, -1.0f + 0.25f * (float)(j + 1));
            glNormal3f(nx, ny, nz);
            glVertex2f(x, -1.0f + 0.25f * (float)j);
        }
        glEnd();
    }
}

/* Lit points and lines drawn at a few positions (they survive a singular modelview). */
static void points_and_lines(void)
{
    int i;
    glPointSize(5.0f);
    glLineWidth(3.0f);
    glBegin(GL_POINTS);
    for (i = 0; i < 5; i++) {
        glNormal3f(0.2f * (float)i - 0.4f, 0.3f, 1.0f);
        glVertex3f(-0.8f + 0.4f * (float)i, 0.5f, 0.0f);
    }
    glEnd();
    glBegin(GL_LINES);
    glNormal3f(0.0f, 0.0f, 1.0f);
    glVertex3f(-0.9f, -0.5f, 0.0f);
    glNormal3f(0.5f, 0.5f, 0.5f);
    glVertex3f(0.9f, -0.3f, 0.0f);
    glEnd();
}

static void draw(void)
{
    int c = 0;
    float denorm = 1e-40f;
    glDisable(GL_SCISSOR_TEST);
    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glEnable(GL_SCISSOR_TEST);

    /* 0: zero-length normals under GL_NORMALIZE. */
    begin_case(c++);
    glEnable(GL_NORMALIZE);
    plane_with_normal(0.0f, 0.0f, 0.0f);

    /* 1: zero-length normals without GL_NORMALIZE. */
    begin_case(c++);
    plane_with_normal(0.0f, 0.0f, 0.0f);

    /* 2: normals of length 1e20 under GL_NORMALIZE (n.n = inf, rsq = 0). */
    begin_case(c++);
    glEnable(GL_NORMALIZE);
    ex_normal_disc(-1, -1, 1, 1, 0, 32, 1e20f);

    /* 3: normals of length 1e20 without GL_NORMALIZE (huge dots, saturated). */
    begin_case(c++);
    ex_normal_disc(-1, -1, 1, 1, 0, 32, 1e20f);

    /* 4: normals of length 1e-20 under GL_NORMALIZE (n.n underflows to 0). */
    begin_case(c++);
    glEnable(GL_NORMALIZE);
    ex_normal_disc(-1, -1, 1, 1, 0, 32, 1e-20f);

    /* 5: normals of length 1e-20 without GL_NORMALIZE (ambient plus specular). */
    begin_case(c++);
    ex_normal_disc(-1, -1, 1, 1, 0, 32, 1e-20f);

    /* 6: denormal normals under GL_NORMALIZE. */
    begin_case(c++);
    glEnable(GL_NORMALIZE);
    ex_normal_disc(-1, -1, 1, 1, 0, 32, denorm);

    /* 7: normals of length 1e-19 under GL_NORMALIZE (n.n = 1e-38, just normal). */
    begin_case(c++);
    glEnable(GL_NORMALIZE);
    ex_normal_disc(-1, -1, 1, 1, 0, 32, 1.1e-19f);

    /* 8: a NaN normal component. */
    begin_case(c++);
    plane_with_normal(0.0f, NAN, 1.0f);

    /* 9: an infinite normal under GL_NORMALIZE (inf * 0 = NaN). */
    begin_case(c++);
    glEnable(GL_NORMALIZE);
    plane_with_normal(INFINITY, 0.0f, 1.0f);

    /* 10: GL_RESCALE_NORMAL under glScalef(1e-20) of the normals' frame, geometry rescaled. */
    begin_case(c++);
    glEnable(GL_RESCALE_NORMAL);
    glScalef(1e-20f, 1e-20f, 1e-20f);
    glScalef(1e20f, 1e20f, 1e20f);
    ex_normal_disc(-1, -1, 1, 1, 0, 32, 1.0f);

    /* 11: GL_NORMALIZE under a non-uniform scale of 1e-6. */
    begin_case(c++);
    glEnable(GL_NORMALIZE);
    glScalef(1.0f, 1e-6f, 1.0f);
    ex_normal_disc(-1, -1e6f, 1, 1e6f, 0, 32, 1.0f);

    /* 12: glScalef(0, 0, 0): every vertex lands on the origin; points stay (lit through an
     * infinite normal matrix), triangles vanish. */
    begin_case(c++);
    glScalef(0.0f, 0.0f, 0.0f);
    points_and_lines();
    ex_normal_disc(-1, -1, 1, 1, 0, 8, 1.0f);

    /* 13: glScalef(1, 0, 1): a plane squashed to a line, lit lines and points stay. */
    begin_case(c++);
    glScalef(1.0f, 0.0f, 1.0f);
    points_and_lines();
    ex_normal_disc(-1, -1, 1, 1, 0, 8, 1.0f);

    /* 14: glScalef(0, 0, 0) with GL_NORMALIZE. */
    begin_case(c++);
    glEnable(GL_NORMALIZE);
    glScalef(0.0f, 0.0f, 0.0f);
    points_and_lines();

    /* 15: glScalef(1, 0, 1) with GL_RESCALE_NORMAL and a positional spot light. */
    begin_case(c++);
    glEnable(GL_RESCALE_NORMAL);
    ex_light4(GL_LIGHT0, GL_POSITION, 0.0f, 0.0f, 1.0f, 1.0f);
    glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 60.0f);
    glScalef(1.0f, 0.0f, 1.0f);
    points_and_lines();
}

/* fixedgl-scene: size 256x256 budget_gt1_pct 0.02 */
/* Extreme positions, one case per 64x64 tile: triangles with vertices at 1e7 and 1e30 (clipped down to the tile; fixed-point setup must not overflow), vertices far outside the viewport, denormal and 1e-30 coordinates, vertices behind the eye under a perspective projection, vertices with w = 0 and w < 0, w = 1e-30, slivers one 1e-4 pixel wide and zero-area triangles (collinear and coincident), lines and points at huge coordinates, and a glRect spanning 1e30. */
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

static void tri(float x0, float y0, float x1, float y1, float x2, float y2)
{
    glBegin(GL_TRIANGLES);
    glColor3f(1.0f, 0.2f, 0.1f);
    glVertex2f(x0, y0);
    glColor3f(0.1f, 1.0f, 0.3f);
    glVertex2f(x1, y1);
    glColor3f(0.2f, 0.3f, 1.0f);
    glVertex2f(x2, y2);
    glEnd();
}

static void tri4(const float v[3][4])
{
    int i;
    glBegin(GL_TRIANGLES);
    for (i = 0; i < 3; i++) {
        glColor3f(i == 0 ? 1.0f : 0.2f, i == 1 ? 1.0f : 0.2f, i == 2 ? 1.0f : 0.2f);
        glVertex4f(v[i][0], v[i][1], v[i][2], v[i][3]);
    }
    glEnd();
}

static void draw(void)
{
    int c = 0;
    glDisable(GL_SCISSOR_TEST);
    glClearColor(0.05f, 0.05f, 0.1f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glEnable(GL_SCISSOR_TEST);

    /* 0: one vertex at 1e7, two inside. */
    begin_case(c++);
    tri(-0.8f, -0.8f, 1e7f, 0.3f, -0.5f, 0.9f);

    /* 1: a vertex at 1e30 and one at -1e30. */
    begin_case(c++);
    tri(-0.8f, -0.5f, 1e30f, 1e30f, -1e30f, 0.5f);

    /* 2: a triangle covering the tile with all vertices at +-3e38. */
    begin_case(c++);
    tri(-3e38f, -3e38f, 3e38f, -3e38f, 0.0f, 3e38f);

    /* 3: all vertices 1e7 outside the viewport (nothing inside). */
    begin_case(c++);
    tri(1e7f, 1e7f, 2e7f, 1e7f, 1e7f, 2e7f);
    tri(-1e7f, -0.5f, -2e7f, 0.5f, -1.5e7f, 0.0f);

    /* 4: denormal and 1e-30 coordinates around the centre. */
    begin_case(c++);
    tri(1e-40f, -1e-40f, 0.9f, 1e-30f, -1e-38f, 0.9f);
    tri(-1e-45f, -1e-45f, -0.9f, -1e-30f, 1e-30f, -0.9f);

    /* 5: perspective, one vertex behind the eye. */
    begin_case(c++);
    glMatrixMode(GL_PROJECTION);
    glFrustum(-0.1, 0.1, -0.1, 0.1, 0.1, 10.0);
    glMatrixMode(GL_MODELVIEW);
    glBegin(GL_TRIANGLES);
    glColor3f(1, 0, 0); glVertex3f(-0.5f, -0.5f, -1.0f);
    glColor3f(0, 1, 0); glVertex3f(0.5f, -0.4f, -1.0f);
    glColor3f(0, 0, 1); glVertex3f(0.1f, 0.6f, 2.0f);
    glEnd();

    /* 6: perspective, two vertices behind the eye, one exactly at the eye. */
    begin_case(c++);
    glMatrixMode(GL_PROJECTION);
    glFrustum(-0.1, 0.1, -0.1, 0.1, 0.1, 10.0);
    glMatrixMode(GL_MODELVIEW);
    glBegin(GL_TRIANGLES);
    glColor3f(1, 1, 0); glVertex3f(-0.3f, -0.3f, -1.0f);
    glColor3f(0, 1, 1); glVertex3f(0.5f, -0.4f, 1.0f);
    glColor3f(1, 0, 1); glVertex3f(0.0f, 0.0f, 0.0f);
    glEnd();

    /* 7: a vertex with w = 0 (a point at infinity) and two ordinary ones. */
    begin_case(c++);
    {
        static const float v[3][4] = { { -0.8f, -0.8f, 0.0f, 1.0f },
                                       { 0.8f, -0.6f, 0.0f, 1.0f },
                                       { 0.3f, 1.0f, 0.0f, 0.0f } };
        tri4(v);
    }

    /* 8: negative w on one vertex (the triangle wraps through infinity). */
    begin_case(c++);
    {
        static const float v[3][4] = { { -0.8f, -0.8f, 0.0f, 1.0f },
                                       { 0.8f, -0.6f, 0.0f, 1.0f },
                                       { 0.3f, 0.5f, 0.0f, -1.0f } };
        tri4(v);
    }

    /* 9: w = 1e-30 on one vertex, all w = 0 on a second triangle (dropped). */
    begin_case(c++);
    {
        static const float v[3][4] = { { -0.8f, -0.8f, 0.0f, 1.0f },
                                       { 0.8f, -0.6f, 0.0f, 1.0f },
                                       { 1e-31f, 2e-31f, 0.0f, 1e-30f } };
        static const float z[3][4] = { { -0.8f, 0.8f, 0.0f, 0.0f },
                                       { 0.8f, 0.6f, 0.0f, 0.0f },
                                       { 0.3f, -1.0f, 0.0f, 0.0f } };
        tri4(v);
        tri4(z);
    }

    /* 10: slivers: 1e-4 pixel wide, and long thin ones crossing pixel centres. */
    begin_case(c++);
    {
        int i;
        for (i = 0; i < 12; i++) {
            float x = -0.9f + 0.15f * (float)i;
            tri(x, -0.95f, x + 3e-6f, -0.95f, x + 0.05f, 0.95f);
            tri(-0.95f, x, 0.95f, x + 0.01f, 0.95f, x + 0.01f + 1e-5f * (float)i);
        }
    }

    /* 11: zero-area triangles: collinear, coincident vertices, all three equal. */
    begin_case(c++);
    tri(-0.9f, -0.9f, 0.0f, 0.0f, 0.9f, 0.9f);
    tri(-0.5f, 0.5f, -0.5f, 0.5f, 0.5f, -0.5f);
    tri(0.1f, 0.1f, 0.1f, 0.1f, 0.1f, 0.1f);
    tri(-0.9f, 0.3f, 0.9f, 0.3f, 0.0f, 0.3f);

    /* 12: lines and points at huge coordinates (lines clipped, points culled). */
    begin_case(c++);
    glLineWidth(2.0f);
    glBegin(GL_LINES);
    glColor3f(1, 1, 0); glVertex2f(-1e30f, -1e30f);
    glColor3f(0, 1, 1); glVertex2f(1e30f, 1e30f);
    glColor3f(1, 0, 1); glVertex2f(-1e7f, 0.3f);
    glColor3f(1, 1, 1); glVertex2f(1e7f, -0.3f);
    glEnd();
    glPointSize(4.0f);
    glBegin(GL_POINTS);
    glVertex2f(1e30f, 0.0f);
    glVertex2f(0.5f, 0.5f);
    glVertex2f(-3e38f, -3e38f);
    glEnd();

    /* 13: a rectangle from -1e30 to 0.5 and one at denormal size. */
    begin_case(c++);
    glColor3f(0.6f, 0.3f, 0.9f);
    glRectf(-1e30f, -1e30f, 0.5f, 0.25f);
    glColor3f(1.0f, 1.0f, 0.0f);
    glRectf(0.6f, 0.6f, 0.6f + 1e-40f, 0.9f);

    /* 14: 1e30-scaled modelview over a 1e-30 triangle (products stay finite). */
    begin_case(c++);
    glScalef(1e30f, 1e30f, 1.0f);
    tri(-0.8e-30f, -0.8e-30f, 0.9e-30f, -0.7e-30f, 0.1e-30f, 0.9e-30f);

    /* 15: a quad strip with vertices alternating between inside and 1e20 outside. */
    begin_case(c++);
    glBegin(GL_QUAD_STRIP);
    {
        int i;
        for (i = 0; i < 6; i++) {
            float x = -0.9f + 0.35f * (float)i;
            scene_color_ub((unsigned)i);
            glVertex2f(x, (i & 1) ? 1e20f : -0.9f);
            glVertex2f(x, 0.9f - 0.1f * (float)i);
        }
    }
    glEnd();
}

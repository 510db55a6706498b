/* fixedgl-scene: size 256x256 budget_gt1_pct 0.02 */
/* Width-1 lines at sub-pixel positions: stars of 32 directions (all octants, drawn both outward and inward) around four centres with different fractions, horizontal and vertical lines at y (x) = n, n+0.25, n+0.5, n+0.75, very short lines, and smooth colour along every line. */
#define SCENE_WIDTH 256
#define SCENE_HEIGHT 256
#include "../scene.h"
#include <math.h>

static void setup(void)
{
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0.0, SCENE_WIDTH, 0.0, SCENE_HEIGHT, -1.0, 1.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glLineWidth(1.0f);
}

static void star(float cx, float cy, float r, int inward, unsigned int cbase)
{
    int k;
    glBegin(GL_LINES);
    for (k = 0; k < 32; k++) {
        float a = (float)k * (6.2831853f / 32.0f) + 0.01f;
        float ex = cx + r * cosf(a), ey = cy + r * sinf(a);
        float sx = cx + 3.0f * cosf(a), sy = cy + 3.0f * sinf(a);
        scene_color_ub(cbase + 2u * (unsigned int)k);
        glVertex2f(inward ? ex : sx, inward ? ey : sy);
        scene_color_ub(cbase + 2u * (unsigned int)k + 1u);
        glVertex2f(inward ? sx : ex, inward ? sy : ey);
    }
    glEnd();
}

static void draw(void)
{
    int k;
    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    star(40.0f, 40.0f, 36.0f, 0, 0u);
    star(120.5f, 40.5f, 36.0f, 1, 64u);
    star(40.25f, 120.75f, 36.0f, 0, 128u);
    star(120.33f, 120.1f, 36.0f, 1, 192u);

    /* horizontal and vertical lines at fractional offsets, both directions */
    glBegin(GL_LINES);
    for (k = 0; k < 16; k++) {
        float f = (float)(k & 3) * 0.25f;
        float y = 170.0f + 5.0f * (float)k + f;
        float x = 170.0f + 5.0f * (float)k + f;
        scene_color_ub(300u + (unsigned int)k);
        glVertex2f((k & 4) ? 10.5f : 150.25f, y);
        scene_color_ub(330u + (unsigned int)k);
        glVertex2f((k & 4) ? 150.25f : 10.5f, y);
        scene_color_ub(360u + (unsigned int)k);
        glVertex2f(x, (k & 8) ? 10.0f : 150.75f);
        scene_color_ub(390u + (unsigned int)k);
        glVertex2f(x, (k & 8) ? 150.75f : 10.0f);
    }
    glEnd();

    /* short lines: sub-pixel lengths and single-pixel diagonals */
    glBegin(GL_LINES);
    for (k = 0; k < 32; k++) {
        float x = 160.0f + (float)(k % 8) * 11.0f + (float)k / 32.0f;
        float y = 160.0f + (float)(k / 8) * 3.0f;
        float len = 0.25f + (float)(k % 5) * 0.4f;
        scene_color_ub(420u + (unsigned int)k);
        glVertex2f(x, y);
        glVertex2f(x + len, y + ((k & 1) ? len : -len * 0.5f));
    }
    glEnd();

    /* long shallow and steep lines across the image */
    glBegin(GL_LINES);
    scene_color_ub(500u); glVertex2f(0.3f, 245.6f);
    scene_color_ub(501u); glVertex2f(255.7f, 250.2f);
    scene_color_ub(502u); glVertex2f(250.4f, 0.1f);
    scene_color_ub(503u); glVertex2f(245.1f, 255.9f);
    scene_color_ub(504u); glVertex2f(-20.0f, -13.0f);
    scene_color_ub(505u); glVertex2f(280.0f, 157.0f);
    glEnd();
}

/* fixedgl-scene: size 256x256 budget_gt1_pct 0.02 */
/* Wide lines: widths 2, 3, 1.5 and 2.5 (one quadrant each), each with a 24-direction star at a sub-pixel centre, horizontal/vertical lines at quarter-pixel offsets and a flat-shaded zigzag strip. */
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
}

static void quadrant(float ox, float oy, float width, unsigned int cbase)
{
    int k;
    glLineWidth(width);
    glShadeModel(GL_SMOOTH);
    glBegin(GL_LINES);
    for (k = 0; k < 24; k++) {
        float a = (float)k * (6.2831853f / 24.0f) + 0.05f;
        float cx = ox + 40.3f, cy = oy + 80.6f;
        scene_color_ub(cbase + (unsigned int)k);
        glVertex2f(cx + 6.0f * cosf(a), cy + 6.0f * sinf(a));
        scene_color_ub(cbase + 30u + (unsigned int)k);
        glVertex2f(cx + 36.0f * cosf(a), cy + 36.0f * sinf(a));
    }
    for (k = 0; k < 8; k++) {
        float f = (float)(k & 3) * 0.25f;
        scene_color_ub(cbase + 60u + (unsigned int)k);
        glVertex2f(ox + 84.0f, oy + 6.0f + 7.0f * (float)k + f);
        glVertex2f(ox + 124.0f, oy + 6.0f + 7.0f * (float)k + f);
        scene_color_ub(cbase + 70u + (unsigned int)k);
        glVertex2f(ox + 84.0f + 5.0f * (float)k + f, oy + 66.0f);
        glVertex2f(ox + 84.0f + 5.0f * (float)k + f, oy + 124.0f);
    }
    glEnd();
    glShadeModel(GL_FLAT);
    glBegin(GL_LINE_STRIP);
    for (k = 0; k < 9; k++) {
        scene_color_ub(cbase + 80u + (unsigned int)k);
        glVertex2f(ox + 4.5f + 9.1f * (float)k, oy + ((k & 1) ? 30.3f : 8.2f));
    }
    glEnd();
}

static void draw(void)
{
    glClearColor(0.05f, 0.05f, 0.05f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    quadrant(0.0f, 0.0f, 2.0f, 0u);
    quadrant(128.0f, 0.0f, 3.0f, 100u);
    quadrant(0.0f, 128.0f, 1.5f, 200u);
    quadrant(128.0f, 128.0f, 2.5f, 300u);
}

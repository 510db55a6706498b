/* fixedgl-scene: size 128x128 budget_gt1_pct 0.02 */
/* Points of sizes 1, 1.5, 2, 2.5 and 3 at sub-pixel positions: for each size one row sweeps the x fraction and one the y fraction in 1/16 steps (pixel-centre and pixel-edge ties included), plus a row of smooth-coloured points straddling the window edge. */
#define SCENE_WIDTH 128
#define SCENE_HEIGHT 128
#include "../scene.h"

static void setup(void)
{
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0.0, SCENE_WIDTH, 0.0, SCENE_HEIGHT, -1.0, 1.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
}

static void draw(void)
{
    static const float sizes[5] = {1.0f, 1.5f, 2.0f, 2.5f, 3.0f};
    int s, k;
    unsigned int c = 0;
    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    for (s = 0; s < 5; s++) {
        float y0 = 6.0f + 24.0f * (float)s;
        glPointSize(sizes[s]);
        glBegin(GL_POINTS);
        for (k = 0; k < 16; k++) {
            scene_color_ub(c++);
            glVertex2f(4.0f + 7.5f * (float)k + (float)k / 16.0f, y0); /* x fraction sweep */
            scene_color_ub(c++);
            glVertex2f(4.5f + 7.5f * (float)k, y0 + 10.0f + (float)k / 16.0f); /* y fraction */
        }
        glEnd();
    }
    /* points at the window edges (centre inside and just outside) */
    glPointSize(3.0f);
    glBegin(GL_POINTS);
    for (k = 0; k < 8; k++) {
        scene_color_ub(c++);
        glVertex2f(-1.0f + (float)k * 0.25f, 124.0f);
        scene_color_ub(c++);
        glVertex2f(126.0f + (float)k * 0.3f, 124.0f - (float)k * 4.0f);
    }
    glEnd();
}

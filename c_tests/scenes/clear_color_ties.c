/* fixedgl-scene: size 64x64 budget_gt1_pct 0.02 */
/* Float-to-unorm8 ties: 8x4 scissored glClear cells with glClearColor channels at (k+0.5)/255 (0.5, 1.5, 2.5, ... 254.5), their float neighbours and out-of-range values, and 8x4 flat quads whose vertex colours use the same values (round-half-to-even in Mesa). */
#define SCENE_WIDTH 64
#define SCENE_HEIGHT 64
#include "../scene.h"

static const float tie_k[32] = {0.5f,   1.5f,   2.5f,   3.5f,   4.5f,   10.5f,  63.5f,  64.5f,
                                100.5f, 126.5f, 127.5f, 128.5f, 129.5f, 200.5f, 253.5f, 254.5f,
                                0.49f,  0.51f,  2.49f,  2.51f,  127.4f, 127.6f, 254.6f, 255.0f,
                                -3.0f,  300.0f, 85.0f,  170.0f, 31.875f, 95.625f, 159.375f, 223.125f};

static void setup(void)
{
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0.0, 64.0, 0.0, 64.0, -1.0, 1.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glShadeModel(GL_FLAT);
}

static float v(int i) { return tie_k[i & 31] / 255.0f; }

static void draw(void)
{
    int i;
    glDisable(GL_SCISSOR_TEST);
    glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glEnable(GL_SCISSOR_TEST);
    for (i = 0; i < 32; i++) {
        glScissor((i % 8) * 8, 32 + (i / 8) * 8, 8, 8);
        glClearColor(v(i), v(i + 1), v(i + 7), v(i + 13));
        glClear(GL_COLOR_BUFFER_BIT);
    }
    glDisable(GL_SCISSOR_TEST);
    glBegin(GL_QUADS);
    for (i = 0; i < 32; i++) {
        float x = (float)(i % 8) * 8.0f, y = (float)(i / 8) * 8.0f;
        glColor4f(v(i), v(i + 1), v(i + 7), v(i + 13));
        glVertex2f(x, y); glVertex2f(x + 8.0f, y); glVertex2f(x + 8.0f, y + 8.0f);
        glVertex2f(x, y + 8.0f);
    }
    glEnd();
}

/* fixedgl-scene: size 256x256 budget_gt1_pct 0.02 */
/* Alpha test in 8 bits: all eight functions against references 0.5 and 0.501 (both 128 in 8 bits), over a smooth alpha ramp and flat quads of alpha 0.5, 0.501 and 0.498. */
#define SCENE_WIDTH 256
#define SCENE_HEIGHT 256
#include "../scene.h"

static void setup(void)
{
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0.0, 64.0, 0.0, 64.0, -1.0, 1.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glEnable(GL_ALPHA_TEST);
}

static void draw(void)
{
    static const GLenum funcs[8] = {GL_NEVER, GL_LESS,    GL_EQUAL,  GL_LEQUAL,
                                    GL_GREATER, GL_NOTEQUAL, GL_GEQUAL, GL_ALWAYS};
    static const float refs[2] = {0.5f, 0.501f};
    static const float flats[3] = {0.5f, 0.501f, 0.498f};
    int p, r, k;
    glClearColor(0.1f, 0.1f, 0.1f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    for (r = 0; r < 2; r++) {
        for (p = 0; p < 8; p++) {
            glViewport((p % 4) * 64, (p / 4) * 128 + r * 64, 64, 64);
            glAlphaFunc(funcs[p], refs[r]);
            glShadeModel(GL_SMOOTH);
            glBegin(GL_QUADS);
            glColor4f(1.0f, 0.2f, 0.2f, 0.40f); glVertex2f(1.0f, 1.0f);
            glColor4f(0.2f, 1.0f, 0.2f, 0.60f); glVertex2f(63.0f, 1.0f);
            glColor4f(0.2f, 0.2f, 1.0f, 0.60f); glVertex2f(63.0f, 40.0f);
            glColor4f(1.0f, 1.0f, 0.2f, 0.40f); glVertex2f(1.0f, 40.0f);
            glEnd();
            glShadeModel(GL_FLAT);
            for (k = 0; k < 3; k++) {
                glColor4f(0.3f + 0.3f * (float)k, 0.9f, 0.5f, flats[k]);
                glRectf(2.0f + 20.0f * (float)k, 44.0f, 20.0f + 20.0f * (float)k, 62.0f);
            }
        }
    }
    glViewport(0, 0, SCENE_WIDTH, SCENE_HEIGHT);
}

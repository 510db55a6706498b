/* fixedgl-scene: size 256x256 budget_gt1_pct 0.02 */
/* Blending in 8-bit integers: 16 factor pairs (including constant colour and SRC_ALPHA_SATURATE), glBlendFuncSeparate, the five equations and glBlendEquationSeparate, over a smooth-shaded destination with alpha. */
#define GL_GLEXT_PROTOTYPES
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
    glBlendColor(0.3f, 0.6f, 0.9f, 0.4f);
}

static void background(void)
{
    glDisable(GL_BLEND);
    glBegin(GL_QUADS);
    glColor4f(0.9f, 0.1f, 0.3f, 0.2f); glVertex2f(0.0f, 0.0f);
    glColor4f(0.1f, 0.8f, 0.4f, 0.9f); glVertex2f(64.0f, 0.0f);
    glColor4f(0.2f, 0.3f, 0.9f, 0.6f); glVertex2f(64.0f, 64.0f);
    glColor4f(0.7f, 0.7f, 0.1f, 0.0f); glVertex2f(0.0f, 64.0f);
    glEnd();
    glEnable(GL_BLEND);
}

static void source(void)
{
    glBegin(GL_TRIANGLES);
    glColor4f(1.0f, 0.5f, 0.0f, 0.1f); glVertex2f(4.0f, 4.0f);
    glColor4f(0.0f, 0.7f, 1.0f, 0.95f); glVertex2f(60.0f, 10.0f);
    glColor4f(0.8f, 0.2f, 0.9f, 0.5f); glVertex2f(30.0f, 60.0f);
    glEnd();
}

static void draw(void)
{
    static const GLenum pairs[16][2] = {
        {GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA}, {GL_ONE, GL_ONE},
        {GL_DST_COLOR, GL_ZERO}, {GL_SRC_ALPHA, GL_ONE},
        {GL_ONE_MINUS_DST_COLOR, GL_SRC_COLOR}, {GL_DST_ALPHA, GL_ONE_MINUS_DST_ALPHA},
        {GL_ONE, GL_ONE_MINUS_SRC_ALPHA}, {GL_ZERO, GL_ONE_MINUS_SRC_COLOR},
        {GL_SRC_ALPHA_SATURATE, GL_ONE}, {GL_CONSTANT_COLOR, GL_ONE_MINUS_CONSTANT_COLOR},
        {GL_CONSTANT_ALPHA, GL_ONE_MINUS_CONSTANT_ALPHA}, {GL_ONE_MINUS_DST_ALPHA, GL_DST_ALPHA},
        {GL_SRC_COLOR, GL_DST_COLOR}, {GL_ONE_MINUS_SRC_COLOR, GL_ONE_MINUS_DST_COLOR},
        {GL_ZERO, GL_ZERO}, {GL_ONE_MINUS_CONSTANT_ALPHA, GL_CONSTANT_COLOR}};
    static const GLenum eqs[5] = {GL_FUNC_ADD, GL_FUNC_SUBTRACT, GL_FUNC_REVERSE_SUBTRACT,
                                  GL_MIN, GL_MAX};
    int p;
    glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    /* rows 0-2: factor pairs with GL_FUNC_ADD */
    for (p = 0; p < 12; p++) {
        glViewport((p % 4) * 64, (p / 4) * 64, 64, 64);
        background();
        glBlendEquation(GL_FUNC_ADD);
        glBlendFunc(pairs[p][0], pairs[p][1]);
        source();
    }
    /* row 3: equations with separate factors, then separate equations */
    for (p = 0; p < 4; p++) {
        glViewport(p * 64, 192, 64, 64);
        background();
        if (p < 3) {
            glBlendEquation(eqs[p + 1 == 3 ? 3 : p + 1]);
            glBlendFuncSeparate(pairs[12 + p][0], pairs[12 + p][1], GL_ONE, GL_ONE);
        } else {
            glBlendEquationSeparate(GL_MAX, GL_FUNC_SUBTRACT);
            glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE, pairs[15][0], pairs[15][1]);
        }
        source();
    }
    glBlendEquation(GL_FUNC_ADD);
    glBlendFunc(GL_ONE, GL_ZERO);
    glDisable(GL_BLEND);
    glViewport(0, 0, SCENE_WIDTH, SCENE_HEIGHT);
}

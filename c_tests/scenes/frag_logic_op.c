/* fixedgl-scene: size 256x256 budget_gt1_pct 0.02 */
/* glLogicOp: all sixteen operations (GL_COLOR_LOGIC_OP) over a smooth-shaded destination, with blending also enabled (the logic op wins) in half of the panels and a colour mask in one. */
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
}

static void draw(void)
{
    static const GLenum ops[16] = {GL_CLEAR, GL_AND, GL_AND_REVERSE, GL_COPY,
                                   GL_AND_INVERTED, GL_NOOP, GL_XOR, GL_OR,
                                   GL_NOR, GL_EQUIV, GL_INVERT, GL_OR_REVERSE,
                                   GL_COPY_INVERTED, GL_OR_INVERTED, GL_NAND, GL_SET};
    int p;
    glClearColor(0.2f, 0.4f, 0.6f, 0.8f);
    glClear(GL_COLOR_BUFFER_BIT);
    for (p = 0; p < 16; p++) {
        glViewport((p % 4) * 64, (p / 4) * 64, 64, 64);
        glDisable(GL_COLOR_LOGIC_OP);
        glBegin(GL_QUADS);
        glColor4f(0.9f, 0.1f, 0.3f, 0.2f); glVertex2f(0.0f, 0.0f);
        glColor4f(0.1f, 0.8f, 0.4f, 0.9f); glVertex2f(64.0f, 0.0f);
        glColor4f(0.2f, 0.3f, 0.9f, 0.6f); glVertex2f(64.0f, 40.0f);
        glColor4f(0.7f, 0.7f, 0.1f, 0.0f); glVertex2f(0.0f, 40.0f);
        glEnd();
        glEnable(GL_COLOR_LOGIC_OP);
        glLogicOp(ops[p]);
        if (p & 1) {
            glEnable(GL_BLEND);
            glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
        }
        if (p == 9)
            glColorMask(GL_TRUE, GL_FALSE, GL_TRUE, GL_FALSE);
        glBegin(GL_TRIANGLES);
        glColor4f(1.0f, 0.5f, 0.0f, 0.1f); glVertex2f(4.0f, 4.0f);
        glColor4f(0.0f, 0.7f, 1.0f, 0.95f); glVertex2f(60.0f, 10.0f);
        glColor4f(0.8f, 0.2f, 0.9f, 0.5f); glVertex2f(30.0f, 62.0f);
        glEnd();
        glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
        glDisable(GL_BLEND);
    }
    glDisable(GL_COLOR_LOGIC_OP);
    glLogicOp(GL_COPY);
    glViewport(0, 0, SCENE_WIDTH, SCENE_HEIGHT);
}

/* fixedgl-scene: size 256x256 budget_gt1_pct 0.02 */
/* Fog per fragment: LINEAR, EXP and EXP2 rows over a perspective floor and smooth-shaded quads receding in depth, fog hint NICEST and FASTEST, flat and smooth shading, a fogged line and points. */
#define SCENE_WIDTH 256
#define SCENE_HEIGHT 256
#include "../scene.h"

static void setup(void)
{
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_FOG);
}

static void panel(int col, int row, GLenum mode, GLenum hint, GLenum shade)
{
    static const GLfloat fog_color[4] = {0.6f, 0.65f, 0.7f, 1.0f};
    glViewport(col * 128, row * 85, 128, 85);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-1.0, 1.0, -0.7, 0.7, 1.0, 30.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glFogi(GL_FOG_MODE, (GLint)mode);
    glFogfv(GL_FOG_COLOR, fog_color);
    glFogf(GL_FOG_DENSITY, mode == GL_EXP ? 0.15f : 0.09f);
    glFogf(GL_FOG_START, 2.0f);
    glFogf(GL_FOG_END, 22.0f);
    glHint(GL_FOG_HINT, hint);
    glShadeModel(shade);
    /* floor receding to z = -28 */
    glBegin(GL_QUADS);
    glColor3f(0.9f, 0.2f, 0.1f); glVertex3f(-4.0f, -1.0f, -1.5f);
    glColor3f(0.1f, 0.9f, 0.2f); glVertex3f(4.0f, -1.0f, -1.5f);
    glColor3f(0.2f, 0.1f, 0.9f); glVertex3f(4.0f, -1.0f, -28.0f);
    glColor3f(0.9f, 0.9f, 0.1f); glVertex3f(-4.0f, -1.0f, -28.0f);
    glEnd();
    /* a slanted wall */
    glBegin(GL_TRIANGLES);
    glColor4f(1.0f, 1.0f, 1.0f, 0.5f); glVertex3f(-3.0f, -0.8f, -2.0f);
    glColor4f(0.2f, 0.3f, 0.9f, 1.0f); glVertex3f(-0.5f, 1.5f, -25.0f);
    glColor4f(0.9f, 0.5f, 0.2f, 1.0f); glVertex3f(-3.5f, 1.8f, -12.0f);
    glEnd();
    glBegin(GL_LINES);
    glColor3f(0.0f, 0.0f, 0.0f);
    glVertex3f(0.5f, 0.8f, -1.5f); glVertex3f(2.5f, 0.2f, -26.0f);
    glEnd();
    glPointSize(3.0f);
    glBegin(GL_POINTS);
    glColor3f(1.0f, 0.0f, 1.0f);
    glVertex3f(1.0f, 0.0f, -3.0f); glVertex3f(1.5f, 0.0f, -9.0f); glVertex3f(2.0f, 0.0f, -20.0f);
    glEnd();
}

static void draw(void)
{
    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    panel(0, 0, GL_LINEAR, GL_NICEST, GL_SMOOTH);
    panel(1, 0, GL_LINEAR, GL_FASTEST, GL_FLAT);
    panel(0, 1, GL_EXP, GL_NICEST, GL_SMOOTH);
    panel(1, 1, GL_EXP, GL_DONT_CARE, GL_FLAT);
    panel(0, 2, GL_EXP2, GL_NICEST, GL_SMOOTH);
    panel(1, 2, GL_EXP2, GL_FASTEST, GL_FLAT);
    glViewport(0, 0, SCENE_WIDTH, SCENE_HEIGHT);
}

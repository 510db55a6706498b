/* fixedgl-scene: size 256x256 budget_gt1_pct 0.02 */
/* User clip planes in eye space: planes specified under different modelviews (so glClipPlane's inverse-modelview transform matters), one to six planes at once under a perspective projection, smooth-shaded triangles, quads, lines and points cut by them. */
#define SCENE_WIDTH 256
#define SCENE_HEIGHT 256
#include "../scene.h"

static void setup(void)
{
    glEnable(GL_DEPTH_TEST);
}

static void scene_geometry(void)
{
    int i;
    glBegin(GL_TRIANGLES);
    glColor3f(1.0f, 0.2f, 0.2f); glVertex3f(-1.5f, -1.2f, -0.5f);
    glColor3f(0.2f, 1.0f, 0.2f); glVertex3f(1.5f, -1.0f, 0.5f);
    glColor3f(0.2f, 0.2f, 1.0f); glVertex3f(0.0f, 1.5f, 0.0f);
    glEnd();
    glBegin(GL_QUADS);
    glColor3f(0.9f, 0.9f, 0.2f); glVertex3f(-1.2f, -0.3f, 0.6f);
    glColor3f(0.2f, 0.9f, 0.9f); glVertex3f(1.2f, -0.3f, 0.6f);
    glColor3f(0.9f, 0.2f, 0.9f); glVertex3f(1.2f, 0.3f, -0.6f);
    glColor3f(0.9f, 0.9f, 0.9f); glVertex3f(-1.2f, 0.3f, -0.6f);
    glEnd();
    glBegin(GL_LINES);
    for (i = 0; i < 8; i++) {
        glColor3f(1.0f, 1.0f, 1.0f);
        glVertex3f(-1.6f, -1.4f + 0.35f * (float)i, 0.3f);
        glColor3f(0.0f, 0.5f, 1.0f);
        glVertex3f(1.6f, -1.1f + 0.35f * (float)i, -0.3f);
    }
    glEnd();
    glPointSize(3.0f);
    glBegin(GL_POINTS);
    for (i = 0; i < 10; i++) {
        glColor3f(1.0f, 0.5f, 0.0f);
        glVertex3f(-1.4f + 0.3f * (float)i, 1.2f - 0.25f * (float)i, 0.2f);
    }
    glEnd();
}

static void draw(void)
{
    static const GLdouble planes[6][4] = {
        {1.0, 0.0, 0.0, 0.3},   {-0.6, 1.0, 0.0, 0.4}, {0.0, -1.0, 0.2, 0.9},
        {0.7, 0.7, 0.0, 0.8},   {0.0, 0.0, 1.0, 0.35}, {-1.0, -0.2, 0.1, 1.1}};
    int p, k;
    GLdouble eq[4];
    glClearColor(0.05f, 0.05f, 0.1f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    for (p = 0; p < 6; p++) {
        glViewport((p % 3) * 85, (p / 3) * 128, 85, 128);
        glMatrixMode(GL_PROJECTION);
        glLoadIdentity();
        glFrustum(-0.5, 0.5, -0.75, 0.75, 1.0, 10.0);
        glMatrixMode(GL_MODELVIEW);
        glLoadIdentity();
        glTranslatef(0.0f, 0.0f, -4.0f);
        /* planes set under a rotated modelview: eye-space equations differ from object */
        glPushMatrix();
        glRotatef(20.0f * (float)p, 0.3f, 1.0f, 0.2f);
        for (k = 0; k <= p; k++) {
            glClipPlane(GL_CLIP_PLANE0 + (GLenum)k, planes[k]);
            glEnable(GL_CLIP_PLANE0 + (GLenum)k);
        }
        glPopMatrix();
        glGetClipPlane(GL_CLIP_PLANE0, eq);
        glRotatef(-15.0f, 1.0f, 0.0f, 0.0f);
        scene_geometry();
        for (k = 0; k < 6; k++)
            glDisable(GL_CLIP_PLANE0 + (GLenum)k);
    }
    glViewport(0, 0, SCENE_WIDTH, SCENE_HEIGHT);
}

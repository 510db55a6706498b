/* fixedgl-scene: size 256x256 budget_gt1_pct 0.02 */
/* Line stipple (patterns, repeat factors 1-4, GL_LINES restarting per segment, strips and loops continuing, wide and clipped lines) and polygon stipple (an asymmetric 32x32 pattern on triangles, quads and a polygon in viewports not aligned to 32, with lines and points drawn alongside). */
#define SCENE_WIDTH 256
#define SCENE_HEIGHT 256
#include "../scene.h"

static GLubyte pattern[128];

static void setup(void)
{
    int i;
    for (i = 0; i < 128; i++)
        pattern[i] = (GLubyte)((i * 37 + (i >> 2) * 11) ^ (i & 4 ? 0xF0 : 0x0F) ^ (i < 8 ? 0xff : 0));
    glPolygonStipple(pattern);
}

static void draw(void)
{
    static const GLushort pats[4] = {0xF0F0, 0x8FC3, 0xAAAA, 0x1C47};
    int i;
    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    /* left half: line stipple */
    glViewport(0, 0, 128, 256);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0.0, 128.0, 0.0, 256.0, -1.0, 1.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glEnable(GL_LINE_STIPPLE);
    for (i = 0; i < 16; i++) {
        glLineStipple(1 + (i % 4), pats[i / 4]);
        glBegin(GL_LINES);
        glColor3f(1.0f, 0.3f, 0.2f);
        glVertex2f(3.3f, 4.5f + 15.0f * (float)i);
        glColor3f(0.2f, 0.8f, 1.0f);
        glVertex2f(60.7f, 9.2f + 15.0f * (float)i);
        glVertex2f(62.1f, 4.5f + 15.0f * (float)i);
        glVertex2f(124.0f, 12.0f + 15.0f * (float)i);
        glEnd();
    }
    glLineStipple(2, 0x3F07);
    glBegin(GL_LINE_STRIP);
    glColor3f(1.0f, 1.0f, 0.2f);
    for (i = 0; i < 6; i++)
        glVertex2f(5.0f + 23.0f * (float)i, 245.0f - 4.0f * (float)(i & 1) - (float)i);
    glEnd();
    glLineStipple(3, 0x5A5F);
    glLineWidth(3.0f);
    glBegin(GL_LINE_LOOP);
    glColor3f(0.5f, 1.0f, 0.5f);
    glVertex2f(10.5f, 10.5f); glVertex2f(110.0f, 30.0f); glVertex2f(140.0f, 90.0f); glVertex2f(20.0f, 60.0f);
    glEnd();
    glLineWidth(1.0f);
    glDisable(GL_LINE_STIPPLE);
    /* right half: polygon stipple */
    glViewport(128, 7, 128, 249);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0.0, 128.0, 0.0, 249.0, -1.0, 1.0);
    glEnable(GL_POLYGON_STIPPLE);
    glBegin(GL_TRIANGLES);
    glColor3f(1.0f, 0.2f, 0.2f); glVertex2f(2.0f, 2.0f);
    glColor3f(0.2f, 1.0f, 0.2f); glVertex2f(120.0f, 10.0f);
    glColor3f(0.2f, 0.2f, 1.0f); glVertex2f(50.0f, 120.0f);
    glEnd();
    glBegin(GL_QUADS);
    glColor3f(0.9f, 0.9f, 0.3f);
    glVertex2f(60.0f, 130.0f); glVertex2f(125.0f, 130.0f); glVertex2f(125.0f, 200.0f); glVertex2f(60.0f, 200.0f);
    glEnd();
    glBegin(GL_POLYGON);
    glColor3f(0.3f, 0.9f, 0.9f);
    glVertex2f(5.0f, 130.0f); glVertex2f(50.0f, 140.0f); glVertex2f(55.0f, 240.0f); glVertex2f(10.0f, 230.0f);
    glEnd();
    glBegin(GL_LINES);
    glColor3f(1.0f, 1.0f, 1.0f);
    glVertex2f(2.0f, 245.0f); glVertex2f(126.0f, 205.0f);
    glEnd();
    glPointSize(4.0f);
    glBegin(GL_POINTS);
    glVertex2f(100.0f, 230.0f); glVertex2f(110.0f, 240.0f);
    glEnd();
    glDisable(GL_POLYGON_STIPPLE);
    glViewport(0, 0, SCENE_WIDTH, SCENE_HEIGHT);
}

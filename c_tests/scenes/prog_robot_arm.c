/* fixedgl-scene: size 320x320 budget_gt1_pct 0.02 */
/* Textbook program: a robot arm (shoulder, elbow, wrist and two fingers) as scaled unit cubes under nested glPushMatrix/glRotate/glTranslate/glScale, lit with GL_NORMALIZE (the scales are non-uniform), flat-shaded base, smooth elsewhere, perspective and depth test. */
#define SCENE_WIDTH 320
#define SCENE_HEIGHT 320
#include "../scene.h"
#include "light_common.h"

static void setup(void)
{
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-0.5, 0.5, -0.5, 0.5, 1.0, 30.0);
    glMatrixMode(GL_MODELVIEW);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_CULL_FACE);
}

/* A unit cube centred on the origin, one quad per face with its normal. */
static void cube(void)
{
    static const float n[6][3] = { { 1, 0, 0 }, { -1, 0, 0 }, { 0, 1, 0 },
                                   { 0, -1, 0 }, { 0, 0, 1 }, { 0, 0, -1 } };
    static const int f[6][4] = { { 1, 2, 6, 5 }, { 0, 4, 7, 3 }, { 2, 3, 7, 6 },
                                 { 0, 1, 5, 4 }, { 4, 5, 6, 7 }, { 0, 3, 2, 1 } };
    int i, k;
    glBegin(GL_QUADS);
    for (i = 0; i < 6; i++) {
        glNormal3f(n[i][0], n[i][1], n[i][2]);
        for (k = 0; k < 4; k++) {
            int v = f[i][k];
            glVertex3f((v & 1) ^ ((v >> 1) & 1) ? 0.5f : -0.5f, (v & 2) ? 0.5f : -0.5f,
                       (v & 4) ? 0.5f : -0.5f);
        }
    }
    glEnd();
}

static void segment(float length, float width)
{
    glTranslatef(length * 0.5f, 0.0f, 0.0f);
    glPushMatrix();
    glScalef(length, width, width);
    cube();
    glPopMatrix();
    glTranslatef(length * 0.5f, 0.0f, 0.0f);
}

static void draw(void)
{
    glClearColor(0.15f, 0.15f, 0.15f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glLoadIdentity();
    light_reset_all();
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_LIGHT1);
    glEnable(GL_NORMALIZE);
    light4(GL_LIGHT0, GL_POSITION, 1.0f, 2.0f, 3.0f, 0.0f);
    light4(GL_LIGHT1, GL_DIFFUSE, 0.3f, 0.3f, 0.5f, 1.0f);
    light4(GL_LIGHT1, GL_POSITION, -3.0f, -1.0f, 2.0f, 1.0f);
    mat4(GL_FRONT, GL_SPECULAR, 0.5f, 0.5f, 0.5f, 1.0f);
    glMaterialf(GL_FRONT, GL_SHININESS, 20.0f);
    glTranslatef(-1.0f, -1.2f, -6.0f);
    glRotatef(-25.0f, 0.0f, 1.0f, 0.0f);
    glRotatef(15.0f, 1.0f, 0.0f, 0.0f);

    /* Base, flat-shaded. */
    glShadeModel(GL_FLAT);
    mat4(GL_FRONT, GL_DIFFUSE, 0.4f, 0.4f, 0.45f, 1.0f);
    glPushMatrix();
    glScalef(1.6f, 0.3f, 1.6f);
    cube();
    glPopMatrix();
    glShadeModel(GL_SMOOTH);

    glPushMatrix();
    glTranslatef(0.0f, 0.15f, 0.0f);
    glRotatef(60.0f, 0.0f, 0.0f, 1.0f); /* shoulder */
    mat4(GL_FRONT, GL_DIFFUSE, 0.9f, 0.5f, 0.1f, 1.0f);
    segment(1.6f, 0.35f);
    glRotatef(-75.0f, 0.0f, 0.0f, 1.0f); /* elbow */
    mat4(GL_FRONT, GL_DIFFUSE, 0.2f, 0.6f, 0.9f, 1.0f);
    segment(1.3f, 0.28f);
    glRotatef(30.0f, 1.0f, 0.0f, 0.0f); /* wrist */
    glRotatef(-20.0f, 0.0f, 0.0f, 1.0f);
    mat4(GL_FRONT, GL_DIFFUSE, 0.3f, 0.8f, 0.3f, 1.0f);
    segment(0.4f, 0.22f);
    mat4(GL_FRONT, GL_DIFFUSE, 0.8f, 0.8f, 0.2f, 1.0f);
    glPushMatrix(); /* upper finger */
    glTranslatef(0.0f, 0.08f, 0.0f);
    glRotatef(25.0f, 0.0f, 0.0f, 1.0f);
    segment(0.45f, 0.07f);
    glPopMatrix();
    glPushMatrix(); /* lower finger */
    glTranslatef(0.0f, -0.08f, 0.0f);
    glRotatef(-25.0f, 0.0f, 0.0f, 1.0f);
    segment(0.45f, 0.07f);
    glPopMatrix();
    glPopMatrix();
}

/* fixedgl-scene: size 256x256 budget_gt1_pct 0.02 */
/* Textbook program "movelight": a positional light whose position is set under its own glPushMatrix/glRotate (so it orbits while the object stays), marked by an unlit small cube, lighting a torus-like ring of spheres and a floor, with a local viewer; the light's angle is fixed so every frame is the same. */
#define SCENE_WIDTH 256
#define SCENE_HEIGHT 256
#include "../scene.h"
#include "light_common.h"

static void setup(void)
{
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-0.5, 0.5, -0.5, 0.5, 1.0, 20.0);
    glMatrixMode(GL_MODELVIEW);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_CULL_FACE);
}

static void draw(void)
{
    int k;
    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glLoadIdentity();
    light_reset_all();
    glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, GL_TRUE);
    glTranslatef(0.0f, 0.0f, -5.0f);
    glRotatef(30.0f, 1.0f, 0.0f, 0.0f);

    /* The light moves: its position is transformed by the rotation current at glLight. */
    glPushMatrix();
    glRotatef(40.0f, 0.0f, 1.0f, 0.0f);
    glRotatef(20.0f, 1.0f, 0.0f, 0.0f);
    light4(GL_LIGHT0, GL_POSITION, 0.0f, 0.3f, 1.6f, 1.0f);
    glTranslatef(0.0f, 0.3f, 1.6f);
    glDisable(GL_LIGHTING);
    glColor3f(1.0f, 1.0f, 0.6f);
    glBegin(GL_QUADS);
    glVertex3f(-0.05f, -0.05f, 0.0f);
    glVertex3f(0.05f, -0.05f, 0.0f);
    glVertex3f(0.05f, 0.05f, 0.0f);
    glVertex3f(-0.05f, 0.05f, 0.0f);
    glEnd();
    glPopMatrix();

    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    mat4(GL_FRONT, GL_SPECULAR, 1.0f, 1.0f, 1.0f, 1.0f);
    glMaterialf(GL_FRONT, GL_SHININESS, 60.0f);
    for (k = 0; k < 10; k++) {
        float a = 36.0f * (float)k;
        glPushMatrix();
        glRotatef(a, 0.0f, 1.0f, 0.0f);
        glTranslatef(1.0f, 0.0f, 0.0f);
        mat4(GL_FRONT, GL_DIFFUSE, 0.3f + 0.07f * (float)k, 0.2f, 0.9f - 0.07f * (float)k, 1.0f);
        light_sphere(0.28f, 20, 10);
        glPopMatrix();
    }
    mat4(GL_FRONT, GL_DIFFUSE, 0.5f, 0.5f, 0.5f, 1.0f);
    mat4(GL_FRONT, GL_SPECULAR, 0.0f, 0.0f, 0.0f, 1.0f);
    glPushMatrix();
    glTranslatef(0.0f, -0.4f, 0.0f);
    glRotatef(-90.0f, 1.0f, 0.0f, 0.0f);
    light_plane(-2.0f, -2.0f, 2.0f, 2.0f, 24);
    glPopMatrix();
}

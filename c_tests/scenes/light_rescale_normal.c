/* fixedgl-scene: size 384x256 budget_gt1_pct 0.02 */
/* GL_RESCALE_NORMAL with uniform scales: a 40x20 sphere scaled by 0.5 with rescale (correct) and without (normals twice too long: washed out), scaled by 1.7 with and without (too dark); then unit-length-0.6 normals under scale 0.5 with rescale (still dim: rescale only undoes the matrix) and with both RESCALE_NORMAL and NORMALIZE (normalize wins: correct). */
#define SCENE_WIDTH 384
#define SCENE_HEIGHT 256
#include "../scene.h"
#include "light_common.h"

static void setup(void)
{
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0.0, 3.0, 0.0, 2.0, -3.0, 3.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
}

static void ball(int tx, int ty, float scale, float nscale, int rescale, int normalize)
{
    glPushMatrix();
    glTranslatef((float)tx + 0.5f, (float)ty + 0.5f, 0.0f);
    glScalef(scale, scale, scale);
    glRotatef(20.0f, 1.0f, 0.0f, 0.0f);
    if (rescale)
        glEnable(GL_RESCALE_NORMAL);
    if (normalize)
        glEnable(GL_NORMALIZE);
    light_sphere_ex(0.44f / scale, 40, 20, nscale, 0, 1.0f);
    glDisable(GL_RESCALE_NORMAL);
    glDisable(GL_NORMALIZE);
    glPopMatrix();
}

static void draw(void)
{
    glClearColor(0.1f, 0.1f, 0.15f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glShadeModel(GL_SMOOTH);
    glEnable(GL_CULL_FACE);
    glLoadIdentity();
    light_reset_all();
    glEnable(GL_LIGHTING);
    light4(GL_LIGHT0, GL_POSITION, -1.0f, 1.0f, 1.0f, 0.0f);
    light4(GL_LIGHT0, GL_DIFFUSE, 0.7f, 0.7f, 0.7f, 1.0f);
    glEnable(GL_LIGHT0);
    mat4(GL_FRONT, GL_AMBIENT, 0.7f, 0.4f, 0.6f, 1.0f);
    mat4(GL_FRONT, GL_DIFFUSE, 0.7f, 0.4f, 0.6f, 1.0f);
    mat4(GL_FRONT, GL_SPECULAR, 0.4f, 0.4f, 0.4f, 1.0f);
    glMaterialf(GL_FRONT, GL_SHININESS, 15.0f);

    ball(0, 1, 0.5f, 1.0f, 1, 0);
    ball(1, 1, 0.5f, 1.0f, 0, 0);
    ball(0, 0, 1.7f, 1.0f, 1, 0);
    ball(1, 0, 1.7f, 1.0f, 0, 0);
    ball(2, 1, 0.5f, 0.6f, 1, 0);
    ball(2, 0, 0.5f, 0.6f, 1, 1);
}

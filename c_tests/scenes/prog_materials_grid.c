/* fixedgl-scene: size 384x288 budget_gt1_pct 0.02 */
/* Textbook program "material": a 4x3 grid of spheres, each row a different ambient setting (none, grey, coloured), each column a different diffuse/specular/shininess/emission combination, under one directional light with the global ambient, orthographic. */
#define SCENE_WIDTH 384
#define SCENE_HEIGHT 288
#include "../scene.h"
#include "light_common.h"

static void setup(void)
{
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-4.0, 4.0, -3.0, 3.0, -10.0, 10.0);
    glMatrixMode(GL_MODELVIEW);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_CULL_FACE);
}

static void draw(void)
{
    static const float ambient[3][4] = { { 0, 0, 0, 1 }, { 0.7f, 0.7f, 0.7f, 1 }, { 0.8f, 0.8f, 0.2f, 1 } };
    int row, col;
    glClearColor(0.0f, 0.1f, 0.1f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glLoadIdentity();
    light_reset_all();
    light4(GL_LIGHT0, GL_AMBIENT, 0.0f, 0.0f, 0.0f, 1.0f);
    light4(GL_LIGHT0, GL_POSITION, 1.0f, 3.0f, 2.0f, 0.0f);
    model_ambient(0.4f, 0.4f, 0.4f);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    for (row = 0; row < 3; row++) {
        for (col = 0; col < 4; col++) {
            glPushMatrix();
            glTranslatef(-3.0f + 2.0f * (float)col, 2.0f - 2.0f * (float)row, 0.0f);
            glMaterialfv(GL_FRONT, GL_AMBIENT, ambient[row]);
            mat4(GL_FRONT, GL_DIFFUSE, 0.1f, 0.5f, 0.8f, 1.0f);
            mat4(GL_FRONT, GL_SPECULAR, 0.0f, 0.0f, 0.0f, 1.0f);
            glMaterialf(GL_FRONT, GL_SHININESS, 0.0f);
            mat4(GL_FRONT, GL_EMISSION, 0.0f, 0.0f, 0.0f, 1.0f);
            if (col == 1) {
                mat4(GL_FRONT, GL_SPECULAR, 1.0f, 1.0f, 1.0f, 1.0f);
                glMaterialf(GL_FRONT, GL_SHININESS, 5.0f);
            } else if (col == 2) {
                mat4(GL_FRONT, GL_SPECULAR, 1.0f, 1.0f, 1.0f, 1.0f);
                glMaterialf(GL_FRONT, GL_SHININESS, 100.0f);
            } else if (col == 3) {
                mat4(GL_FRONT, GL_EMISSION, 0.3f, 0.2f, 0.2f, 0.0f);
            }
            light_sphere(0.8f, 32, 16);
            glPopMatrix();
        }
    }
}

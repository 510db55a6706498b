/* fixedgl-scene: size 256x256 budget_gt1_pct 0.02 */
/* Mesa's shininess-0 quirk: with shininess 0 on every face that matters the specular term is fully on wherever n.L > 0 (top left sphere, against the same sphere without specular top right); on planes with crafted normals sweeping through n.h = 0 while n.L > 0, one-sided shininess 0 gives full specular up to n.L = 0 (bottom left) but two-sided lighting with a non-zero back shininess takes the general path where pow(0, 0) = 0, so the band with n.h <= 0 loses its specular (bottom right). */
#define SCENE_WIDTH 256
#define SCENE_HEIGHT 256
#include "../scene.h"
#include "light_common.h"

static void setup(void)
{
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0.0, 2.0, 0.0, 2.0, -3.0, 3.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
}

/* Plane tile whose normals turn in the xz plane from -80 to 170 degrees across x. */
static void crafted_plane(float x0, float y0)
{
    int i, j, n = 40;
    for (j = 0; j < n; j++) {
        glBegin(GL_TRIANGLE_STRIP);
        for (i = 0; i <= n; i++) {
            float u = (float)i / (float)n;
            float a = (-80.0f + 250.0f * u) * LIGHT_PI / 180.0f;
            float ya = y0 + 0.9f * (float)j / (float)n, yb = y0 + 0.9f * (float)(j + 1) / (float)n;
            float x = x0 + 0.9f * u;
            glNormal3f(sinf(a), 0.0f, cosf(a));
            glVertex2f(x, yb);
            glVertex2f(x, ya);
        }
        glEnd();
    }
}

static void draw(void)
{
    glClearColor(0.1f, 0.1f, 0.15f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glShadeModel(GL_SMOOTH);
    glLoadIdentity();
    light_reset_all();
    glEnable(GL_LIGHTING);
    light4(GL_LIGHT0, GL_POSITION, 0.8f, 0.0f, 0.6f, 0.0f);
    light4(GL_LIGHT0, GL_DIFFUSE, 0.5f, 0.5f, 0.5f, 1.0f);
    light4(GL_LIGHT0, GL_SPECULAR, 0.6f, 0.6f, 0.3f, 1.0f);
    glEnable(GL_LIGHT0);
    mat4(GL_FRONT_AND_BACK, GL_AMBIENT, 0.2f, 0.4f, 0.8f, 1.0f);
    mat4(GL_FRONT_AND_BACK, GL_DIFFUSE, 0.2f, 0.4f, 0.8f, 1.0f);

    glEnable(GL_CULL_FACE);
    glPushMatrix();
    glTranslatef(1.5f, 1.5f, 0.0f);
    light_sphere(0.45f, 32, 16);
    glPopMatrix();
    mat4(GL_FRONT_AND_BACK, GL_SPECULAR, 1.0f, 1.0f, 1.0f, 1.0f);
    glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 0.0f);
    glPushMatrix();
    glTranslatef(0.5f, 1.5f, 0.0f);
    light_sphere(0.45f, 32, 16);
    glPopMatrix();
    glDisable(GL_CULL_FACE);

    crafted_plane(0.05f, 0.05f);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
    glMaterialf(GL_BACK, GL_SHININESS, 10.0f);
    crafted_plane(1.05f, 0.05f);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_FALSE);
}

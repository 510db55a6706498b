/* fixedgl-scene: size 256x256 budget_gt1_pct 0.02 */
/* Two-sided lighting: an open cylinder tilted so its inside shows through the top, with a blue front and an orange back material, drawn with GL_LIGHT_MODEL_TWO_SIDE on (top left) and off (top right, the inside is lit with the outward normal and the front material), and a half-twisted ribbon with two-sided lighting across the bottom; depth test on. */
#define SCENE_WIDTH 256
#define SCENE_HEIGHT 256
#include "../scene.h"
#include "light_common.h"

static void setup(void)
{
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-2.0, 2.0, -2.0, 2.0, -5.0, 5.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glEnable(GL_DEPTH_TEST);
}

static void ribbon(void)
{
    int i, n = 48;
    float w = 0.35f;
    glBegin(GL_QUAD_STRIP);
    for (i = 0; i <= n; i++) {
        float u = (float)i / (float)n;
        float x = -1.8f + 3.6f * u;
        float t = LIGHT_PI * u, dt = LIGHT_PI / 3.6f;
        float c = cosf(t), s = sinf(t);
        float nx, len;
        /* normal of the helicoid at width +w and -w: (-w*dt, -sin t, cos t) */
        nx = -w * dt;
        len = sqrtf(nx * nx + 1.0f);
        glNormal3f(nx / len, -s / len, c / len);
        glVertex3f(x, w * c, w * s);
        glNormal3f(-nx / len, -s / len, c / len);
        glVertex3f(x, -w * c, -w * s);
    }
    glEnd();
}

static void draw(void)
{
    glClearColor(0.05f, 0.05f, 0.05f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glShadeModel(GL_SMOOTH);
    glDisable(GL_CULL_FACE);
    glLoadIdentity();
    light_reset_all();
    glEnable(GL_LIGHTING);
    light4(GL_LIGHT0, GL_POSITION, 0.3f, 0.6f, 1.0f, 0.0f);
    glEnable(GL_LIGHT0);
    mat4(GL_FRONT, GL_AMBIENT, 0.2f, 0.3f, 0.9f, 1.0f);
    mat4(GL_FRONT, GL_DIFFUSE, 0.2f, 0.3f, 0.9f, 1.0f);
    mat4(GL_FRONT, GL_SPECULAR, 0.5f, 0.5f, 0.5f, 1.0f);
    glMaterialf(GL_FRONT, GL_SHININESS, 30.0f);
    mat4(GL_BACK, GL_AMBIENT, 1.0f, 0.5f, 0.1f, 1.0f);
    mat4(GL_BACK, GL_DIFFUSE, 1.0f, 0.5f, 0.1f, 1.0f);
    mat4(GL_BACK, GL_SPECULAR, 0.3f, 0.3f, 0.0f, 1.0f);
    glMaterialf(GL_BACK, GL_SHININESS, 8.0f);

    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
    glPushMatrix();
    glTranslatef(-1.0f, 0.8f, 0.0f);
    glRotatef(40.0f, 1.0f, 0.0f, 0.0f);
    glRotatef(20.0f, 0.0f, 1.0f, 0.0f);
    light_cylinder(0.7f, -0.7f, 0.7f, 32, 4);
    glPopMatrix();

    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_FALSE);
    glPushMatrix();
    glTranslatef(1.0f, 0.8f, 0.0f);
    glRotatef(40.0f, 1.0f, 0.0f, 0.0f);
    glRotatef(20.0f, 0.0f, 1.0f, 0.0f);
    light_cylinder(0.7f, -0.7f, 0.7f, 32, 4);
    glPopMatrix();

    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
    glPushMatrix();
    glTranslatef(0.0f, -1.2f, 0.0f);
    glRotatef(-20.0f, 0.0f, 1.0f, 0.0f);
    glRotatef(15.0f, 1.0f, 0.0f, 0.0f);
    ribbon();
    glPopMatrix();
}

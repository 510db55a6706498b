/* fixedgl-scene: size 512x512 budget_gt1_pct 0.02 */
/* Heavier lit scene for timing: under glFrustum with the depth test, five overlapping 48x24 spheres with different materials (brass, red plastic, emerald with a little emission, chrome with shininess 128, per-vertex colour material) on a 48x48-cell floor, lit by a directional key light, an attenuated positional fill light and a spot light. */
#define SCENE_WIDTH 512
#define SCENE_HEIGHT 512
#include "../scene.h"
#include "light_common.h"

static void setup(void)
{
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-0.6, 0.6, -0.6, 0.6, 1.5, 20.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glEnable(GL_DEPTH_TEST);
}

static void material(float ar, float ag, float ab, float dr, float dg, float db, float sr,
                     float sg, float sb, float shininess)
{
    mat4(GL_FRONT, GL_AMBIENT, ar, ag, ab, 1.0f);
    mat4(GL_FRONT, GL_DIFFUSE, dr, dg, db, 1.0f);
    mat4(GL_FRONT, GL_SPECULAR, sr, sg, sb, 1.0f);
    glMaterialf(GL_FRONT, GL_SHININESS, shininess);
}

static void ball(float x, float y, float z, float r)
{
    glPushMatrix();
    glTranslatef(x, y, z);
    glRotatef(-70.0f, 1.0f, 0.0f, 0.0f);
    light_sphere(r, 48, 24);
    glPopMatrix();
}

static void draw(void)
{
    glClearColor(0.05f, 0.05f, 0.1f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glShadeModel(GL_SMOOTH);
    glEnable(GL_CULL_FACE);
    glLoadIdentity();
    light_reset_all();
    glEnable(GL_LIGHTING);
    model_ambient(0.15f, 0.15f, 0.15f);
    light4(GL_LIGHT0, GL_POSITION, -0.5f, 1.0f, 0.8f, 0.0f);
    light4(GL_LIGHT0, GL_DIFFUSE, 0.8f, 0.8f, 0.75f, 1.0f);
    glEnable(GL_LIGHT0);

    /* camera: look down at the floor from above and in front */
    glTranslatef(0.0f, -0.6f, -6.0f);
    glRotatef(25.0f, 1.0f, 0.0f, 0.0f);

    light4(GL_LIGHT1, GL_POSITION, 1.5f, 1.2f, 1.5f, 1.0f);
    light4(GL_LIGHT1, GL_DIFFUSE, 0.4f, 0.5f, 0.9f, 1.0f);
    light4(GL_LIGHT1, GL_SPECULAR, 0.4f, 0.5f, 0.9f, 1.0f);
    glLightf(GL_LIGHT1, GL_LINEAR_ATTENUATION, 0.3f);
    glLightf(GL_LIGHT1, GL_QUADRATIC_ATTENUATION, 0.1f);
    glEnable(GL_LIGHT1);
    light4(GL_LIGHT2, GL_POSITION, -1.5f, 3.0f, 0.5f, 1.0f);
    light3(GL_LIGHT2, GL_SPOT_DIRECTION, 0.5f, -1.0f, -0.2f);
    glLightf(GL_LIGHT2, GL_SPOT_CUTOFF, 25.0f);
    glLightf(GL_LIGHT2, GL_SPOT_EXPONENT, 6.0f);
    light4(GL_LIGHT2, GL_DIFFUSE, 0.9f, 0.8f, 0.5f, 1.0f);
    glEnable(GL_LIGHT2);

    /* floor y = 0, facing up */
    material(0.3f, 0.3f, 0.3f, 0.45f, 0.45f, 0.4f, 0.2f, 0.2f, 0.2f, 10.0f);
    glPushMatrix();
    glRotatef(-90.0f, 1.0f, 0.0f, 0.0f);
    light_plane(-3.0f, -3.0f, 3.0f, 3.0f, 48);
    glPopMatrix();

    material(0.33f, 0.22f, 0.03f, 0.78f, 0.57f, 0.11f, 0.99f, 0.94f, 0.81f, 28.0f);
    ball(-1.3f, 0.7f, -0.5f, 0.7f);
    material(0.3f, 0.02f, 0.02f, 0.8f, 0.05f, 0.05f, 0.7f, 0.7f, 0.7f, 32.0f);
    ball(0.1f, 0.6f, 0.3f, 0.6f);
    material(0.02f, 0.17f, 0.02f, 0.08f, 0.61f, 0.08f, 0.63f, 0.73f, 0.63f, 77.0f);
    mat4(GL_FRONT, GL_EMISSION, 0.0f, 0.08f, 0.03f, 1.0f);
    ball(1.3f, 0.8f, -0.9f, 0.8f);
    mat4(GL_FRONT, GL_EMISSION, 0.0f, 0.0f, 0.0f, 1.0f);
    material(0.25f, 0.25f, 0.25f, 0.4f, 0.4f, 0.4f, 0.77f, 0.77f, 0.77f, 128.0f);
    ball(-0.5f, 0.45f, 1.3f, 0.45f);
    material(0.2f, 0.2f, 0.2f, 0.8f, 0.8f, 0.8f, 0.5f, 0.5f, 0.5f, 20.0f);
    glColorMaterial(GL_FRONT, GL_AMBIENT_AND_DIFFUSE);
    glEnable(GL_COLOR_MATERIAL);
    glPushMatrix();
    glTranslatef(0.9f, 0.4f, 1.2f);
    light_sphere_ex(0.4f, 48, 24, 1.0f, 1, 1.0f);
    glPopMatrix();
    glDisable(GL_COLOR_MATERIAL);
    glColorMaterial(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE);
    glColor3f(1.0f, 1.0f, 1.0f);
}

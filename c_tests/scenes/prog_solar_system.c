/* fixedgl-scene: size 384x384 budget_gt1_pct 0.02 */
/* Textbook program: a solar system of push/pop matrices (sun, planets with tilted orbits, a moon around one planet), lit by a point light at the sun with the sun itself emissive, perspective and depth test; frame-independent, drawn at a fixed "day". */
#define SCENE_WIDTH 384
#define SCENE_HEIGHT 384
#include "../scene.h"
#include "light_common.h"

static void setup(void)
{
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-0.6, 0.6, -0.6, 0.6, 1.5, 40.0);
    glMatrixMode(GL_MODELVIEW);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_CULL_FACE);
    glShadeModel(GL_SMOOTH);
}

static void planet(float orbit, float radius, float year_deg, float day_deg, float tilt,
                   float r, float g, float b)
{
    glPushMatrix();
    glRotatef(tilt, 1.0f, 0.0f, 0.0f);
    glRotatef(year_deg, 0.0f, 1.0f, 0.0f);
    glTranslatef(orbit, 0.0f, 0.0f);
    glRotatef(day_deg, 0.0f, 1.0f, 0.0f);
    mat4(GL_FRONT, GL_AMBIENT, r * 0.3f, g * 0.3f, b * 0.3f, 1.0f);
    mat4(GL_FRONT, GL_DIFFUSE, r, g, b, 1.0f);
    light_sphere(radius, 24, 12);
}

static void draw(void)
{
    const float day = 117.0f;
    glClearColor(0.0f, 0.0f, 0.05f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glLoadIdentity();
    light_reset_all();
    glTranslatef(0.0f, -0.5f, -9.0f);
    glRotatef(25.0f, 1.0f, 0.0f, 0.0f);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    light4(GL_LIGHT0, GL_POSITION, 0.0f, 0.0f, 0.0f, 1.0f);
    glLightf(GL_LIGHT0, GL_QUADRATIC_ATTENUATION, 0.01f);
    model_ambient(0.1f, 0.1f, 0.1f);

    /* The sun: emissive, unaffected by its own light. */
    mat4(GL_FRONT, GL_EMISSION, 1.0f, 0.8f, 0.2f, 1.0f);
    mat4(GL_FRONT, GL_DIFFUSE, 0.0f, 0.0f, 0.0f, 1.0f);
    light_sphere(0.9f, 32, 16);
    mat4(GL_FRONT, GL_EMISSION, 0.0f, 0.0f, 0.0f, 1.0f);
    mat4(GL_FRONT, GL_SPECULAR, 0.4f, 0.4f, 0.4f, 1.0f);
    glMaterialf(GL_FRONT, GL_SHININESS, 30.0f);

    planet(2.0f, 0.25f, day * 4.1f, day * 10.0f, 3.0f, 0.7f, 0.7f, 0.7f);
    glPopMatrix();
    planet(3.4f, 0.45f, day * 1.6f, day * 20.0f, -5.0f, 0.9f, 0.6f, 0.3f);
    glPopMatrix();
    /* Earth and its moon: the moon's matrix is pushed inside the earth's. */
    planet(5.0f, 0.5f, day, day * 360.0f, 7.0f, 0.2f, 0.4f, 1.0f);
    glPushMatrix();
    glRotatef(day * 13.0f, 0.0f, 1.0f, 0.0f);
    glTranslatef(0.9f, 0.0f, 0.0f);
    mat4(GL_FRONT, GL_DIFFUSE, 0.8f, 0.8f, 0.75f, 1.0f);
    light_sphere(0.15f, 16, 8);
    glPopMatrix();
    glPopMatrix();
    planet(7.0f, 0.35f, day * 0.53f, day * 350.0f, 2.0f, 1.0f, 0.3f, 0.2f);
    glPopMatrix();
}

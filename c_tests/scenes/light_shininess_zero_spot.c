/* fixedgl-scene: size 256x256 budget_gt1_pct 0.02 */
/* Mesa's shininess-0 path with attenuated and spot lights: with every shininess 0 the specular factor is not 1 but the degenerate LIT's (n.L)^(n.L) scaled by attenuation and spot; four spheres: directional (plain quirk), attenuated positional, spot, attenuated spot. */
#define SCENE_WIDTH 256
#define SCENE_HEIGHT 256
#include "../scene.h"
#include "light_common.h"

static void setup(void)
{
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-2.0, 2.0, -2.0, 2.0, -4.0, 4.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
}

static void sphere_at(float x, float y)
{
    glPushMatrix();
    glTranslatef(x, y, 0.0f);
    light_sphere(0.9f, 40, 20);
    glPopMatrix();
}

static void draw(void)
{
    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glEnable(GL_CULL_FACE);
    glLoadIdentity();
    light_reset_all();
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    mat4(GL_FRONT, GL_AMBIENT, 0.1f, 0.1f, 0.1f, 1.0f);
    mat4(GL_FRONT, GL_DIFFUSE, 0.2f, 0.2f, 0.5f, 1.0f);
    mat4(GL_FRONT, GL_SPECULAR, 0.7f, 0.6f, 0.3f, 1.0f);
    glMaterialf(GL_FRONT, GL_SHININESS, 0.0f);

    /* directional, no attenuation: full specular wherever n.L > 0 */
    light4(GL_LIGHT0, GL_POSITION, -0.5f, 0.7f, 1.0f, 0.0f);
    sphere_at(-1.0f, 1.0f);

    /* positional, attenuated */
    light4(GL_LIGHT0, GL_POSITION, 1.0f, 2.5f, 2.0f, 1.0f);
    glLightf(GL_LIGHT0, GL_CONSTANT_ATTENUATION, 0.5f);
    glLightf(GL_LIGHT0, GL_LINEAR_ATTENUATION, 0.3f);
    sphere_at(1.0f, 1.0f);

    /* spot, no attenuation */
    glLightf(GL_LIGHT0, GL_CONSTANT_ATTENUATION, 1.0f);
    glLightf(GL_LIGHT0, GL_LINEAR_ATTENUATION, 0.0f);
    light4(GL_LIGHT0, GL_POSITION, -1.0f, -1.0f, 3.0f, 1.0f);
    light3(GL_LIGHT0, GL_SPOT_DIRECTION, 0.0f, 0.0f, -1.0f);
    glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 25.0f);
    glLightf(GL_LIGHT0, GL_SPOT_EXPONENT, 4.0f);
    sphere_at(-1.0f, -1.0f);

    /* spot, attenuated */
    light4(GL_LIGHT0, GL_POSITION, 1.0f, -1.0f, 3.0f, 1.0f);
    glLightf(GL_LIGHT0, GL_QUADRATIC_ATTENUATION, 0.05f);
    sphere_at(1.0f, -1.0f);
}

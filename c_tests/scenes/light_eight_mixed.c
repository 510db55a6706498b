/* fixedgl-scene: size 256x256 budget_gt1_pct 0.02 */
/* All eight lights at once on a 48x24 sphere in front of a 64x64-cell back plane: two coloured directional lights, a plain and a linearly attenuated positional light, two spot lights (one also attenuated), a quadratically attenuated positional light and a directional light with a spot cone (constant spot factor); specular on. */
#define SCENE_WIDTH 256
#define SCENE_HEIGHT 256
#include "../scene.h"
#include "light_common.h"

static void setup(void)
{
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-1.25, 1.25, -1.25, 1.25, -3.0, 3.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
}

static void color_light(GLenum l, float r, float g, float b)
{
    light4(l, GL_DIFFUSE, r, g, b, 1.0f);
    light4(l, GL_SPECULAR, r, g, b, 1.0f);
    glEnable(l);
}

static void draw(void)
{
    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glShadeModel(GL_SMOOTH);
    glLoadIdentity();
    light_reset_all();
    glEnable(GL_LIGHTING);
    model_ambient(0.1f, 0.1f, 0.1f);

    light4(GL_LIGHT0, GL_POSITION, -1.0f, 1.0f, 1.0f, 0.0f);
    color_light(GL_LIGHT0, 0.35f, 0.35f, 0.35f);
    light4(GL_LIGHT1, GL_POSITION, 1.0f, -0.2f, 0.3f, 0.0f);
    color_light(GL_LIGHT1, 0.6f, 0.1f, 0.1f);
    light4(GL_LIGHT2, GL_POSITION, -1.1f, -1.0f, 0.7f, 1.0f);
    color_light(GL_LIGHT2, 0.1f, 0.6f, 0.1f);
    light4(GL_LIGHT3, GL_POSITION, 1.0f, 1.0f, 0.6f, 1.0f);
    glLightf(GL_LIGHT3, GL_LINEAR_ATTENUATION, 1.0f);
    color_light(GL_LIGHT3, 0.2f, 0.3f, 1.0f);
    light4(GL_LIGHT4, GL_POSITION, 0.0f, 1.3f, 0.9f, 1.0f);
    light3(GL_LIGHT4, GL_SPOT_DIRECTION, 0.0f, -1.0f, -0.4f);
    glLightf(GL_LIGHT4, GL_SPOT_CUTOFF, 30.0f);
    glLightf(GL_LIGHT4, GL_SPOT_EXPONENT, 8.0f);
    color_light(GL_LIGHT4, 0.9f, 0.8f, 0.1f);
    light4(GL_LIGHT5, GL_POSITION, -1.2f, -0.1f, 1.2f, 1.0f);
    light3(GL_LIGHT5, GL_SPOT_DIRECTION, 1.0f, -0.3f, -1.0f);
    glLightf(GL_LIGHT5, GL_SPOT_CUTOFF, 20.0f);
    glLightf(GL_LIGHT5, GL_QUADRATIC_ATTENUATION, 0.3f);
    color_light(GL_LIGHT5, 0.9f, 0.1f, 0.9f);
    light4(GL_LIGHT6, GL_POSITION, 0.5f, -0.7f, 1.1f, 1.0f);
    glLightf(GL_LIGHT6, GL_CONSTANT_ATTENUATION, 0.3f);
    glLightf(GL_LIGHT6, GL_QUADRATIC_ATTENUATION, 2.0f);
    color_light(GL_LIGHT6, 0.1f, 0.8f, 0.8f);
    light4(GL_LIGHT7, GL_POSITION, 0.2f, 0.6f, 1.0f, 0.0f);
    light3(GL_LIGHT7, GL_SPOT_DIRECTION, 0.0f, -0.3f, -1.0f);
    glLightf(GL_LIGHT7, GL_SPOT_CUTOFF, 45.0f);
    glLightf(GL_LIGHT7, GL_SPOT_EXPONENT, 4.0f);
    color_light(GL_LIGHT7, 0.5f, 0.3f, 0.1f);

    mat4(GL_FRONT, GL_SPECULAR, 0.6f, 0.6f, 0.6f, 1.0f);
    glMaterialf(GL_FRONT, GL_SHININESS, 40.0f);
    glDisable(GL_CULL_FACE);
    mat4(GL_FRONT, GL_AMBIENT, 0.3f, 0.3f, 0.3f, 1.0f);
    mat4(GL_FRONT, GL_DIFFUSE, 0.3f, 0.3f, 0.3f, 1.0f);
    glPushMatrix();
    glTranslatef(0.0f, 0.0f, -1.0f);
    light_plane(-1.25f, -1.25f, 1.25f, 1.25f, 64);
    glPopMatrix();
    glEnable(GL_CULL_FACE);
    mat4(GL_FRONT, GL_AMBIENT, 0.8f, 0.8f, 0.8f, 1.0f);
    mat4(GL_FRONT, GL_DIFFUSE, 0.8f, 0.8f, 0.8f, 1.0f);
    glRotatef(15.0f, 1.0f, 0.0f, 0.0f);
    light_sphere(0.8f, 48, 24);
}

/* fixedgl-scene: size 384x256 budget_gt1_pct 0.02 */
/* Distance attenuation of positional lights just above tessellated planes: six tiles with (kc,kl,kq) = (1,0,0), (3,0,0), (1,4,0), (1,0,16), (0.5,2,8), and a red and a blue attenuated light with an ambient part (attenuated as well) on one tile; white specular with shininess 10. */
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

static void point_light(GLenum l, float x, float y, float z, float kc, float kl, float kq)
{
    light4(l, GL_POSITION, x, y, z, 1.0f);
    glLightf(l, GL_CONSTANT_ATTENUATION, kc);
    glLightf(l, GL_LINEAR_ATTENUATION, kl);
    glLightf(l, GL_QUADRATIC_ATTENUATION, kq);
    glEnable(l);
}

static void tile(int tx, int ty, GLenum l, float kc, float kl, float kq)
{
    float x0 = (float)tx + 0.02f, y0 = (float)ty + 0.02f;
    point_light(l, x0 + 0.48f, y0 + 0.5f, 0.25f, kc, kl, kq);
    light_plane(x0, y0, x0 + 0.96f, y0 + 0.96f, 40);
    glDisable(l);
}

static void draw(void)
{
    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glShadeModel(GL_SMOOTH);
    glLoadIdentity();
    light_reset_all();
    glEnable(GL_LIGHTING);
    model_ambient(0.05f, 0.05f, 0.05f);
    mat4(GL_FRONT, GL_DIFFUSE, 0.9f, 0.85f, 0.7f, 1.0f);
    mat4(GL_FRONT, GL_SPECULAR, 0.4f, 0.4f, 0.4f, 1.0f);
    glMaterialf(GL_FRONT, GL_SHININESS, 10.0f);

    tile(0, 1, GL_LIGHT0, 1.0f, 0.0f, 0.0f);
    tile(1, 1, GL_LIGHT0, 3.0f, 0.0f, 0.0f);
    tile(2, 1, GL_LIGHT0, 1.0f, 4.0f, 0.0f);
    tile(0, 0, GL_LIGHT0, 1.0f, 0.0f, 16.0f);
    tile(1, 0, GL_LIGHT0, 0.5f, 2.0f, 8.0f);

    light4(GL_LIGHT1, GL_DIFFUSE, 1.0f, 0.2f, 0.1f, 1.0f);
    light4(GL_LIGHT1, GL_AMBIENT, 0.4f, 0.0f, 0.0f, 1.0f);
    light4(GL_LIGHT2, GL_DIFFUSE, 0.1f, 0.3f, 1.0f, 1.0f);
    light4(GL_LIGHT2, GL_SPECULAR, 0.5f, 0.5f, 1.0f, 1.0f);
    light4(GL_LIGHT2, GL_AMBIENT, 0.0f, 0.0f, 0.3f, 1.0f);
    point_light(GL_LIGHT1, 2.3f, 0.3f, 0.2f, 0.2f, 1.0f, 6.0f);
    point_light(GL_LIGHT2, 2.7f, 0.7f, 0.35f, 0.1f, 0.5f, 4.0f);
    light_plane(2.02f, 0.02f, 2.98f, 0.98f, 40);
}

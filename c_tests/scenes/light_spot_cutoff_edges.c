/* fixedgl-scene: size 256x256 budget_gt1_pct 0.02 */
/* Spot cutoff edge cases on 64x64-cell planes: cutoff 90 with the spot direction along the plane (exactly half the plane lit, exponent 0), cutoff 180 with an exponent set (no cone at all), exponent 128 inside a 10 degree cone (very sharp falloff), and a 3 degree cone beside a cutoff-0 light aimed exactly at a vertex (Mesa's strict test: cutoff 0 lights nothing). */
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

static void spot(GLenum l, float x, float y, float z, float dx, float dy, float dz, float cutoff,
                 float exponent, float r, float g, float b)
{
    light4(l, GL_POSITION, x, y, z, 1.0f);
    light3(l, GL_SPOT_DIRECTION, dx, dy, dz);
    glLightf(l, GL_SPOT_EXPONENT, exponent);
    glLightf(l, GL_SPOT_CUTOFF, cutoff);
    light4(l, GL_DIFFUSE, r, g, b, 1.0f);
    light4(l, GL_SPECULAR, r, g, b, 1.0f);
    glEnable(l);
}

static void tile(int tx, int ty)
{
    float x0 = (float)tx, y0 = (float)ty;
    light_plane(x0 + 0.0625f, y0 + 0.0625f, x0 + 0.9375f, y0 + 0.9375f, 56);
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
    mat4(GL_FRONT, GL_SPECULAR, 0.3f, 0.3f, 0.3f, 1.0f);
    glMaterialf(GL_FRONT, GL_SHININESS, 8.0f);

    spot(GL_LIGHT0, 0.5f, 1.5f, 0.3f, 1.0f, 0.0f, 0.0f, 90.0f, 0.0f, 0.9f, 0.8f, 0.6f);
    tile(0, 1);
    glDisable(GL_LIGHT0);

    spot(GL_LIGHT1, 1.5f, 1.5f, 0.4f, 1.0f, 0.0f, 0.0f, 180.0f, 50.0f, 0.6f, 0.9f, 0.6f);
    tile(1, 1);
    glDisable(GL_LIGHT1);

    spot(GL_LIGHT2, 0.5f, 0.5f, 0.8f, 0.0f, 0.0f, -1.0f, 10.0f, 128.0f, 1.0f, 1.0f, 1.0f);
    tile(0, 0);
    glDisable(GL_LIGHT2);

    spot(GL_LIGHT3, 1.25f, 0.5f, 0.8f, 0.0f, 0.0f, -1.0f, 3.0f, 0.0f, 0.4f, 0.9f, 1.0f);
    spot(GL_LIGHT4, 1.75f, 0.5f, 0.8f, 0.0f, 0.0f, -1.0f, 0.0f, 0.0f, 1.0f, 0.0f, 0.0f);
    tile(1, 0);
}

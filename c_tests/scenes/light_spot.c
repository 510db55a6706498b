/* fixedgl-scene: size 256x256 budget_gt1_pct 0.02 */
/* Spot lights on finely tessellated planes (58x58 cells per tile): four tiles with cutoff/exponent 20/0 (hard disc), 35/10 tilted (ellipse), 60/12 low over the plane (soft centre, with a light ambient term that is also cut by the cone) and two overlapping red/green spots 25/5 and 30/2, plus a shiny material so the specular term is coned too. */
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
    glLightf(l, GL_SPOT_CUTOFF, cutoff);
    glLightf(l, GL_SPOT_EXPONENT, exponent);
    light4(l, GL_DIFFUSE, r, g, b, 1.0f);
    light4(l, GL_SPECULAR, r, g, b, 1.0f);
    glEnable(l);
}

static void tile(int tx, int ty)
{
    float x0 = (float)tx + 0.02f, y0 = (float)ty + 0.02f;
    light_plane(x0, y0, x0 + 0.96f, y0 + 0.96f, 58);
}

static void draw(void)
{
    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glShadeModel(GL_SMOOTH);
    glLoadIdentity();
    light_reset_all();
    glEnable(GL_LIGHTING);
    model_ambient(0.08f, 0.08f, 0.1f);
    mat4(GL_FRONT, GL_SPECULAR, 0.5f, 0.5f, 0.5f, 1.0f);
    glMaterialf(GL_FRONT, GL_SHININESS, 16.0f);

    /* top left: narrow hard-edged cone straight down */
    spot(GL_LIGHT0, 0.5f, 1.5f, 1.0f, 0.0f, 0.0f, -1.0f, 20.0f, 0.0f, 0.6f, 0.6f, 0.6f);
    tile(0, 1);
    glDisable(GL_LIGHT0);

    /* top right: tilted cone, exponent 10 */
    spot(GL_LIGHT1, 1.3f, 1.4f, 0.6f, 0.35f, 0.2f, -1.0f, 35.0f, 10.0f, 1.0f, 0.9f, 0.5f);
    tile(1, 1);
    glDisable(GL_LIGHT1);

    /* bottom left: wide cone close to the plane, exponent 40, with a spotted ambient term */
    spot(GL_LIGHT2, 0.45f, 0.5f, 0.35f, 0.1f, 0.0f, -1.0f, 60.0f, 12.0f, 0.4f, 0.9f, 0.9f);
    light4(GL_LIGHT2, GL_AMBIENT, 0.5f, 0.0f, 0.5f, 1.0f);
    tile(0, 0);
    glDisable(GL_LIGHT2);

    /* bottom right: two overlapping coloured spots */
    spot(GL_LIGHT3, 1.35f, 0.45f, 0.7f, 0.1f, 0.1f, -1.0f, 25.0f, 5.0f, 0.7f, 0.1f, 0.1f);
    spot(GL_LIGHT4, 1.65f, 0.6f, 0.6f, -0.15f, -0.05f, -1.0f, 30.0f, 2.0f, 0.1f, 0.6f, 0.2f);
    tile(1, 0);
}

/* fixedgl-scene: size 256x256 budget_gt1_pct 0.02 */
/* Stiff exponents and cone limits, one case per 64x64 tile: shininess 128 tight highlights (directional, positional, local viewer, two-sided), spot exponent 128 with a 1 degree cutoff, cutoff exactly 90 (with the vertex dot exactly 0 along a line) and 180 (exponent ignored), cutoff 0, shininess 0 where n.h <= 0 but n.L > 0 (Mesa's degenerate LIT gives full specular there) and the same with a non-zero back shininess (pow(0, 0) = 0). */
#define SCENE_WIDTH 256
#define SCENE_HEIGHT 256
#include "../scene.h"
#include "extreme_common.h"

static void setup(void)
{
    glEnable(GL_SCISSOR_TEST);
}

static void shiny(float s)
{
    ex_mat4(GL_FRONT_AND_BACK, GL_SPECULAR, 1.0f, 1.0f, 1.0f, 1.0f);
    glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, s);
}

static void spot(float x, float y, float z, float dx, float dy, float dz, float cutoff,
                 float exponent)
{
    ex_light4(GL_LIGHT0, GL_POSITION, x, y, z, 1.0f);
    ex_light4(GL_LIGHT0, GL_SPOT_DIRECTION, dx, dy, dz, 0.0f);
    glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, cutoff);
    glLightf(GL_LIGHT0, GL_SPOT_EXPONENT, exponent);
}

static void begin_case(int index)
{
    ex_reset();
    ex_tile(index % 4, index / 4, 4);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
}

static void draw(void)
{
    int c = 0;
    glDisable(GL_SCISSOR_TEST);
    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glEnable(GL_SCISSOR_TEST);

    /* 0: shininess 128, directional light slightly off axis: a highlight a few pixels wide. */
    begin_case(c++);
    shiny(128.0f);
    ex_light4(GL_LIGHT0, GL_POSITION, 0.1f, 0.15f, 1.0f, 0.0f);
    ex_normal_disc(-1, -1, 1, 1, 0, 48, 1.0f);

    /* 1: shininess 128 with a positional light close to a plane (half vector varies). */
    begin_case(c++);
    shiny(128.0f);
    ex_light4(GL_LIGHT0, GL_POSITION, 0.1f, -0.2f, 0.3f, 1.0f);
    ex_plane(-1, -1, 1, 1, 0, 48);

    /* 2: shininess 128, local viewer, positional light. */
    begin_case(c++);
    shiny(128.0f);
    glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, 1);
    ex_light4(GL_LIGHT0, GL_POSITION, -0.3f, 0.2f, 0.5f, 1.0f);
    ex_plane(-1, -1, 1, 1, -0.5f, 48);

    /* 3: shininess 128 two-sided, back faces lit by a light behind. */
    begin_case(c++);
    shiny(128.0f);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, 1);
    ex_light4(GL_LIGHT0, GL_POSITION, 0.2f, 0.1f, -1.0f, 0.0f);
    ex_normal_disc(-1, -1, 1, 1, 0, 48, 1.0f);

    /* 4: spot exponent 128, cutoff 1 degree, straight down onto a plane. */
    begin_case(c++);
    spot(0.05f, -0.02f, 6.0f, 0.0f, 0.0f, -1.0f, 1.0f, 128.0f);
    ex_plane(-1, -1, 1, 1, 0, 64);

    /* 5: the same cone tilted, exponent 128 and cutoff 1 degree, nearer the plane. */
    begin_case(c++);
    spot(-0.5f, 0.0f, 2.0f, 0.25f, 0.05f, -1.0f, 1.0f, 128.0f);
    ex_plane(-1, -1, 1, 1, 0, 64);

    /* 6: cutoff exactly 90, the light in the plane of the surface's central row, pointing
     * along +y: the row y = 0 has dot exactly 0 (unlit, strict test / pow(0) = 0). */
    begin_case(c++);
    spot(0.0f, 0.0f, 0.0f, 0.0f, 1.0f, 0.0f, 90.0f, 0.0f);
    glLightf(GL_LIGHT0, GL_CONSTANT_ATTENUATION, 1.0f);
    ex_normal_disc(-1, -1, 1, 1, 0.0f, 32, 1.0f);

    /* 7: cutoff 90 with exponent 128, light above the plane pointing sideways. */
    begin_case(c++);
    spot(0.0f, 0.0f, 0.5f, 1.0f, 0.0f, 0.0f, 90.0f, 128.0f);
    ex_plane(-1, -1, 1, 1, 0, 48);

    /* 8: cutoff 180 with exponent 128: not a spot light, the exponent has no effect. */
    begin_case(c++);
    spot(0.0f, 0.0f, 0.5f, 1.0f, 0.0f, 0.0f, 180.0f, 128.0f);
    ex_plane(-1, -1, 1, 1, 0, 48);

    /* 9: cutoff 0: lit nowhere (strict test, cos 0 = 1). */
    begin_case(c++);
    spot(0.0f, 0.0f, 1.0f, 0.0f, 0.0f, -1.0f, 0.0f, 0.0f);
    ex_light4(GL_LIGHT0, GL_AMBIENT, 0.3f, 0.6f, 0.3f, 1.0f);
    ex_plane(-1, -1, 1, 1, 0, 32);

    /* 10: shininess 0, light nearly opposite the viewer: regions with n.L > 0 and n.h <= 0,
     * including n.h exactly 0 on the normal (1, 0, -1)/sqrt2 for L = (1, 0, 0). */
    begin_case(c++);
    shiny(0.0f);
    ex_light4(GL_LIGHT0, GL_POSITION, 1.0f, 0.0f, 0.0f, 0.0f);
    ex_normal_disc(-1, -1, 1, 1, 0, 48, 1.0f);

    /* 11: as 10, two-sided with back shininess 5: the general path, pow(0, 0) = 0 in front. */
    begin_case(c++);
    shiny(0.0f);
    glMaterialf(GL_BACK, GL_SHININESS, 5.0f);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, 1);
    ex_light4(GL_LIGHT0, GL_POSITION, 1.0f, 0.0f, 0.0f, 0.0f);
    ex_normal_disc(-1, -1, 1, 1, 0, 48, 1.0f);

    /* 12: shininess 0.0001 (tiny non-zero exponent: pow(x, tiny) ~ 1 except x = 0). */
    begin_case(c++);
    shiny(0.0001f);
    ex_light4(GL_LIGHT0, GL_POSITION, 0.7f, 0.0f, 0.2f, 0.0f);
    ex_normal_disc(-1, -1, 1, 1, 0, 48, 1.0f);

    /* 13: spot exponent 0.0001 with cutoff 89.999. */
    begin_case(c++);
    spot(0.0f, 0.0f, 0.2f, 0.0f, 1.0f, -1.0f, 89.999f, 0.0001f);
    ex_plane(-1, -1, 1, 1, 0, 48);

    /* 14: eight lights with shininess 128 at once, coloured. */
    begin_case(c++);
    shiny(128.0f);
    {
        int i;
        for (i = 0; i < 8; i++) {
            GLenum l = (GLenum)(GL_LIGHT0 + i);
            float a = (float)i * 0.785398f;
            ex_light4(l, GL_POSITION, 0.6f * cosf(a), 0.6f * sinf(a), 1.0f, 0.0f);
            ex_light4(l, GL_DIFFUSE, 0.1f * (float)(i & 1), 0.1f * (float)((i >> 1) & 1),
                      0.1f * (float)(i >> 2), 1.0f);
            ex_light4(l, GL_SPECULAR, (float)(i & 1), (float)((i >> 1) & 1), (float)(i >> 2),
                      1.0f);
            glEnable(l);
        }
    }
    ex_normal_disc(-1, -1, 1, 1, 0, 48, 1.0f);

    /* 15: separate specular with shininess 128 over a dark diffuse. */
    begin_case(c++);
    shiny(128.0f);
    glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SEPARATE_SPECULAR_COLOR);
    ex_mat4(GL_FRONT, GL_DIFFUSE, 0.1f, 0.1f, 0.3f, 1.0f);
    ex_light4(GL_LIGHT0, GL_POSITION, -0.2f, 0.3f, 1.0f, 0.0f);
    ex_normal_disc(-1, -1, 1, 1, 0, 48, 1.0f);
}

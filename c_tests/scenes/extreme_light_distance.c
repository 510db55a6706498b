/* fixedgl-scene: size 256x256 budget_gt1_pct 0.02 */
/* Stiff attenuation and distances, one case per 64x64 tile: quadratic attenuation 1e-8, 1e-4, 1, 1e4 and 1e8 (with matching light heights), linear 1e8 and constant 1e-8, a light exactly on a grid vertex (d = 0) with and without attenuation, lights at 1e30 and 1e-30 (w = 1e-30, so x/w overflows), a light 1e-6 above the surface, a spot on a vertex, and all terms of a light at w = -1. */
#define SCENE_WIDTH 256
#define SCENE_HEIGHT 256
#include "../scene.h"
#include "extreme_common.h"

static void setup(void)
{
    glEnable(GL_SCISSOR_TEST);
}

static void begin_case(int index)
{
    ex_reset();
    ex_tile(index % 4, index / 4, 4);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    ex_light4(GL_LIGHT0, GL_AMBIENT, 0.05f, 0.1f, 0.2f, 1.0f);
    ex_mat4(GL_FRONT_AND_BACK, GL_SPECULAR, 0.6f, 0.6f, 0.6f, 1.0f);
    glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 20.0f);
}

static void atten(float kc, float kl, float kq)
{
    glLightf(GL_LIGHT0, GL_CONSTANT_ATTENUATION, kc);
    glLightf(GL_LIGHT0, GL_LINEAR_ATTENUATION, kl);
    glLightf(GL_LIGHT0, GL_QUADRATIC_ATTENUATION, kq);
}

static void draw(void)
{
    int c = 0;
    glDisable(GL_SCISSOR_TEST);
    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glEnable(GL_SCISSOR_TEST);

    /* 0-4: quadratic attenuation over 16 decades, the light height chosen so the falloff
     * is visible (1/(kq d^2) ~ 1 at d ~ kq^-1/2). */
    {
        static const float kq[5] = { 1e-8f, 1e-4f, 1.0f, 1e4f, 1e8f };
        static const float h[5] = { 5000.0f, 50.0f, 0.5f, 0.005f, 0.00005f };
        int i;
        for (i = 0; i < 5; i++) {
            begin_case(c++);
            atten(0.0f, 0.0f, kq[i]);
            glPushMatrix();
            glScalef(1.0f / (h[i] * 4.0f), 1.0f / (h[i] * 4.0f), 1.0f);
            ex_light4(GL_LIGHT0, GL_POSITION, 0.3f * h[i], 0.2f * h[i], h[i], 1.0f);
            ex_plane(-4.0f * h[i], -4.0f * h[i], 4.0f * h[i], 4.0f * h[i], 0.0f, 40);
            glPopMatrix();
        }
    }

    /* 5: linear attenuation 1e8 plus constant 1e-8, light close above the plane. */
    begin_case(c++);
    atten(1e-8f, 1e8f, 0.0f);
    ex_light4(GL_LIGHT0, GL_POSITION, 0.0f, 0.0f, 1e-8f, 1.0f);
    ex_plane(-1, -1, 1, 1, 0, 40);

    /* 6: a light exactly on a grid vertex, no attenuation (d = 0, VP = 0/0). */
    begin_case(c++);
    ex_light4(GL_LIGHT0, GL_POSITION, 0.0f, 0.0f, 0.0f, 1.0f);
    ex_normal_disc(-1, -1, 1, 1, 0, 32, 1.0f);

    /* 7: a light exactly on a grid vertex with constant+quadratic attenuation. */
    begin_case(c++);
    atten(1.0f, 0.0f, 1.0f);
    ex_light4(GL_LIGHT0, GL_POSITION, 0.25f, 0.25f, 0.0f, 1.0f);
    ex_normal_disc(-1, -1, 1, 1, 0, 32, 1.0f);

    /* 8: light at distance 1e30 with w = 1, attenuated (d^2 overflows to inf). */
    begin_case(c++);
    atten(1.0f, 0.0f, 1.0f);
    ex_light4(GL_LIGHT0, GL_POSITION, 1e30f, 0.5e30f, 1e30f, 1.0f);
    ex_normal_disc(-1, -1, 1, 1, 0, 32, 1.0f);

    /* 9: light at (0.2, 0.1, 1) with w = 1e-30: x/w = 2e29, direction (0.2, 0.1, 1). */
    begin_case(c++);
    ex_light4(GL_LIGHT0, GL_POSITION, 0.2f, 0.1f, 1.0f, 1e-30f);
    ex_normal_disc(-1, -1, 1, 1, 0, 32, 1.0f);

    /* 10: w = 1e-30 with linear attenuation: d ~ 1e30, attenuation ~ 1e-30 (ambient only). */
    begin_case(c++);
    atten(0.0f, 1.0f, 0.0f);
    ex_light4(GL_LIGHT0, GL_POSITION, 0.2f, 0.1f, 1.0f, 1e-30f);
    ex_normal_disc(-1, -1, 1, 1, 0, 32, 1.0f);

    /* 11: light 1e-6 above the plane, no attenuation (only the pixel below is lit). */
    begin_case(c++);
    ex_light4(GL_LIGHT0, GL_POSITION, 0.01f, 0.02f, 1e-6f, 1.0f);
    ex_plane(-1, -1, 1, 1, 0, 40);

    /* 12: a spot light exactly on a vertex. */
    begin_case(c++);
    ex_light4(GL_LIGHT0, GL_POSITION, -0.5f, 0.0f, 0.0f, 1.0f);
    ex_light4(GL_LIGHT0, GL_SPOT_DIRECTION, 1.0f, 0.0f, 0.0f, 0.0f);
    glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 45.0f);
    glLightf(GL_LIGHT0, GL_SPOT_EXPONENT, 2.0f);
    ex_normal_disc(-1, -1, 1, 1, 0, 32, 1.0f);

    /* 13: light with w = -1 (position divided by a negative w). */
    begin_case(c++);
    atten(0.5f, 0.5f, 0.0f);
    ex_light4(GL_LIGHT0, GL_POSITION, -0.3f, -0.3f, -1.0f, -1.0f);
    ex_normal_disc(-1, -1, 1, 1, 0, 32, 1.0f);

    /* 14: light at 1e-30 from the origin (a denormal-scale position) with w = 1. */
    begin_case(c++);
    atten(1.0f, 1.0f, 1.0f);
    ex_light4(GL_LIGHT0, GL_POSITION, 1e-30f, 1e-38f, 1e-40f, 1.0f);
    ex_plane(-1, -1, 1, 1, 0.5f, 40);

    /* 15: maximum attenuation everywhere: kc = kl = kq = 3.4e38 (attenuation ~ 0). */
    begin_case(c++);
    atten(3.4e38f, 3.4e38f, 3.4e38f);
    ex_light4(GL_LIGHT0, GL_POSITION, 0.0f, 0.0f, 1.0f, 1.0f);
    ex_normal_disc(-1, -1, 1, 1, 0, 32, 1.0f);
}

/* fixedgl-scene: size 256x256 budget_gt1_pct 0.02 */
/* Near/far ratios from 1e-6 to 1e6 with near-coplanar surfaces, one case per 64x64 tile: glFrustum with near/far 1e-6/1, 1e-3/1e3, 1/1e6 and 1e-6/1e6, each with two interpenetrating planes whose depths differ by one part in 1e3 to 1e7, plus glOrtho with near = far +- 1e-6 and near > far, depth ranges (0.5, 0.5) and (1, 0), and the same triangle drawn twice with GL_LEQUAL and GL_LESS. */
/* Where two surfaces are closer than the 24-bit depth resolution the winner of a pixel is decided by the last bit of window z; fixedgl computes it as llvmpipe does, so even the z-fighting pixels match (0 of 65536 differ on this host). */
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
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glDepthRange(0.0, 1.0);
}

/* Two planes at eye depth -d, tilted opposite ways by a relative amount eps, so that they
 * cross in the middle of the tile. */
static void crossing(float d, float eps, float half)
{
    glBegin(GL_QUADS);
    glColor3f(0.9f, 0.3f, 0.1f);
    glVertex3f(-half, -half, -d * (1.0f - eps));
    glVertex3f(half, -half, -d * (1.0f + eps));
    glVertex3f(half, half, -d * (1.0f + eps));
    glVertex3f(-half, half, -d * (1.0f - eps));
    glColor3f(0.1f, 0.4f, 0.9f);
    glVertex3f(-half, -half, -d * (1.0f + eps));
    glVertex3f(half, -half, -d * (1.0f - eps));
    glVertex3f(half, half, -d * (1.0f - eps));
    glVertex3f(-half, half, -d * (1.0f + eps));
    glEnd();
}

static void frustum_case(int *c, double n, double f, float d, float eps)
{
    begin_case((*c)++);
    glMatrixMode(GL_PROJECTION);
    glFrustum(-n, n, -n, n, n, f);
    glMatrixMode(GL_MODELVIEW);
    crossing(d, eps, 0.8f * d);
}

static void draw(void)
{
    int c = 0;
    glDisable(GL_SCISSOR_TEST);
    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glClearDepth(1.0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_SCISSOR_TEST);

    frustum_case(&c, 1e-6, 1.0, 0.5f, 1e-3f);
    frustum_case(&c, 1e-6, 1.0, 1e-5f, 1e-5f);
    frustum_case(&c, 1e-3, 1e3, 1.0f, 1e-4f);
    frustum_case(&c, 1e-3, 1e3, 900.0f, 1e-3f);
    frustum_case(&c, 1.0, 1e6, 10.0f, 1e-5f);
    frustum_case(&c, 1.0, 1e6, 9e5f, 1e-2f);
    frustum_case(&c, 1e-6, 1e6, 1.0f, 1e-3f);
    frustum_case(&c, 1e-6, 1e6, 1e5f, 1e-1f);

    /* 8: ortho with near and far 2e-6 apart. */
    begin_case(c++);
    glMatrixMode(GL_PROJECTION);
    glOrtho(-1, 1, -1, 1, 1.0, 1.000002);
    glMatrixMode(GL_MODELVIEW);
    crossing(1.000001f, 5e-7f, 0.8f);

    /* 9: ortho with near > far (depth reversed). */
    begin_case(c++);
    glMatrixMode(GL_PROJECTION);
    glOrtho(-1, 1, -1, 1, 1.0, -1.0);
    glMatrixMode(GL_MODELVIEW);
    crossing(0.5f, 0.5f, 0.8f);

    /* 10: depth range (0.5, 0.5): every fragment at 0.5, GL_LESS keeps the first. */
    begin_case(c++);
    glDepthRange(0.5, 0.5);
    crossing(0.5f, 0.5f, 0.8f);

    /* 11: depth range (1, 0): reversed. */
    begin_case(c++);
    glDepthRange(1.0, 0.0);
    crossing(0.5f, 0.5f, 0.8f);

    /* 12: the same triangle twice with GL_LEQUAL (second wins) and GL_LESS (first wins). */
    begin_case(c++);
    glDepthFunc(GL_LEQUAL);
    crossing(0.3f, 0.0f, 0.8f);
    begin_case(c++);
    crossing(0.3f, 0.0f, 0.8f);

    /* 14: a plane exactly at the near plane and one exactly at the far plane. */
    begin_case(c++);
    glMatrixMode(GL_PROJECTION);
    glFrustum(-0.5, 0.5, -0.5, 0.5, 0.5, 2.0);
    glMatrixMode(GL_MODELVIEW);
    crossing(0.5f, 0.0f, 0.2f);
    crossing(2.0f, 0.0f, 0.9f);

    /* 15: glFrustum with near = 1e-30 (the projection's z row is nearly singular). */
    begin_case(c++);
    glMatrixMode(GL_PROJECTION);
    glFrustum(-1e-30, 1e-30, -1e-30, 1e-30, 1e-30, 1.0);
    glMatrixMode(GL_MODELVIEW);
    crossing(0.5f, 1e-2f, 0.4f);
}

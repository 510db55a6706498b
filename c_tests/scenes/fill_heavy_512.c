/* fixedgl-scene: size 512x512 budget_gt1_pct 0.02 */
/* Heavy fill-rate timing scene: 300 large overlapping smooth-shaded triangles at LCG positions and depths with GL_LEQUAL depth test, plus 40 full-screen-ish quads behind them, 512x512. */
#define SCENE_WIDTH 512
#define SCENE_HEIGHT 512
#include "../scene.h"

#define NT 300
static float tv[NT][3][3];
static unsigned char tc[NT][3][3];

static void setup(void)
{
    int t, k;
    scene_srand(31337u);
    for (t = 0; t < NT; t++)
        for (k = 0; k < 3; k++) {
            tv[t][k][0] = scene_randf() * 640.0f - 64.0f;
            tv[t][k][1] = scene_randf() * 640.0f - 64.0f;
            tv[t][k][2] = scene_randf() * 1.8f - 0.9f;
            tc[t][k][0] = (unsigned char)(scene_rand_u32() >> 24);
            tc[t][k][1] = (unsigned char)(scene_rand_u32() >> 24);
            tc[t][k][2] = (unsigned char)(scene_rand_u32() >> 24);
        }
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0.0, 512.0, 0.0, 512.0, -1.0, 1.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LEQUAL);
    glShadeModel(GL_SMOOTH);
}

static void draw(void)
{
    int t, k;
    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glBegin(GL_QUADS);
    for (t = 0; t < 40; t++) {
        float z = -0.95f + 0.001f * (float)t;
        scene_color_ub((unsigned int)t);
        glVertex3f(4.0f + (float)t, 4.0f, z); glVertex3f(508.0f, 4.0f + (float)t, z);
        glVertex3f(508.0f - (float)t, 508.0f, z); glVertex3f(4.0f, 508.0f - (float)t, z);
    }
    glEnd();
    glBegin(GL_TRIANGLES);
    for (t = 0; t < NT; t++)
        for (k = 0; k < 3; k++) {
            glColor3ubv(tc[t][k]);
            glVertex3fv(tv[t][k]);
        }
    glEnd();
}

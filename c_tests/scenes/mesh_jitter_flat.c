/* fixedgl-scene: size 256x256 budget_gt1_pct 0.02 */
/* Shared-edge mesh: a 32x32 grid of 8-pixel cells with deterministic LCG vertex jitter, two triangles per cell (alternating diagonals), each triangle flat-shaded in its own colour so that the owner of every edge pixel is visible; the mesh is then drawn again rotated and scaled down. */
#define SCENE_WIDTH 256
#define SCENE_HEIGHT 256
#include "../scene.h"

#define N 32
static float gx[N + 1][N + 1], gy[N + 1][N + 1];

static void setup(void)
{
    int i, j;
    scene_srand(2024u);
    for (j = 0; j <= N; j++)
        for (i = 0; i <= N; i++) {
            float jx = (i == 0 || i == N) ? 0.0f : (scene_randf() - 0.5f) * 6.0f;
            float jy = (j == 0 || j == N) ? 0.0f : (scene_randf() - 0.5f) * 6.0f;
            gx[j][i] = (float)i * 8.0f + jx;
            gy[j][i] = (float)j * 8.0f + jy;
        }
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0.0, SCENE_WIDTH, 0.0, SCENE_HEIGHT, -1.0, 1.0);
    glMatrixMode(GL_MODELVIEW);
    glShadeModel(GL_FLAT);
}

static void mesh(void)
{
    int i, j;
    unsigned int c = 0;
    glBegin(GL_TRIANGLES);
    for (j = 0; j < N; j++)
        for (i = 0; i < N; i++) {
            if ((i + j) & 1) {
                glVertex2f(gx[j][i], gy[j][i]);
                glVertex2f(gx[j][i + 1], gy[j][i + 1]);
                scene_color_ub(c++);
                glVertex2f(gx[j + 1][i + 1], gy[j + 1][i + 1]);
                glVertex2f(gx[j][i], gy[j][i]);
                glVertex2f(gx[j + 1][i + 1], gy[j + 1][i + 1]);
                scene_color_ub(c++);
                glVertex2f(gx[j + 1][i], gy[j + 1][i]);
            } else {
                glVertex2f(gx[j][i], gy[j][i]);
                glVertex2f(gx[j][i + 1], gy[j][i + 1]);
                scene_color_ub(c++);
                glVertex2f(gx[j + 1][i], gy[j + 1][i]);
                glVertex2f(gx[j][i + 1], gy[j][i + 1]);
                glVertex2f(gx[j + 1][i + 1], gy[j + 1][i + 1]);
                scene_color_ub(c++);
                glVertex2f(gx[j + 1][i], gy[j + 1][i]);
            }
        }
    glEnd();
}

static void draw(void)
{
    glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glLoadIdentity();
    mesh();
    glTranslatef(170.3f, 20.7f, 0.0f);
    glRotatef(33.0f, 0.0f, 0.0f, 1.0f);
    glScalef(0.3f, 0.3f, 1.0f);
    mesh();
}

/* fixedgl-scene: size 512x512 budget_gt1_pct 0.02 */
/* Heavy timing scene: a 128x128-cell jittered triangle-strip mesh (32768 smooth-shaded triangles) with per-vertex LCG colours and depths under GL_LESS, drawn twice (second copy rotated, interpenetrating the first). */
#define SCENE_WIDTH 512
#define SCENE_HEIGHT 512
#include "../scene.h"

#define N 128
static float gx[N + 1][N + 1], gy[N + 1][N + 1], gz[N + 1][N + 1];
static unsigned char gc[N + 1][N + 1][3];

static void setup(void)
{
    int i, j;
    scene_srand(777u);
    for (j = 0; j <= N; j++)
        for (i = 0; i <= N; i++) {
            float jx = (i == 0 || i == N) ? 0.0f : (scene_randf() - 0.5f) * 3.0f;
            float jy = (j == 0 || j == N) ? 0.0f : (scene_randf() - 0.5f) * 3.0f;
            gx[j][i] = (float)i * 4.0f + jx;
            gy[j][i] = (float)j * 4.0f + jy;
            gz[j][i] = scene_randf() * 0.5f - 0.25f;
            gc[j][i][0] = (unsigned char)(scene_rand_u32() >> 24);
            gc[j][i][1] = (unsigned char)(i * 2);
            gc[j][i][2] = (unsigned char)(j * 2);
        }
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0.0, SCENE_WIDTH, 0.0, SCENE_HEIGHT, -1.0, 1.0);
    glMatrixMode(GL_MODELVIEW);
    glShadeModel(GL_SMOOTH);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
}

static void mesh(void)
{
    int i, j;
    for (j = 0; j < N; j++) {
        glBegin(GL_TRIANGLE_STRIP);
        for (i = 0; i <= N; i++) {
            glColor3ubv(gc[j + 1][i]);
            glVertex3f(gx[j + 1][i], gy[j + 1][i], gz[j + 1][i]);
            glColor3ubv(gc[j][i]);
            glVertex3f(gx[j][i], gy[j][i], gz[j][i]);
        }
        glEnd();
    }
}

static void draw(void)
{
    glClearColor(0.2f, 0.2f, 0.2f, 1.0f);
    glClearDepth(1.0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glLoadIdentity();
    mesh();
    glTranslatef(256.0f, 256.0f, 0.0f);
    glRotatef(90.0f, 0.0f, 0.0f, 1.0f);
    glTranslatef(-256.0f, -256.0f, 0.0f);
    mesh();
}

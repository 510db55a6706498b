/* fixedgl-scene: size 1024x1024 budget_gt1_pct 0.02 */
/* Fill-bound timing scene: 30 large overlapping lit quads (each covering 55-95% of the window, tilted normals, LCG depths) at 1024x1024 with the GL_LESS depth test, one directional and one positional light with specular. */
#define SCENE_WIDTH 1024
#define SCENE_HEIGHT 1024
#include "../scene.h"
#include "light_common.h"

#define NQ 30
static float qv[NQ][4][3];
static float qn[NQ][4][3];
static float qc[NQ][3];

static void setup(void)
{
    int q, k;
    scene_srand(4242u);
    for (q = 0; q < NQ; q++) {
        float w = 0.55f + 0.4f * scene_randf(), h = 0.55f + 0.4f * scene_randf();
        float cx = (scene_randf() - 0.5f) * (2.0f - 2.0f * w) * 0.9f;
        float cy = (scene_randf() - 0.5f) * (2.0f - 2.0f * h) * 0.9f;
        float z = scene_randf() * 1.6f - 0.8f;
        float xs[4] = {-1.0f, 1.0f, 1.0f, -1.0f}, ys[4] = {-1.0f, -1.0f, 1.0f, 1.0f};
        for (k = 0; k < 4; k++) {
            float nx = 0.35f * xs[k] * scene_randf(), ny = 0.35f * ys[k] * scene_randf();
            float len = sqrtf(nx * nx + ny * ny + 1.0f);
            qv[q][k][0] = cx + xs[k] * w;
            qv[q][k][1] = cy + ys[k] * h;
            qv[q][k][2] = z + 0.1f * (scene_randf() - 0.5f);
            qn[q][k][0] = nx / len;
            qn[q][k][1] = ny / len;
            qn[q][k][2] = 1.0f / len;
        }
        qc[q][0] = 0.2f + 0.8f * scene_randf();
        qc[q][1] = 0.2f + 0.8f * scene_randf();
        qc[q][2] = 0.2f + 0.8f * scene_randf();
    }
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-1.0, 1.0, -1.0, 1.0, -1.0, 1.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
}

static void draw(void)
{
    int q, k;
    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glShadeModel(GL_SMOOTH);
    glLoadIdentity();
    light_reset_all();
    glEnable(GL_LIGHTING);
    glEnable(GL_COLOR_MATERIAL);
    glColorMaterial(GL_FRONT, GL_AMBIENT_AND_DIFFUSE);
    light4(GL_LIGHT0, GL_POSITION, 0.3f, 0.5f, 1.0f, 0.0f);
    light4(GL_LIGHT0, GL_DIFFUSE, 0.7f, 0.7f, 0.7f, 1.0f);
    glEnable(GL_LIGHT0);
    light4(GL_LIGHT1, GL_POSITION, -0.8f, -0.6f, 1.5f, 1.0f);
    light4(GL_LIGHT1, GL_DIFFUSE, 0.4f, 0.35f, 0.3f, 1.0f);
    light4(GL_LIGHT1, GL_SPECULAR, 0.8f, 0.8f, 0.8f, 1.0f);
    glEnable(GL_LIGHT1);
    mat4(GL_FRONT, GL_SPECULAR, 0.6f, 0.6f, 0.6f, 1.0f);
    glMaterialf(GL_FRONT, GL_SHININESS, 24.0f);
    glBegin(GL_QUADS);
    for (q = 0; q < NQ; q++) {
        glColor3fv(qc[q]);
        for (k = 0; k < 4; k++) {
            glNormal3fv(qn[q][k]);
            glVertex3fv(qv[q][k]);
        }
    }
    glEnd();
}

/* fixedgl-scene: size 256x256 budget_gt1_pct 0.02 */
/* Polygon offset: coplanar decals on sloped and perspective quads with positive and negative factors and units (GL_POLYGON_OFFSET_FILL), the classic hidden-line pass (filled with offset, then GL_LINE outlines), and a Z16 context is not used (Z24S8 default). */
#define SCENE_WIDTH 256
#define SCENE_HEIGHT 256
#include "../scene.h"

static void setup(void)
{
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LEQUAL);
}

static void slab(float tilt)
{
    glBegin(GL_QUADS);
    glVertex3f(-1.0f, -1.0f, -tilt); glVertex3f(1.0f, -1.0f, tilt);
    glVertex3f(1.0f, 1.0f, tilt * 0.5f); glVertex3f(-1.0f, 1.0f, -tilt * 0.3f);
    glEnd();
}

static void draw(void)
{
    static const float settings[8][2] = {{0.0f, 0.0f}, {1.0f, 1.0f}, {-1.0f, -1.0f}, {0.0f, -4.0f},
                                         {-2.0f, 0.0f}, {2.5f, 3.0f}, {-0.5f, -20.0f}, {1.0f, 0.0f}};
    int p, i;
    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    for (p = 0; p < 8; p++) {
        glViewport((p % 4) * 64, (p / 4) * 64, 64, 64);
        glMatrixMode(GL_PROJECTION);
        glLoadIdentity();
        glFrustum(-0.6, 0.6, -0.6, 0.6, 1.0, 8.0);
        glMatrixMode(GL_MODELVIEW);
        glLoadIdentity();
        glTranslatef(0.0f, 0.0f, -3.0f);
        glRotatef(10.0f * (float)p, 1.0f, 0.4f, 0.0f);
        glColor3f(0.3f, 0.3f, 0.8f);
        slab(0.6f);
        glEnable(GL_POLYGON_OFFSET_FILL);
        glPolygonOffset(settings[p][0], settings[p][1]);
        glBegin(GL_TRIANGLES);
        glColor3f(1.0f, 0.8f, 0.1f);
        glVertex3f(-0.8f, -0.8f, -0.48f); glVertex3f(0.8f, -0.8f, 0.48f); glVertex3f(0.0f, 0.5f, 0.0f);
        glEnd();
        glDisable(GL_POLYGON_OFFSET_FILL);
    }
    /* hidden-line: a strip of waves, filled black with offset, then outlines */
    glViewport(0, 128, 256, 128);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-1.0, 1.0, -0.5, 0.5, 1.0, 10.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glTranslatef(0.0f, -0.3f, -3.0f);
    glRotatef(35.0f, 1.0f, 0.0f, 0.0f);
    for (p = 0; p < 2; p++) {
        if (p == 0) {
            glEnable(GL_POLYGON_OFFSET_FILL);
            glPolygonOffset(1.0f, 1.0f);
            glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
            glColor3f(0.1f, 0.1f, 0.15f);
        } else {
            glDisable(GL_POLYGON_OFFSET_FILL);
            glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
            glColor3f(0.9f, 0.9f, 0.9f);
        }
        for (i = 0; i < 8; i++) {
            int j;
            glBegin(GL_QUAD_STRIP);
            for (j = 0; j <= 12; j++) {
                float x = -2.0f + (float)j / 3.0f;
                float z0 = -1.5f + (float)i * 0.375f, z1 = z0 + 0.375f;
                glVertex3f(x, 0.3f * __builtin_sinf(x * 2.0f + z0 * 3.0f), z0);
                glVertex3f(x, 0.3f * __builtin_sinf(x * 2.0f + z1 * 3.0f), z1);
            }
            glEnd();
        }
    }
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
    glViewport(0, 0, SCENE_WIDTH, SCENE_HEIGHT);
}

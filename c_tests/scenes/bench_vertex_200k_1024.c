/* fixedgl-scene: size 1024x1024 budget_gt1_pct 0.02 */
/* Vertex-bound timing scene: four finely tessellated lit spheres (224x112 each, 200,704 triangles in all, half of them back-facing and culled) at 1024x1024 with the depth test, a directional and a positional light, specular with shininess 40. */
#define SCENE_WIDTH 1024
#define SCENE_HEIGHT 1024
#include "../scene.h"
#include "light_common.h"

static void setup(void)
{
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-2.2, 2.2, -2.2, 2.2, -4.0, 4.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glEnable(GL_DEPTH_TEST);
}

static void draw(void)
{
    static const float centers[4][2] = {{-1.05f, -1.05f}, {1.05f, -1.05f}, {-1.05f, 1.05f}, {1.05f, 1.05f}};
    int s;
    glClearColor(0.05f, 0.05f, 0.08f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glShadeModel(GL_SMOOTH);
    glEnable(GL_CULL_FACE);
    glCullFace(GL_BACK);
    glLoadIdentity();
    light_reset_all();
    glEnable(GL_LIGHTING);
    light4(GL_LIGHT0, GL_POSITION, -0.5f, 0.6f, 1.0f, 0.0f);
    light4(GL_LIGHT0, GL_DIFFUSE, 0.75f, 0.75f, 0.7f, 1.0f);
    glEnable(GL_LIGHT0);
    light4(GL_LIGHT1, GL_POSITION, 2.0f, -1.0f, 2.0f, 1.0f);
    light4(GL_LIGHT1, GL_DIFFUSE, 0.5f, 0.3f, 0.15f, 1.0f);
    light4(GL_LIGHT1, GL_SPECULAR, 0.9f, 0.8f, 0.6f, 1.0f);
    glEnable(GL_LIGHT1);
    mat4(GL_FRONT, GL_SPECULAR, 0.7f, 0.7f, 0.7f, 1.0f);
    glMaterialf(GL_FRONT, GL_SHININESS, 40.0f);
    for (s = 0; s < 4; s++) {
        mat4(GL_FRONT, GL_AMBIENT, 0.2f + 0.15f * (float)s, 0.4f, 0.6f - 0.1f * (float)s, 1.0f);
        mat4(GL_FRONT, GL_DIFFUSE, 0.2f + 0.15f * (float)s, 0.4f, 0.6f - 0.1f * (float)s, 1.0f);
        glPushMatrix();
        glTranslatef(centers[s][0], centers[s][1], 0.0f);
        glRotatef(20.0f + 10.0f * (float)s, 1.0f, 0.0f, 0.0f);
        glRotatef(-25.0f * (float)s, 0.0f, 1.0f, 0.0f);
        light_sphere(1.0f, 224, 112);
        glPopMatrix();
    }
}

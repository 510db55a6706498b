/* fixedgl-scene: size 256x256 budget_gt1_pct 0.02 */
/* A lit, fogged and blended combination: a lit sphere-like mesh with separate specular under EXP2 fog, translucent lit quads blended over it with SRC_ALPHA / ONE_MINUS_SRC_ALPHA and depth writes off, alpha-tested foliage quads, under perspective. */
#define SCENE_WIDTH 256
#define SCENE_HEIGHT 256
#include "../scene.h"

static void setup(void)
{
    static const GLfloat light_pos[4] = {2.0f, 3.0f, 4.0f, 1.0f};
    static const GLfloat white[4] = {1.0f, 1.0f, 1.0f, 1.0f};
    static const GLfloat fog_color[4] = {0.5f, 0.55f, 0.6f, 1.0f};
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glLightfv(GL_LIGHT0, GL_POSITION, light_pos);
    glLightfv(GL_LIGHT0, GL_SPECULAR, white);
    glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SEPARATE_SPECULAR_COLOR);
    glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, white);
    glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 30.0f);
    glEnable(GL_COLOR_MATERIAL);
    glColorMaterial(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE);
    glEnable(GL_FOG);
    glFogi(GL_FOG_MODE, GL_EXP2);
    glFogf(GL_FOG_DENSITY, 0.18f);
    glFogfv(GL_FOG_COLOR, fog_color);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-0.8, 0.8, -0.8, 0.8, 1.0, 20.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
}

static void sphere(float cx, float cy, float cz, float r)
{
    int i, j;
    for (i = 0; i < 12; i++) {
        float t0 = 3.14159265f * (float)i / 12.0f, t1 = 3.14159265f * (float)(i + 1) / 12.0f;
        glBegin(GL_QUAD_STRIP);
        for (j = 0; j <= 24; j++) {
            float ph = 6.2831853f * (float)j / 24.0f;
            float x0 = __builtin_sinf(t0) * __builtin_cosf(ph), y0 = __builtin_cosf(t0), z0 = __builtin_sinf(t0) * __builtin_sinf(ph);
            float x1 = __builtin_sinf(t1) * __builtin_cosf(ph), y1 = __builtin_cosf(t1), z1 = __builtin_sinf(t1) * __builtin_sinf(ph);
            glNormal3f(x0, y0, z0); glVertex3f(cx + r * x0, cy + r * y0, cz + r * z0);
            glNormal3f(x1, y1, z1); glVertex3f(cx + r * x1, cy + r * y1, cz + r * z1);
        }
        glEnd();
    }
}

static void draw(void)
{
    int k;
    glClearColor(0.5f, 0.55f, 0.6f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glColor4f(0.8f, 0.3f, 0.2f, 1.0f);
    sphere(-0.8f, 0.0f, -4.0f, 0.9f);
    glColor4f(0.2f, 0.6f, 0.9f, 1.0f);
    sphere(1.2f, -0.3f, -9.0f, 1.4f);
    /* alpha-tested "foliage" */
    glEnable(GL_ALPHA_TEST);
    glAlphaFunc(GL_GREATER, 0.5f);
    glNormal3f(0.0f, 0.0f, 1.0f);
    glBegin(GL_TRIANGLES);
    for (k = 0; k < 6; k++) {
        glColor4f(0.2f, 0.8f, 0.2f, 0.2f + 0.15f * (float)k);
        glVertex3f(-2.5f + 0.8f * (float)k, -1.5f, -3.0f - (float)k);
        glColor4f(0.3f, 0.9f, 0.3f, 1.0f - 0.1f * (float)k);
        glVertex3f(-1.9f + 0.8f * (float)k, -1.5f, -3.0f - (float)k);
        glColor4f(0.1f, 0.6f, 0.1f, 0.4f);
        glVertex3f(-2.2f + 0.8f * (float)k, -0.3f, -3.0f - (float)k);
    }
    glEnd();
    glDisable(GL_ALPHA_TEST);
    /* translucent panes */
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    glDepthMask(GL_FALSE);
    glBegin(GL_QUADS);
    glColor4f(1.0f, 1.0f, 0.4f, 0.35f);
    glVertex3f(-2.0f, -1.0f, -3.0f); glVertex3f(0.5f, -1.0f, -5.0f);
    glVertex3f(0.5f, 1.5f, -5.0f); glVertex3f(-2.0f, 1.5f, -3.0f);
    glColor4f(0.6f, 0.2f, 1.0f, 0.6f);
    glVertex3f(-0.5f, -1.8f, -6.0f); glVertex3f(2.5f, -1.8f, -7.0f);
    glVertex3f(2.5f, 0.8f, -7.0f); glVertex3f(-0.5f, 0.8f, -6.0f);
    glEnd();
    glDepthMask(GL_TRUE);
    glDisable(GL_BLEND);
}

/* A lit torus and a flat-shaded ring, built with `pkg-config --cflags --libs osmesa` (against
 * fixedgl's installed prefix, and against Mesa's), driven by ../scene.h (PAM output). */
#define SCENE_WIDTH 256
#define SCENE_HEIGHT 256
#include "../scene.h"
#include <math.h>

/* A torus of tube radius r around a circle of radius R, as quad strips with unit normals. */
static void torus(float R, float r, int rings, int sides)
{
    const float pi = 3.14159265f;
    int i, j;
    for (i = 0; i < rings; i++) {
        glBegin(GL_QUAD_STRIP);
        for (j = 0; j <= sides; j++) {
            int k;
            for (k = 1; k >= 0; k--) {
                float u = 2.0f * pi * (float)(i + k) / (float)rings;
                float v = 2.0f * pi * (float)j / (float)sides;
                float nx = cosf(v) * cosf(u), ny = cosf(v) * sinf(u), nz = sinf(v);
                glNormal3f(nx, ny, nz);
                glVertex3f((R + r * cosf(v)) * cosf(u), (R + r * cosf(v)) * sinf(u), r * sinf(v));
            }
        }
        glEnd();
    }
}

static void setup(void)
{
    static const GLfloat light0[] = {2.0f, 3.0f, 4.0f, 0.0f};
    static const GLfloat light1[] = {-3.0f, -1.0f, 2.0f, 1.0f};
    static const GLfloat warm[] = {1.0f, 0.8f, 0.6f, 1.0f};
    static const GLfloat cool[] = {0.3f, 0.4f, 0.9f, 1.0f};
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-1.0, 1.0, -1.0, 1.0, 2.0, 20.0);
    glMatrixMode(GL_MODELVIEW);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_LIGHT1);
    glLightfv(GL_LIGHT0, GL_POSITION, light0);
    glLightfv(GL_LIGHT0, GL_DIFFUSE, warm);
    glLightfv(GL_LIGHT0, GL_SPECULAR, warm);
    glLightfv(GL_LIGHT1, GL_POSITION, light1);
    glLightfv(GL_LIGHT1, GL_DIFFUSE, cool);
    glLightf(GL_LIGHT1, GL_LINEAR_ATTENUATION, 0.1f);
}

static void draw(void)
{
    static const GLfloat gold[] = {0.8f, 0.6f, 0.2f, 1.0f};
    static const GLfloat white[] = {1.0f, 1.0f, 1.0f, 1.0f};
    static const GLfloat teal[] = {0.1f, 0.7f, 0.6f, 1.0f};
    glClearColor(0.05f, 0.05f, 0.1f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glLoadIdentity();
    glTranslatef(0.0f, 0.0f, -6.0f);
    glRotatef(-55.0f, 1.0f, 0.0f, 0.0f);
    glRotatef(20.0f, 0.0f, 0.0f, 1.0f);

    glShadeModel(GL_SMOOTH);
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, gold);
    glMaterialfv(GL_FRONT, GL_SPECULAR, white);
    glMaterialf(GL_FRONT, GL_SHININESS, 40.0f);
    torus(1.2f, 0.45f, 48, 24);

    glShadeModel(GL_FLAT);
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, teal);
    glMaterialf(GL_FRONT, GL_SHININESS, 5.0f);
    glPushMatrix();
    glRotatef(90.0f, 1.0f, 0.0f, 0.0f);
    torus(2.1f, 0.15f, 32, 8);
    glPopMatrix();
}

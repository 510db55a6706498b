/* GLU quadrics (gluSphere, gluCylinder, gluDisk, gluPartialDisk) under gluPerspective and
 * gluLookAt, lit, smooth and flat, filled and wireframe: built against Mesa's libOSMesa and
 * the system libGLU, and run on fixedgl through LD_PRELOAD. Driven by ../scene.h. */
#define SCENE_WIDTH 256
#define SCENE_HEIGHT 256
#include "../scene.h"
#include <GL/glu.h>

static GLUquadric *quadric;

static void material(float r, float g, float b, float shininess)
{
    const GLfloat color[] = {r, g, b, 1.0f};
    const GLfloat specular[] = {0.6f, 0.6f, 0.6f, 1.0f};
    glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE, color);
    glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, specular);
    glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, shininess);
}

static void setup(void)
{
    static const GLfloat light[] = {3.0f, 5.0f, 4.0f, 1.0f};
    static const GLfloat ambient[] = {0.15f, 0.15f, 0.15f, 1.0f};
    quadric = gluNewQuadric();
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(45.0, 1.0, 1.0, 30.0);
    glMatrixMode(GL_MODELVIEW);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_NORMALIZE);
    glLightfv(GL_LIGHT0, GL_POSITION, light);
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, ambient);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
}

static void draw(void)
{
    glClearColor(0.2f, 0.2f, 0.25f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glLoadIdentity();
    gluLookAt(0.0, 3.0, 9.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0);

    gluQuadricDrawStyle(quadric, GLU_FILL);
    gluQuadricNormals(quadric, GLU_SMOOTH);
    glShadeModel(GL_SMOOTH);
    material(0.8f, 0.2f, 0.2f, 30.0f);
    glPushMatrix();
    glTranslatef(-1.8f, 0.8f, 0.0f);
    gluSphere(quadric, 1.0, 32, 16);
    glPopMatrix();

    material(0.2f, 0.7f, 0.3f, 10.0f);
    glPushMatrix();
    glTranslatef(1.8f, -0.2f, 0.0f);
    glRotatef(-90.0f, 1.0f, 0.0f, 0.0f);
    gluCylinder(quadric, 0.8, 0.3, 2.0, 24, 4);
    glTranslatef(0.0f, 0.0f, 2.0f);
    gluDisk(quadric, 0.0, 0.3, 24, 2);
    glPopMatrix();

    gluQuadricNormals(quadric, GLU_FLAT);
    glShadeModel(GL_FLAT);
    material(0.3f, 0.4f, 0.9f, 50.0f);
    glPushMatrix();
    glTranslatef(0.0f, -1.5f, 1.5f);
    gluSphere(quadric, 0.7, 12, 8);
    glPopMatrix();

    material(0.9f, 0.8f, 0.2f, 20.0f);
    glPushMatrix();
    glTranslatef(0.0f, -2.0f, -1.0f);
    glRotatef(-80.0f, 1.0f, 0.0f, 0.0f);
    gluPartialDisk(quadric, 0.5, 1.6, 32, 3, 30.0, 240.0);
    glPopMatrix();

    glDisable(GL_LIGHTING);
    gluQuadricDrawStyle(quadric, GLU_LINE);
    glColor3f(0.9f, 0.9f, 0.9f);
    glPushMatrix();
    glTranslatef(0.0f, 2.2f, -2.0f);
    gluSphere(quadric, 0.8, 12, 6);
    glPopMatrix();
    glEnable(GL_LIGHTING);
}

/* fixedgl-scene: size 256x256 budget_gt1_pct 0.02 */
/* Three gears in the style of glxgears: each compiled once into a display list (flat-shaded quads and quad strips, glMaterial in the list, normals per face), lit by one positional light, then drawn rotated with glCallList under push/pop matrices. */
#define SCENE_WIDTH 256
#define SCENE_HEIGHT 256
#include "../scene.h"
#include <math.h>

static GLuint gears[3];

/* A gear: inner radius r0, outer r1, width w, `teeth` teeth of depth d. */
static void gear(float r0, float r1, float w, int teeth, float d)
{
    const float pi = 3.14159265f;
    float ra = r1 - d / 2.0f, rb = r1 + d / 2.0f, da = 2.0f * pi / (float)teeth / 4.0f;
    int i;
    glShadeModel(GL_FLAT);
    glNormal3f(0.0f, 0.0f, 1.0f);
    /* front face */
    glBegin(GL_QUAD_STRIP);
    for (i = 0; i <= teeth; i++) {
        float a = (float)i * 2.0f * pi / (float)teeth;
        glVertex3f(r0 * cosf(a), r0 * sinf(a), w * 0.5f);
        glVertex3f(ra * cosf(a), ra * sinf(a), w * 0.5f);
        if (i < teeth) {
            glVertex3f(r0 * cosf(a), r0 * sinf(a), w * 0.5f);
            glVertex3f(ra * cosf(a + 3 * da), ra * sinf(a + 3 * da), w * 0.5f);
        }
    }
    glEnd();
    /* front sides of teeth */
    glBegin(GL_QUADS);
    for (i = 0; i < teeth; i++) {
        float a = (float)i * 2.0f * pi / (float)teeth;
        glVertex3f(ra * cosf(a), ra * sinf(a), w * 0.5f);
        glVertex3f(rb * cosf(a + da), rb * sinf(a + da), w * 0.5f);
        glVertex3f(rb * cosf(a + 2 * da), rb * sinf(a + 2 * da), w * 0.5f);
        glVertex3f(ra * cosf(a + 3 * da), ra * sinf(a + 3 * da), w * 0.5f);
    }
    glEnd();
    glNormal3f(0.0f, 0.0f, -1.0f);
    /* back face */
    glBegin(GL_QUAD_STRIP);
    for (i = 0; i <= teeth; i++) {
        float a = (float)i * 2.0f * pi / (float)teeth;
        glVertex3f(ra * cosf(a), ra * sinf(a), -w * 0.5f);
        glVertex3f(r0 * cosf(a), r0 * sinf(a), -w * 0.5f);
        if (i < teeth) {
            glVertex3f(ra * cosf(a + 3 * da), ra * sinf(a + 3 * da), -w * 0.5f);
            glVertex3f(r0 * cosf(a), r0 * sinf(a), -w * 0.5f);
        }
    }
    glEnd();
    /* back sides of teeth */
    glBegin(GL_QUADS);
    for (i = 0; i < teeth; i++) {
        float a = (float)i * 2.0f * pi / (float)teeth;
        glVertex3f(ra * cosf(a + 3 * da), ra * sinf(a + 3 * da), -w * 0.5f);
        glVertex3f(rb * cosf(a + 2 * da), rb * sinf(a + 2 * da), -w * 0.5f);
        glVertex3f(rb * cosf(a + da), rb * sinf(a + da), -w * 0.5f);
        glVertex3f(ra * cosf(a), ra * sinf(a), -w * 0.5f);
    }
    glEnd();
    /* outward faces of teeth */
    glBegin(GL_QUAD_STRIP);
    for (i = 0; i < teeth; i++) {
        float a = (float)i * 2.0f * pi / (float)teeth, u, v, len;
        glVertex3f(ra * cosf(a), ra * sinf(a), w * 0.5f);
        glVertex3f(ra * cosf(a), ra * sinf(a), -w * 0.5f);
        u = rb * cosf(a + da) - ra * cosf(a);
        v = rb * sinf(a + da) - ra * sinf(a);
        len = sqrtf(u * u + v * v);
        glNormal3f(v / len, -u / len, 0.0f);
        glVertex3f(rb * cosf(a + da), rb * sinf(a + da), w * 0.5f);
        glVertex3f(rb * cosf(a + da), rb * sinf(a + da), -w * 0.5f);
        glNormal3f(cosf(a), sinf(a), 0.0f);
        glVertex3f(rb * cosf(a + 2 * da), rb * sinf(a + 2 * da), w * 0.5f);
        glVertex3f(rb * cosf(a + 2 * da), rb * sinf(a + 2 * da), -w * 0.5f);
        u = ra * cosf(a + 3 * da) - rb * cosf(a + 2 * da);
        v = ra * sinf(a + 3 * da) - rb * sinf(a + 2 * da);
        glNormal3f(v, -u, 0.0f);
        glVertex3f(ra * cosf(a + 3 * da), ra * sinf(a + 3 * da), w * 0.5f);
        glVertex3f(ra * cosf(a + 3 * da), ra * sinf(a + 3 * da), -w * 0.5f);
        glNormal3f(cosf(a), sinf(a), 0.0f);
    }
    glVertex3f(ra, 0.0f, w * 0.5f);
    glVertex3f(ra, 0.0f, -w * 0.5f);
    glEnd();
    /* inside cylinder, smooth */
    glShadeModel(GL_SMOOTH);
    glBegin(GL_QUAD_STRIP);
    for (i = 0; i <= teeth; i++) {
        float a = (float)i * 2.0f * pi / (float)teeth;
        glNormal3f(-cosf(a), -sinf(a), 0.0f);
        glVertex3f(r0 * cosf(a), r0 * sinf(a), -w * 0.5f);
        glVertex3f(r0 * cosf(a), r0 * sinf(a), w * 0.5f);
    }
    glEnd();
}

static void setup(void)
{
    static const GLfloat pos[4] = { 5.0f, 5.0f, 10.0f, 0.0f };
    static const GLfloat red[4] = { 0.8f, 0.1f, 0.0f, 1.0f };
    static const GLfloat green[4] = { 0.0f, 0.8f, 0.2f, 1.0f };
    static const GLfloat blue[4] = { 0.2f, 0.2f, 1.0f, 1.0f };
    glLightfv(GL_LIGHT0, GL_POSITION, pos);
    glEnable(GL_CULL_FACE);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_DEPTH_TEST);
    gears[0] = glGenLists(3);
    gears[1] = gears[0] + 1;
    gears[2] = gears[0] + 2;
    glNewList(gears[0], GL_COMPILE);
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, red);
    gear(1.0f, 4.0f, 1.0f, 20, 0.7f);
    glEndList();
    glNewList(gears[1], GL_COMPILE);
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, green);
    gear(0.5f, 2.0f, 2.0f, 10, 0.7f);
    glEndList();
    glNewList(gears[2], GL_COMPILE);
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, blue);
    gear(1.3f, 2.0f, 0.5f, 10, 0.7f);
    glEndList();
    glEnable(GL_NORMALIZE);
    glViewport(0, 0, SCENE_WIDTH, SCENE_HEIGHT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-1.0, 1.0, -1.0, 1.0, 5.0, 60.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glTranslatef(0.0f, 0.0f, -40.0f);
}

static void draw(void)
{
    const float angle = 27.0f;
    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glPushMatrix();
    glRotatef(20.0f, 1.0f, 0.0f, 0.0f);
    glRotatef(30.0f, 0.0f, 1.0f, 0.0f);
    glRotatef(0.0f, 0.0f, 0.0f, 1.0f);
    glPushMatrix();
    glTranslatef(-3.0f, -2.0f, 0.0f);
    glRotatef(angle, 0.0f, 0.0f, 1.0f);
    glCallList(gears[0]);
    glPopMatrix();
    glPushMatrix();
    glTranslatef(3.1f, -2.0f, 0.0f);
    glRotatef(-2.0f * angle - 9.0f, 0.0f, 0.0f, 1.0f);
    glCallList(gears[1]);
    glPopMatrix();
    glPushMatrix();
    glTranslatef(-3.1f, 4.2f, 0.0f);
    glRotatef(-2.0f * angle - 25.0f, 0.0f, 0.0f, 1.0f);
    glCallList(gears[2]);
    glPopMatrix();
    glPopMatrix();
}

/* fixedgl-scene: size 192x64 budget_gt1_pct 0.02 */
/* Mesa's vertex-format alpha quirk: after glColor4, glColor3, glColor4 (no flush between), glColor3f/3fv keeps the previous alpha until Mesa flushes its buffered vertices; one 8x8 quad per colour call, with the calls that do and do not flush (and the queries and 3-component forms that differ) in between, and the texture-coordinate, secondary-colour, fog-coordinate, edge-flag and index calls that reset the vertex format as they join it; alpha is part of the compared image. */
#define GL_GLEXT_PROTOTYPES
#define SCENE_WIDTH 192
#define SCENE_HEIGHT 64
#include "../scene.h"

static int cell_index;
static GLuint list;
static void cell(void)
{
    float x = (float)(cell_index % 24) * 8.0f, y = (float)(cell_index / 24) * 8.0f;
    cell_index++;
    glBegin(GL_QUADS);
    glVertex2f(x + 1.0f, y + 1.0f); glVertex2f(x + 7.0f, y + 1.0f);
    glVertex2f(x + 7.0f, y + 7.0f); glVertex2f(x + 1.0f, y + 7.0f);
    glEnd();
}

/* A primitive that draws nothing (degenerate), to fill Mesa's vertex buffer. */
static void hidden(GLenum mode, int n)
{
    int i;
    glBegin(mode);
    for (i = 0; i < n; i++)
        glVertex2f(-4.0f, -4.0f);
    glEnd();
}

/* Flushed start, then 3, 4, 3, 4 components with a (hidden) quad after each: leaves Mesa's
 * colour slot 4 wide with 3 "active" components and vertices buffered. */
static void quirk(float a)
{
    glFinish();
    glColor3f(0.9f, 0.3f, 0.2f); hidden(GL_QUADS, 4);
    glColor4f(0.2f, 0.8f, 0.4f, a); hidden(GL_QUADS, 4);
    glColor3f(0.4f, 0.4f, 0.9f); hidden(GL_QUADS, 4);
    glColor4f(0.7f, 0.6f, 0.1f, a); hidden(GL_QUADS, 4);
}

/* Then glColor3f: keeps alpha `a` unless the call before flushed. */
static void probe(void)
{
    glColor3f(0.3f, 0.9f, 0.7f); cell();
}

/* Nothing buffered since the flush, but colours set since: only some calls still flush. */
static void pending(void)
{
    quirk(0.2f);
    glFinish();
    glColor4f(1.0f, 1.0f, 1.0f, 0.2f);
    glColor3f(1.0f, 1.0f, 1.0f);
    glColor4f(0.5f, 0.5f, 1.0f, 0.5f);
}

static void setup(void)
{
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0.0, 192.0, 0.0, 64.0, -1.0, 1.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glShadeModel(GL_FLAT);
    glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
    list = glGenLists(1);
}

/* The colour slot left 4 wide with 3 active components, and `n` vertices buffered. */
static void quirk_buffered(int n)
{
    glFinish();
    glColor3f(0.9f, 0.3f, 0.2f); hidden(GL_QUADS, 4);
    glColor4f(0.2f, 0.8f, 0.4f, 0.2f);
    glColor3f(0.4f, 0.4f, 0.9f);
    glColor4f(0.7f, 0.6f, 0.1f, 0.2f); hidden(GL_QUADS, n);
}

static void draw(void)
{
    static const GLfloat fv[4] = {0.3f, 0.6f, 0.9f, 0.45f};
    static const GLubyte ubv[3] = {10, 200, 90};
    static const GLdouble dv[3] = {0.6, 0.1, 0.8};
    GLfloat f[16];
    GLint iv[4];
    GLubyte px[4];
    int i;

    glClear(GL_COLOR_BUFFER_BIT);
    cell_index = 0;

    /* The sequence of color_types.c, flat then smooth. */
    for (i = 0; i < 2; i++) {
        glShadeModel(i ? GL_SMOOTH : GL_FLAT);
        glColor3f(0.25f, 0.5f, 0.75f); cell();
        glColor4f(1.5f, -0.5f, 0.999f, 0.2f); cell();
        glColor3fv(fv); cell();
        glColor4fv(fv); cell();
        glColor4f(1.0f, 1.0f, 1.0f, 0.2f); cell();
        glColor3fv(fv); cell();
        glColor4f(1.0f, 1.0f, 1.0f, 0.2f); cell();
        glColor3f(0.3f, 0.6f, 0.9f); cell();
        glColor3f(0.25f, 0.5f, 0.75f); cell();
        glFinish();
        glColor3f(0.25f, 0.5f, 0.75f); cell();
    }
    glShadeModel(GL_FLAT);

    /* Calls that flush (alpha back to 1 in the probe) and calls that do not. */
    quirk(0.2f); probe();
    quirk(0.2f); glFlush(); probe();
    quirk(0.2f); glShadeModel(GL_FLAT); probe();                 /* unchanged: no flush */
    quirk(0.2f); glShadeModel(GL_SMOOTH); probe(); glShadeModel(GL_FLAT);
    quirk(0.2f); glEnable(GL_DITHER); probe();                    /* unchanged */
    quirk(0.2f); glDisable(GL_DITHER); probe(); glEnable(GL_DITHER);
    quirk(0.2f); glEnable(0x1234); glGetError(); probe();         /* error: no flush */
    quirk(0.2f); glLoadIdentity(); probe();
    quirk(0.2f); glTranslatef(0.0f, 0.0f, 0.0f); probe();
    quirk(0.2f); glScalef(1.0f, 1.0f, 1.0f); probe();
    quirk(0.2f); glRotatef(0.0f, 0.0f, 0.0f, 1.0f); probe();
    quirk(0.2f); glGetFloatv(GL_MODELVIEW_MATRIX, f); glLoadMatrixf(f); probe(); /* same */
    quirk(0.2f); glMultMatrixf(f); probe();                       /* identity: skipped */
    quirk(0.2f); glMatrixMode(GL_PROJECTION); glMatrixMode(GL_MODELVIEW); probe();
    quirk(0.2f); glPushMatrix(); glPopMatrix(); probe();          /* same matrix */
    glPushMatrix(); glTranslatef(0.0f, 0.0f, 0.5f);
    quirk(0.2f); glPopMatrix(); probe();                          /* matrix changes */
    quirk(0.2f); glGetFloatv(GL_CURRENT_COLOR, f); probe();
    quirk(0.2f); glGetIntegerv(GL_VIEWPORT, iv); glIsEnabled(GL_BLEND); glGetError(); probe();
    quirk(0.2f); glClear(GL_DEPTH_BUFFER_BIT); probe();
    quirk(0.2f); glClearColor(0.0f, 0.0f, 0.0f, 1.0f); glClearDepth(0.5); probe();
    glClearColor(0.0f, 0.0f, 0.0f, 0.0f); glClearDepth(1.0);
    quirk(0.2f); glViewport(0, 0, 192, 64); glScissor(0, 0, 192, 64); probe(); /* same */
    quirk(0.2f); glViewport(0, 0, 192, 65); glViewport(0, 0, 192, 64); probe();
    quirk(0.2f); glScissor(1, 0, 192, 64); probe(); glScissor(0, 0, 192, 64);
    quirk(0.2f); glDepthFunc(GL_LESS); glDepthMask(GL_TRUE); glColorMask(1, 1, 1, 1); probe();
    quirk(0.2f); glDepthFunc(GL_ALWAYS); probe(); glDepthFunc(GL_LESS);
    quirk(0.2f); glDepthMask(GL_FALSE); probe(); glDepthMask(GL_TRUE);
    quirk(0.2f); glDepthRange(0.0, 0.5); probe(); glDepthRange(0.0, 1.0);
    quirk(0.2f); glPointSize(2.0f); probe(); glPointSize(1.0f);
    quirk(0.2f); glLineWidth(2.0f); probe(); glLineWidth(1.0f);
    quirk(0.2f); glPolygonMode(GL_BACK, GL_LINE); probe(); glPolygonMode(GL_BACK, GL_FILL);
    quirk(0.2f); glCullFace(GL_FRONT); probe(); glCullFace(GL_BACK);
    quirk(0.2f); glFrontFace(GL_CW); probe(); glFrontFace(GL_CCW);
    quirk(0.2f); glHint(GL_FOG_HINT, GL_NICEST); probe(); glHint(GL_FOG_HINT, GL_DONT_CARE);
    quirk(0.2f); glPixelStorei(GL_PACK_ALIGNMENT, 1); probe(); glPixelStorei(GL_PACK_ALIGNMENT, 4);
    quirk(0.2f); glStencilMask(1u); probe(); glStencilMask(~0u);
    quirk(0.2f); glReadPixels(0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px); probe();
    quirk(0.2f); glBegin(GL_POINTS); glEnd(); probe();
    quirk(0.2f); glRectf(185.0f, 57.0f, 191.0f, 63.0f); probe();  /* a glBegin/glEnd */

    /* Nothing buffered: glFinish does not reset, a colour query arms the next flush, and
     * glBegin with colours but no vertex yet resets by itself. */
    pending(); glFinish(); probe();
    pending(); glGetFloatv(GL_CURRENT_COLOR, f); glFinish(); probe();
    pending(); glGetFloatv(GL_CURRENT_COLOR, f); glShadeModel(GL_FLAT); probe();
    pending(); glGetFloatv(GL_CURRENT_COLOR, f); glShadeModel(GL_SMOOTH); probe();
    glShadeModel(GL_FLAT);
    pending(); glBegin(GL_POINTS); glEnd(); probe();

    /* The 3-component forms other than 3f/3fv write alpha 1. */
    quirk(0.2f); glColor3ub(255, 128, 1); cell(); probe();
    quirk(0.2f); glColor3ubv(ubv); cell();
    quirk(0.2f); glColor3d(0.1, 0.9, 0.5); cell();
    quirk(0.2f); glColor3dv(dv); cell();
    quirk(0.2f); glColor3s(32767, 8000, 20000); cell();
    quirk(0.2f); glColor3i(0x7fffffff, 0x20000000, 0); cell();
    quirk(0.2f); glColor3us(65535, 0, 30000); cell();
    quirk(0.2f); glColor3ui(0u, 0xffffffffu, 0x80000000u); cell();
    quirk(0.2f); glColor3b(127, 20, 60); cell();
    quirk(0.2f); glColor3fv(fv); cell();
    quirk(0.7f); glColor4ub(10, 20, 30, 100); cell(); probe();

    /* Adding the normal to the format: after more than 8 buffered vertices Mesa resets. */
    glFinish();
    glColor3f(1.0f, 1.0f, 1.0f); cell();
    glColor4f(1.0f, 0.5f, 0.5f, 0.2f); cell();
    glColor3f(1.0f, 1.0f, 1.0f); glColor4f(0.5f, 1.0f, 0.5f, 0.2f); cell();
    glNormal3f(0.0f, 0.0f, 1.0f); probe();                        /* 8 buffered */
    quirk(0.2f); glNormal3f(0.0f, 0.0f, 1.0f); probe();           /* 12 buffered */
    quirk(0.2f); cell(); glNormal3f(0.0f, 0.0f, 1.0f); cell(); glNormal3f(0.0f, 0.0f, 1.0f);
    probe();
    /* ... and adding the colour itself after many position-only vertices. */
    glFinish();
    glColor3f(1.0f, 1.0f, 1.0f); cell(); cell(); cell();
    glColor4f(0.2f, 0.4f, 1.0f, 0.3f); glColor3f(1.0f, 1.0f, 1.0f);
    glColor4f(0.2f, 0.4f, 1.0f, 0.3f); cell(); probe();
    /* Mesa draws its buffer at 64 unmerged primitives, which restarts the vertex count. */
    quirk(0.2f);
    for (i = 0; i < 63; i++)
        hidden(GL_TRIANGLE_STRIP, 4);
    cell(); cell(); glNormal3f(0.0f, 0.0f, 1.0f); probe();
    quirk(0.2f);
    for (i = 0; i < 40; i++)
        hidden(GL_QUADS, 4);                                      /* merged: one primitive */
    glNormal3f(0.0f, 0.0f, 1.0f); probe();

    /* Inside glBegin/glEnd: same rule (flat: the last vertex gives the colour). */
    quirk(0.2f);
    glBegin(GL_QUADS);
    glVertex2f(cell_index % 24 * 8.0f + 1.0f, cell_index / 24 * 8.0f + 1.0f);
    glColor4f(1.0f, 0.2f, 0.2f, 0.9f);
    glVertex2f(cell_index % 24 * 8.0f + 7.0f, cell_index / 24 * 8.0f + 1.0f);
    glColor3f(0.2f, 1.0f, 0.2f);
    glVertex2f(cell_index % 24 * 8.0f + 7.0f, cell_index / 24 * 8.0f + 7.0f);
    glColor3f(0.2f, 0.2f, 1.0f);
    glVertex2f(cell_index % 24 * 8.0f + 1.0f, cell_index / 24 * 8.0f + 7.0f);
    glEnd();
    cell_index++;
    glFinish();
    glShadeModel(GL_SMOOTH);
    glBegin(GL_QUADS);
    glColor4f(1.0f, 0.2f, 0.2f, 0.2f);
    glVertex2f(cell_index % 24 * 8.0f + 1.0f, cell_index / 24 * 8.0f + 1.0f);
    glColor3f(0.2f, 1.0f, 0.2f);
    glVertex2f(cell_index % 24 * 8.0f + 7.0f, cell_index / 24 * 8.0f + 1.0f);
    glColor4f(0.2f, 0.2f, 1.0f, 0.6f);
    glVertex2f(cell_index % 24 * 8.0f + 7.0f, cell_index / 24 * 8.0f + 7.0f);
    glColor3f(1.0f, 1.0f, 0.2f);
    glVertex2f(cell_index % 24 * 8.0f + 1.0f, cell_index / 24 * 8.0f + 7.0f);
    glEnd();
    cell_index++;
    glShadeModel(GL_FLAT);

    /* With lighting and colour material the kept alpha is the diffuse alpha; the material
     * keeps it after glDisable(GL_COLOR_MATERIAL). */
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_COLOR_MATERIAL);
    quirk(0.2f); probe();
    glDisable(GL_COLOR_MATERIAL);
    glColor4f(0.0f, 0.0f, 0.0f, 1.0f); cell();
    glEnable(GL_COLOR_MATERIAL);
    glBegin(GL_POINTS);
    glColor4f(0.8f, 0.6f, 0.4f, 0.6f);
    glEnd();
    glDisable(GL_COLOR_MATERIAL);
    cell();
    glEnable(GL_COLOR_MATERIAL);
    glColor4f(1.0f, 1.0f, 1.0f, 1.0f);
    glDisable(GL_COLOR_MATERIAL);
    glDisable(GL_LIGHT0);
    glDisable(GL_LIGHTING);

    /* Attributes whose values we ignore (texture coordinates, secondary colour, fog
     * coordinate, edge flag, index) join Mesa's vertex format too: the first call of one
     * after more than 8 buffered vertices resets it, and the probe's alpha is 1 again. */
    quirk(0.2f); glTexCoord2f(0.0f, 0.0f); probe();
    quirk(0.2f); glTexCoord4d(0.0, 0.0, 0.0, 1.0); probe();
    quirk(0.2f); glTexCoord1s(3); probe();
    quirk(0.2f); glMultiTexCoord2f(GL_TEXTURE0, 0.0f, 0.0f); probe();
    quirk(0.2f); glMultiTexCoord3f(GL_TEXTURE1, 0.0f, 0.0f, 0.0f); probe();
    quirk(0.2f); glSecondaryColor3f(0.0f, 0.0f, 0.0f); probe();
    quirk(0.2f); glSecondaryColor3ub(10, 20, 30); probe();
    quirk(0.2f); glFogCoordf(0.0f); probe();
    quirk(0.2f); glEdgeFlag(GL_TRUE); probe();
    quirk(0.2f); glIndexi(0); probe();
    /* 8 buffered: no reset; 9: reset */
    quirk_buffered(8); glTexCoord2f(0.0f, 0.0f); probe();
    quirk_buffered(12); glTexCoord2f(0.0f, 0.0f); probe();
    quirk_buffered(8); glFogCoordf(0.0f); probe();
    /* already in the format (from inside a glBegin/glEnd): no reset, nor when it grows */
    glFinish();
    glColor3f(0.9f, 0.3f, 0.2f);
    glBegin(GL_QUADS);
    glTexCoord2f(0.0f, 0.0f); glSecondaryColor3f(0.0f, 0.0f, 0.0f);
    glVertex2f(-4.0f, -4.0f); glVertex2f(-4.0f, -4.0f); glVertex2f(-4.0f, -4.0f); glVertex2f(-4.0f, -4.0f);
    glEnd();
    glColor4f(0.2f, 0.8f, 0.4f, 0.2f); glColor3f(0.4f, 0.4f, 0.9f); glColor4f(0.7f, 0.6f, 0.1f, 0.2f);
    hidden(GL_QUADS, 12);
    glTexCoord2f(0.0f, 0.0f); glSecondaryColor3f(0.0f, 0.0f, 0.0f); probe();
    glColor4f(0.2f, 0.8f, 0.4f, 0.2f); glColor3f(0.4f, 0.4f, 0.9f); glColor4f(0.7f, 0.6f, 0.1f, 0.2f);
    hidden(GL_QUADS, 12);
    glTexCoord4f(0.0f, 0.0f, 0.0f, 1.0f); probe();
    /* inside glBegin/glEnd: no reset */
    quirk(0.2f);
    glBegin(GL_QUADS);
    glTexCoord2f(0.0f, 0.0f);
    glColor3f(0.3f, 0.9f, 0.7f);
    glVertex2f(cell_index % 24 * 8.0f + 1.0f, cell_index / 24 * 8.0f + 1.0f);
    glVertex2f(cell_index % 24 * 8.0f + 7.0f, cell_index / 24 * 8.0f + 1.0f);
    glVertex2f(cell_index % 24 * 8.0f + 7.0f, cell_index / 24 * 8.0f + 7.0f);
    glVertex2f(cell_index % 24 * 8.0f + 1.0f, cell_index / 24 * 8.0f + 7.0f);
    glEnd();
    cell_index++;
    /* glNewList resets the format by itself, even with only colours pending */
    quirk(0.2f);
    glNewList(list, GL_COMPILE);
    glTexCoord2f(0.0f, 0.0f);
    glEndList();
    probe();
    pending(); glNewList(list, GL_COMPILE); glEndList(); probe();
    pending(); glFinish(); probe();
}

/* fixedgl-scene: size 256x256 budget_gt1_pct 0.02 */
/* Fragment state compiled into display lists: fog (glFogf/i/fv/iv), alpha func, blend func/separate/colour/equation, stencil func and op, logic op, polygon offset, a clip plane (taken to eye space with the modelview of the call, not of the compile), line stipple and polygon stipple (unpacked with the pixel store of the compile); each cell draws once after GL_COMPILE (the state must be unchanged) and once after glCallList; COMPILE_AND_EXECUTE, nested lists and glPushAttrib/glPopAttrib of the fragment groups inside a list. */
#define GL_GLEXT_PROTOTYPES
#define SCENE_WIDTH 256
#define SCENE_HEIGHT 256
#include "../scene.h"

static GLuint base;
static GLubyte stipple_a[128], stipple_b[128];

static void setup(void)
{
    int i;
    base = glGenLists(16);
    for (i = 0; i < 128; i++) {
        stipple_a[i] = (GLubyte)((i * 37 + (i >> 2) * 11) ^ (i & 4 ? 0xF0 : 0x0F));
        stipple_b[i] = (GLubyte)(i & 4 ? 0xCC : 0x33);
    }
}

/* A smooth rectangle at (x, y) of size w x h with alpha going 0 -> 1 left to right, as two
 * triangles (no quad diagonal to choose). */
static void quad(float x, float y, float w, float h, float z0, float z1)
{
    glBegin(GL_TRIANGLES);
    glColor4f(1.0f, 0.8f, 0.2f, 0.0f); glVertex3f(x, y, z0);
    glColor4f(0.2f, 0.9f, 1.0f, 1.0f); glVertex3f(x + w, y, z1);
    glColor4f(0.9f, 0.3f, 0.9f, 1.0f); glVertex3f(x + w, y + h, z1);
    glColor4f(1.0f, 0.8f, 0.2f, 0.0f); glVertex3f(x, y, z0);
    glColor4f(0.9f, 0.3f, 0.9f, 1.0f); glVertex3f(x + w, y + h, z1);
    glColor4f(0.6f, 1.0f, 0.4f, 0.0f); glVertex3f(x, y + h, z0);
    glEnd();
}

/* Two quads of a cell at (x, y): the lower drawn before the list is called, the upper after. */
static void cell(int cx, int cy, GLuint list)
{
    float x = 4.0f + 63.0f * (float)cx, y = 4.0f + 63.0f * (float)cy;
    quad(x, y, 56.0f, 26.0f, 0.0f, -0.9f);
    glCallList(list);
    quad(x, y + 29.0f, 56.0f, 26.0f, 0.0f, -0.9f);
}

static void reset_state(void)
{
    static const GLfloat black[4] = { 0.0f, 0.0f, 0.0f, 0.0f };
    static const GLdouble zero[4] = { 0.0, 0.0, 0.0, 0.0 };
    glFogi(GL_FOG_MODE, GL_EXP);
    glFogf(GL_FOG_DENSITY, 1.0f);
    glFogf(GL_FOG_START, 0.0f);
    glFogf(GL_FOG_END, 1.0f);
    glFogfv(GL_FOG_COLOR, black);
    glAlphaFunc(GL_ALWAYS, 0.0f);
    glBlendFunc(GL_ONE, GL_ZERO);
    glBlendEquation(GL_FUNC_ADD);
    glBlendColor(0.0f, 0.0f, 0.0f, 0.0f);
    glStencilFunc(GL_ALWAYS, 0, 0xffffffffu);
    glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
    glLogicOp(GL_COPY);
    glPolygonOffset(0.0f, 0.0f);
    glClipPlane(GL_CLIP_PLANE0, zero);
    glLineStipple(1, 0xffff);
    glPixelStorei(GL_UNPACK_LSB_FIRST, GL_FALSE);
    glDisable(GL_FOG);
    glDisable(GL_ALPHA_TEST);
    glDisable(GL_BLEND);
    glDisable(GL_STENCIL_TEST);
    glDisable(GL_COLOR_LOGIC_OP);
    glDisable(GL_POLYGON_OFFSET_FILL);
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_CLIP_PLANE0);
    glDisable(GL_LINE_STIPPLE);
    glDisable(GL_POLYGON_STIPPLE);
}

static void view(void)
{
    glViewport(0, 0, SCENE_WIDTH, SCENE_HEIGHT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0.0, SCENE_WIDTH, 0.0, SCENE_HEIGHT, -1.0, 1.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
}

static void draw(void)
{
    static const GLfloat red[4] = { 0.9f, 0.1f, 0.1f, 1.0f };
    static const GLint blue_i[4] = { 0x10000000, 0x20000000, 0x7fffffff, 0x7fffffff };
    static const GLint linear = GL_LINEAR;
    static const GLfloat end = 1.2f;
    static const GLdouble plane[4] = { 1.0, -1.0, 0.0, -10.0 };
    static const GLdouble half[4] = { 1.0, 0.0, 0.0, -100.0 };
    int i;
    reset_state();
    glClearColor(0.25f, 0.25f, 0.3f, 1.0f);
    glClearStencil(0);
    glClearDepth(1.0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
    view();
    glShadeModel(GL_SMOOTH);

    /* (0,0) fog: red EXP fog immediately; the list switches to blue LINEAR fog */
    glFogfv(GL_FOG_COLOR, red);
    glFogf(GL_FOG_DENSITY, 1.5f);
    glNewList(base + 0, GL_COMPILE);
    glFogiv(GL_FOG_MODE, &linear);
    glFogi(GL_FOG_START, 0);
    glFogfv(GL_FOG_END, &end);
    glFogiv(GL_FOG_COLOR, blue_i);
    glEndList();
    glEnable(GL_FOG);
    cell(0, 0, base + 0);
    glDisable(GL_FOG);

    /* (1,0) alpha test: GREATER 0.3 immediately; the list sets LESS 0.7 */
    glAlphaFunc(GL_GREATER, 0.3f);
    glNewList(base + 1, GL_COMPILE);
    glAlphaFunc(GL_LESS, 0.7f);
    glEndList();
    glEnable(GL_ALPHA_TEST);
    cell(1, 0, base + 1);
    glDisable(GL_ALPHA_TEST);

    /* (2,0) blending: alpha blending immediately; the list: constant colour, reverse subtract */
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    glNewList(base + 2, GL_COMPILE);
    glBlendColor(0.2f, 0.6f, 0.4f, 0.5f);
    glBlendFuncSeparate(GL_CONSTANT_COLOR, GL_ONE, GL_ONE, GL_ZERO);
    glBlendEquation(GL_FUNC_REVERSE_SUBTRACT);
    glEndList();
    glEnable(GL_BLEND);
    cell(2, 0, base + 2);
    /* and glBlendFunc / glBlendEquationSeparate from a list */
    glNewList(base + 3, GL_COMPILE);
    glBlendFunc(GL_ONE, GL_ONE);
    glBlendEquationSeparate(GL_FUNC_ADD, GL_MAX);
    glEndList();
    cell(3, 0, base + 3);
    glBlendEquation(GL_FUNC_ADD);
    glDisable(GL_BLEND);

    /* (0,1) stencil: a list writes 1 where a triangle covers; the lower quad passes
     * everywhere (immediate ALWAYS), the upper only where the stencil is 1 */
    glEnable(GL_STENCIL_TEST);
    glNewList(base + 4, GL_COMPILE);
    glStencilFunc(GL_ALWAYS, 1, 0xffu);
    glStencilOp(GL_KEEP, GL_KEEP, GL_REPLACE);
    glEndList();
    glNewList(base + 5, GL_COMPILE);
    glStencilFunc(GL_EQUAL, 1, 0xffu);
    glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
    glEndList();
    glCallList(base + 4);
    glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
    glBegin(GL_TRIANGLES);
    glVertex2f(4.0f, 67.0f); glVertex2f(60.0f, 67.0f); glVertex2f(20.0f, 130.0f);
    glEnd();
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glStencilFunc(GL_ALWAYS, 0, 0xffu);
    glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
    cell(0, 1, base + 5);
    glDisable(GL_STENCIL_TEST);

    /* (1,1) logic op: COPY immediately, XOR from the list */
    glNewList(base + 6, GL_COMPILE);
    glLogicOp(GL_XOR);
    glEndList();
    glEnable(GL_COLOR_LOGIC_OP);
    cell(1, 1, base + 6);
    glLogicOp(GL_COPY);
    glDisable(GL_COLOR_LOGIC_OP);

    /* (2,1) polygon offset: a coplanar quad is drawn first; with no offset GL_LESS rejects
     * the cell's quads, with the list's offset they pass */
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glColor3f(0.1f, 0.1f, 0.1f);
    glRectf(130.0f, 67.0f, 186.0f, 126.0f);
    glNewList(base + 7, GL_COMPILE);
    glPolygonOffset(-1.0f, -2.0f);
    glEndList();
    glEnable(GL_POLYGON_OFFSET_FILL);
    glBegin(GL_QUADS);
    glColor3f(1.0f, 0.0f, 0.0f);
    glVertex2f(130.0f, 67.0f); glVertex2f(186.0f, 67.0f); glVertex2f(186.0f, 93.0f); glVertex2f(130.0f, 93.0f);
    glEnd();
    glCallList(base + 7);
    glBegin(GL_QUADS);
    glColor3f(0.0f, 1.0f, 0.3f);
    glVertex2f(130.0f, 96.0f); glVertex2f(186.0f, 96.0f); glVertex2f(186.0f, 126.0f); glVertex2f(130.0f, 126.0f);
    glEnd();
    glDisable(GL_POLYGON_OFFSET_FILL);
    glDisable(GL_DEPTH_TEST);

    /* (3,1) clip plane: compiled under the identity, called under a translation */
    glNewList(base + 8, GL_COMPILE);
    glClipPlane(GL_CLIP_PLANE0, plane);
    glEndList();
    glEnable(GL_CLIP_PLANE0);
    glPushMatrix();
    glTranslatef(120.0f, 40.0f, 0.0f);
    glCallList(base + 8);
    glPopMatrix();
    quad(193.0f, 67.0f, 56.0f, 56.0f, 0.0f, 0.0f);
    glDisable(GL_CLIP_PLANE0);

    /* (0,2) line stipple */
    glNewList(base + 9, GL_COMPILE);
    glLineStipple(3, 0xF0C3);
    glEndList();
    glEnable(GL_LINE_STIPPLE);
    glLineStipple(1, 0xAAAA);
    for (i = 0; i < 8; i++) {
        if (i == 4)
            glCallList(base + 9);
        glBegin(GL_LINES);
        glColor3f(1.0f, 1.0f, 0.3f); glVertex2f(5.5f, 131.5f + 7.0f * (float)i);
        glColor3f(0.3f, 1.0f, 1.0f); glVertex2f(60.5f, 133.5f + 7.0f * (float)i);
        glEnd();
    }
    glDisable(GL_LINE_STIPPLE);

    /* (1,2) polygon stipple: compiled with LSB_FIRST unpacking, which is then reset */
    glEnable(GL_POLYGON_STIPPLE);
    glPolygonStipple(stipple_b);
    glPixelStorei(GL_UNPACK_LSB_FIRST, GL_TRUE);
    glNewList(base + 10, GL_COMPILE);
    glPolygonStipple(stipple_a);
    glEndList();
    glPixelStorei(GL_UNPACK_LSB_FIRST, GL_FALSE);
    cell(1, 2, base + 10);
    /* (2,2) COMPILE_AND_EXECUTE changes it at once; the list replays it later */
    glPolygonStipple(stipple_b);
    glNewList(base + 11, GL_COMPILE_AND_EXECUTE);
    glPolygonStipple(stipple_a);
    glEndList();
    quad(130.0f, 130.0f, 56.0f, 26.0f, 0.0f, 0.0f);
    glPolygonStipple(stipple_b);
    glCallList(base + 11);
    quad(130.0f, 159.0f, 56.0f, 26.0f, 0.0f, 0.0f);
    glDisable(GL_POLYGON_STIPPLE);

    /* (3,2) nested: a list pushes the fragment groups, calls the fog, blend, line and
     * stipple lists, draws, and pops; the quad after it sees the state of before */
    glNewList(base + 12, GL_COMPILE);
    glPushAttrib(GL_COLOR_BUFFER_BIT | GL_FOG_BIT | GL_POLYGON_STIPPLE_BIT | GL_LINE_BIT);
    glCallList(base + 0);
    glCallList(base + 2);
    glCallList(base + 10);
    glEnable(GL_BLEND);
    glEnable(GL_POLYGON_STIPPLE);
    quad(193.0f, 159.0f, 56.0f, 26.0f, 0.0f, -0.9f);
    glPopAttrib();
    glEndList();
    glFogi(GL_FOG_MODE, GL_EXP2);
    glFogfv(GL_FOG_COLOR, red);
    glEnable(GL_FOG);
    glCallList(base + 12);
    quad(193.0f, 130.0f, 56.0f, 26.0f, 0.0f, -0.9f);
    glDisable(GL_FOG);

    /* (0..3,3) glPopAttrib of each group after a list changed it */
    glAlphaFunc(GL_GREATER, 0.5f);
    glClipPlane(GL_CLIP_PLANE0, half);
    glPushAttrib(GL_STENCIL_BUFFER_BIT | GL_POLYGON_BIT | GL_TRANSFORM_BIT | GL_COLOR_BUFFER_BIT);
    glCallList(base + 1);
    glCallList(base + 6);
    glCallList(base + 7);
    glCallList(base + 8);
    glPopAttrib();
    glEnable(GL_ALPHA_TEST);
    glEnable(GL_COLOR_LOGIC_OP);
    glEnable(GL_CLIP_PLANE0);
    quad(4.0f, 193.0f, 245.0f, 56.0f, 0.0f, -0.9f);
    glDisable(GL_ALPHA_TEST);
    glDisable(GL_COLOR_LOGIC_OP);
    glDisable(GL_CLIP_PLANE0);
    glFinish();
}

/* fixedgl-scene: size 256x160 budget_gt1_pct 0.02 */
/* Quad and quad-strip diagonals on both of Mesa's routes: smooth quads with one hot corner colour (non-affine, so the diagonal shows), drawn in a batch entirely inside the view (llvmpipe's own split) and in a batch with one vertex outside (the draw module's split and clipping); then Mesa's merging of consecutive glBegin/glEnd batches into one draw, which shares the route: what merges and what ends a merge. */
#define SCENE_WIDTH 256
#define SCENE_HEIGHT 160
#include "../scene.h"

/* Pixel coordinates in a `w` x `h` viewport at the origin. */
static void view(int w, int h)
{
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0.0, (double)w, 0.0, (double)h, -1.0, 1.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
}

static void setup(void)
{
    glShadeModel(GL_SMOOTH);
}

static void hot_quad(float x, float y, float s, int hot)
{
    int i;
    const float cx[4] = { 0.0f, 1.0f, 1.0f, 0.0f }, cy[4] = { 0.0f, 0.0f, 1.0f, 1.0f };
    for (i = 0; i < 4; i++) {
        if (i == hot)
            glColor3f(1.0f, 1.0f, 1.0f);
        else
            glColor3f(0.1f, 0.2f, 0.4f);
        glVertex2f(x + cx[i] * s, y + cy[i] * s);
    }
}

/* A quad entirely outside the view: invisible, but it sends its draw down the clipping route. */
static void outside_quads(void)
{
    glBegin(GL_QUADS);
    hot_quad(300.0f, 300.0f, 10.0f, 1);
    glEnd();
}

/* An inside quad whose diagonal shows the route of the draw it ends up in. */
static void inside_quad(float x, float y)
{
    glBegin(GL_QUADS);
    hot_quad(x, y, 28.0f, 1);
    glEnd();
}

/* A real state change that does not affect filled quads: Mesa draws its buffer. */
static void flush_state(void)
{
    glLineWidth(2.0f);
    glLineWidth(1.0f);
}

/* After a flush: one buffered primitive (putting colour and position in the vertex format, so
   the next glBegin does not flush), then `n` empty ones of alternating modes, none merging. */
static void primitives(int n)
{
    int i;
    flush_state();
    glBegin(GL_POINTS);
    glColor3f(0.1f, 0.2f, 0.4f);
    glVertex2f(-10.0f, -10.0f);
    glEnd();
    for (i = 0; i < n; i++) {
        glBegin(i % 2 ? GL_POINTS : GL_LINES);
        glEnd();
    }
}

static void hot_triangles(float x, float y, float s, GLenum mode)
{
    glBegin(mode);
    glColor3f(1.0f, 1.0f, 1.0f); glVertex2f(x, y);
    glColor3f(0.1f, 0.2f, 0.4f); glVertex2f(x + s, y);
    glColor3f(0.1f, 0.6f, 0.2f); glVertex2f(x, y + s);
    if (mode == GL_TRIANGLES) {
        glColor3f(0.1f, 0.2f, 0.4f); glVertex2f(x + s, y + 2.0f);
        glColor3f(0.9f, 0.1f, 0.1f); glVertex2f(x + s, y + s);
        glColor3f(0.1f, 0.6f, 0.2f); glVertex2f(x + 2.0f, y + s);
    }
    glEnd();
}

static void outside_triangles(void)
{
    glBegin(GL_TRIANGLES);
    glVertex2f(300.0f, 300.0f); glVertex2f(310.0f, 300.0f); glVertex2f(300.0f, 310.0f);
    glEnd();
}

static void merges(void)
{
    static const GLfloat hot[4] = { 1.0f, 1.0f, 1.0f, 1.0f }, cold[4] = { 0.1f, 0.2f, 0.4f, 1.0f };
    static const GLfloat mid[4] = { 0.3f, 0.7f, 0.5f, 1.0f }, red[4] = { 1.0f, 0.0f, 0.0f, 1.0f };
    int i;
    view(256, 160);
    /* Merged: a redundant state call does not flush. */
    flush_state();
    inside_quad(132.0f, 100.0f);
    glShadeModel(GL_SMOOTH);
    outside_quads();
    /* Not merged: a real state change between. */
    flush_state();
    inside_quad(164.0f, 100.0f);
    flush_state();
    outside_quads();
    /* Not merged: the first batch does not end on a whole quad. */
    flush_state();
    glBegin(GL_QUADS);
    hot_quad(196.0f, 100.0f, 28.0f, 1);
    glVertex2f(200.0f, 100.0f);
    glEnd();
    outside_quads();
    /* Not merged: an empty primitive of another mode between. */
    flush_state();
    inside_quad(228.0f, 100.0f);
    glBegin(GL_TRIANGLES);
    glEnd();
    outside_quads();
    /* Not merged: a larger colour changes the vertex format, which draws the buffer. */
    flush_state();
    inside_quad(132.0f, 68.0f);
    glColor4f(0.1f, 0.2f, 0.4f, 1.0f);
    outside_quads();
    /* Merged: 63 primitives in the buffer, under Mesa's limit of 64. */
    primitives(61);
    inside_quad(164.0f, 68.0f);
    outside_quads();
    /* Not merged: the quad is the 64th primitive, so Mesa draws the buffer at its glEnd. */
    primitives(62);
    inside_quad(196.0f, 68.0f);
    outside_quads();
    /* Merged: a glColor outside glBegin/glEnd (same size) does not flush. */
    flush_state();
    inside_quad(228.0f, 68.0f);
    glColor3f(0.5f, 0.5f, 0.5f);
    outside_quads();
    /* Merged flat triangles, a converted 3-vertex strip and fan. */
    flush_state();
    glShadeModel(GL_FLAT);
    hot_triangles(132.0f, 36.0f, 28.0f, GL_TRIANGLES);
    outside_triangles();
    glShadeModel(GL_SMOOTH);
    hot_triangles(164.0f, 36.0f, 28.0f, GL_TRIANGLE_STRIP);
    outside_triangles();
    hot_triangles(196.0f, 36.0f, 28.0f, GL_TRIANGLE_FAN);
    outside_triangles();
    /* Not merged: a 4-vertex quad strip and polygon stay themselves. */
    flush_state();
    glBegin(GL_QUAD_STRIP);
    glColor3f(0.1f, 0.2f, 0.4f); glVertex2f(228.0f, 36.0f);
    glColor3f(0.1f, 0.2f, 0.4f); glVertex2f(228.0f, 64.0f);
    glColor3f(1.0f, 1.0f, 1.0f); glVertex2f(256.0f, 36.0f);
    glColor3f(0.1f, 0.2f, 0.4f); glVertex2f(256.0f, 64.0f);
    glEnd();
    outside_quads();
    glBegin(GL_POLYGON);
    hot_quad(132.0f, 4.0f, 28.0f, 1);
    glEnd();
    outside_quads();
    /* Merged: glRect is recorded as a quad. */
    flush_state();
    inside_quad(164.0f, 4.0f);
    glRectf(300.0f, 300.0f, 310.0f, 310.0f);
    /* glPopMatrix draws the pending batch under the matrix it was given with. */
    flush_state();
    glPushMatrix();
    glTranslatef(32.0f, 0.0f, 0.0f);
    inside_quad(164.0f, 4.0f);
    glPopMatrix();
    outside_quads();
    /* Lit, merged: materials inside the first batch, a glMaterial outside (already in the
       vertex format, so no flush) for the second, then a light change (which flushes). */
    flush_state();
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glBegin(GL_QUADS);
    glNormal3f(0.0f, 0.0f, 1.0f);
    for (i = 0; i < 4; i++) {
        const float cx[4] = { 0.0f, 1.0f, 1.0f, 0.0f }, cy[4] = { 0.0f, 0.0f, 1.0f, 1.0f };
        glMaterialfv(GL_FRONT, GL_DIFFUSE, i == 1 ? hot : cold);
        glVertex2f(228.0f + cx[i] * 28.0f, 4.0f + cy[i] * 28.0f);
    }
    glEnd();
    glMaterialfv(GL_FRONT, GL_DIFFUSE, mid);
    glBegin(GL_QUADS);
    glVertex2f(4.0f, 132.0f); glVertex2f(32.0f, 132.0f);
    glVertex2f(32.0f, 156.0f); glVertex2f(4.0f, 156.0f);
    glEnd();
    glBegin(GL_QUADS);
    glVertex2f(300.0f, 300.0f); glVertex2f(310.0f, 300.0f);
    glVertex2f(310.0f, 310.0f); glVertex2f(300.0f, 310.0f);
    glEnd();
    glLightfv(GL_LIGHT0, GL_DIFFUSE, red);
    glBegin(GL_QUADS);
    glVertex2f(36.0f, 132.0f); glVertex2f(64.0f, 132.0f);
    glVertex2f(64.0f, 156.0f); glVertex2f(36.0f, 156.0f);
    glEnd();
    glLightfv(GL_LIGHT0, GL_DIFFUSE, hot);
    glMaterialfv(GL_FRONT, GL_DIFFUSE, (const GLfloat[4]){ 0.8f, 0.8f, 0.8f, 1.0f });
    glDisable(GL_LIGHTING);
    /* Merged points and 2-vertex line strips (as lines) next to clipped ones. */
    glBegin(GL_LINE_STRIP);
    glColor3f(1.0f, 1.0f, 1.0f); glVertex2f(70.0f, 134.0f);
    glColor3f(0.1f, 0.2f, 0.4f); glVertex2f(120.0f, 150.0f);
    glEnd();
    glBegin(GL_LINES);
    glVertex2f(70.0f, 154.0f); glVertex2f(300.0f, 140.0f);
    glEnd();
}

static void draw(void)
{
    int hot;
    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    /* The lower left 128 x 128 pixels. */
    view(128, 128);
    /* Inside the view: four quads, each with a different hot corner. */
    glBegin(GL_QUADS);
    for (hot = 0; hot < 4; hot++)
        hot_quad(4.0f + 30.0f * (float)hot, 96.0f, 28.0f, hot);
    glEnd();
    /* Same quads, but the batch also holds a quad reaching outside the view. */
    glBegin(GL_QUADS);
    for (hot = 0; hot < 4; hot++)
        hot_quad(4.0f + 30.0f * (float)hot, 64.0f, 28.0f, hot);
    hot_quad(100.0f, 2.0f, 40.0f, 2);
    glEnd();
    /* Quad strips, inside and reaching outside. */
    glBegin(GL_QUAD_STRIP);
    glColor3f(1.0f, 1.0f, 1.0f); glVertex2f(4.0f, 34.0f);
    glColor3f(0.1f, 0.2f, 0.4f); glVertex2f(4.0f, 60.0f);
    glColor3f(0.1f, 0.2f, 0.4f); glVertex2f(34.0f, 34.0f);
    glColor3f(0.1f, 0.2f, 0.4f); glVertex2f(34.0f, 60.0f);
    glColor3f(0.1f, 0.2f, 0.4f); glVertex2f(64.0f, 34.0f);
    glColor3f(1.0f, 1.0f, 1.0f); glVertex2f(64.0f, 60.0f);
    glEnd();
    glBegin(GL_QUAD_STRIP);
    glColor3f(1.0f, 1.0f, 1.0f); glVertex2f(4.0f, 2.0f);
    glColor3f(0.1f, 0.2f, 0.4f); glVertex2f(4.0f, 30.0f);
    glColor3f(0.1f, 0.2f, 0.4f); glVertex2f(34.0f, 2.0f);
    glColor3f(0.1f, 0.2f, 0.4f); glVertex2f(34.0f, 30.0f);
    glColor3f(0.1f, 0.2f, 0.4f); glVertex2f(64.0f, 2.0f);
    glColor3f(1.0f, 1.0f, 1.0f); glVertex2f(64.0f, 30.0f);
    glColor3f(1.0f, 1.0f, 1.0f); glVertex2f(94.0f, -20.0f);
    glColor3f(0.1f, 0.2f, 0.4f); glVertex2f(94.0f, 30.0f);
    glEnd();
    /* Polygons: inside, and reaching outside. */
    glBegin(GL_POLYGON);
    glColor3f(0.1f, 0.2f, 0.4f); glVertex2f(70.0f, 34.0f);
    glColor3f(0.1f, 0.2f, 0.4f); glVertex2f(96.0f, 34.0f);
    glColor3f(1.0f, 1.0f, 1.0f); glVertex2f(100.0f, 50.0f);
    glColor3f(0.1f, 0.2f, 0.4f); glVertex2f(90.0f, 60.0f);
    glColor3f(0.1f, 0.2f, 0.4f); glVertex2f(70.0f, 58.0f);
    glEnd();
    glBegin(GL_POLYGON);
    glColor3f(0.1f, 0.2f, 0.4f); glVertex2f(102.0f, 34.0f);
    glColor3f(0.1f, 0.2f, 0.4f); glVertex2f(140.0f, 34.0f);
    glColor3f(1.0f, 1.0f, 1.0f); glVertex2f(126.0f, 50.0f);
    glColor3f(0.1f, 0.2f, 0.4f); glVertex2f(118.0f, 60.0f);
    glColor3f(0.1f, 0.2f, 0.4f); glVertex2f(104.0f, 58.0f);
    glEnd();
    merges();
}

/*
 * prim_common.h - shared body of the prim_<mode>_<shade>.c scenes.
 *
 * Define PRIM_MODE (a glBegin mode) and PRIM_SHADE (GL_SMOOTH or GL_FLAT) before including.
 * The scene is 256x256: the mode's vertex list (every vertex a distinct colour) is drawn
 * three times: as given at a sub-pixel offset (bottom left), rotated by 17 degrees (top
 * right), and mirrored in x so that every winding flips (bottom right); the top-left cell
 * has the list scaled by 0.45 (small primitives). No depth test, no culling, no lighting.
 */
#define SCENE_WIDTH 256
#define SCENE_HEIGHT 256
#include "scene.h"

#if !defined(PRIM_MODE) || !defined(PRIM_SHADE)
#error "define PRIM_MODE and PRIM_SHADE"
#endif

/* Vertex lists in a 120x120 cell. */
#if PRIM_MODE == GL_POINTS
static const float prim_v[][2] = {
    {10.0f, 10.0f},   {30.25f, 10.5f},  {50.5f, 10.75f},  {70.75f, 11.0f},  {90.1f, 12.3f},
    {110.6f, 13.9f},  {10.5f, 30.5f},   {30.0f, 30.0f},   {50.33f, 31.66f}, {70.9f, 32.1f},
    {90.5f, 30.0f},   {110.0f, 30.5f},  {12.2f, 55.8f},   {40.0f, 60.0f},   {60.5f, 60.5f},
    {80.25f, 61.75f}, {100.7f, 58.2f},  {15.5f, 90.5f},   {45.45f, 92.55f}, {75.0f, 95.5f},
    {105.3f, 99.9f},  {20.0f, 110.0f},  {60.0f, 112.25f}, {100.0f, 115.5f},
};
#define PRIM_POINT_SIZE 3.0f
#elif PRIM_MODE == GL_LINES
static const float prim_v[][2] = {
    {5.5f, 5.5f},    {115.5f, 10.25f}, {8.3f, 20.0f},   {14.7f, 115.2f}, {25.0f, 25.0f},
    {110.0f, 110.0f}, {110.2f, 25.3f},  {30.6f, 100.4f}, {40.5f, 60.5f},  {100.5f, 60.5f},
    {70.25f, 20.0f},  {70.25f, 115.0f}, {115.0f, 118.0f}, {20.0f, 112.0f}, {50.9f, 40.1f},
    {58.1f, 95.7f},
};
#elif PRIM_MODE == GL_LINE_STRIP || PRIM_MODE == GL_LINE_LOOP
static const float prim_v[][2] = {
    {6.5f, 10.2f},   {30.3f, 100.7f}, {50.0f, 15.5f},   {70.6f, 110.1f}, {95.25f, 20.75f},
    {115.1f, 60.4f}, {80.8f, 70.2f},  {60.0f, 55.55f},  {20.4f, 60.6f},
};
#elif PRIM_MODE == GL_TRIANGLES
static const float prim_v[][2] = {
    {5.2f, 5.7f},    {55.4f, 8.1f},   {20.9f, 50.3f},  /* CCW */
    {60.5f, 5.5f},   {90.25f, 45.75f}, {115.5f, 5.5f}, /* CW */
    {5.0f, 60.0f},   {60.0f, 60.0f},  {5.0f, 115.0f},  /* right angle, axis-aligned */
    {62.3f, 62.1f},  {118.0f, 70.4f}, {70.2f, 118.6f}, /* CCW */
    {64.0f, 50.0f},  {118.0f, 52.0f}, {60.5f, 56.3f},  /* sliver */
    {90.0f, 80.0f},  {118.0f, 118.0f}, {112.0f, 84.0f}, /* CW thin */
};
#elif PRIM_MODE == GL_TRIANGLE_STRIP
static const float prim_v[][2] = {
    {5.5f, 20.2f},   {10.1f, 60.6f},  {30.3f, 10.4f},  {35.8f, 75.3f},   {55.2f, 25.1f},
    {60.4f, 90.9f},  {80.7f, 15.3f},  {85.1f, 70.2f},  {105.6f, 30.5f},  {118.2f, 115.7f},
};
#elif PRIM_MODE == GL_TRIANGLE_FAN
static const float prim_v[][2] = {
    {60.3f, 60.7f},  {115.0f, 60.0f}, {105.2f, 95.1f}, {78.0f, 115.4f},  {45.6f, 112.2f},
    {15.5f, 90.5f},  {6.1f, 55.2f},   {20.2f, 20.8f},  {50.0f, 5.25f},   {85.3f, 12.6f},
};
#elif PRIM_MODE == GL_QUADS
static const float prim_v[][2] = {
    {5.5f, 5.5f},    {55.5f, 5.5f},   {55.5f, 55.5f},  {5.5f, 55.5f},    /* square CCW */
    {62.2f, 4.1f},   {100.8f, 20.3f}, {117.3f, 58.2f}, {70.4f, 45.9f},   /* kite-ish */
    {5.25f, 62.0f},  {12.0f, 117.0f}, {58.5f, 110.3f}, {50.75f, 66.6f},  /* CW */
    {65.0f, 65.0f},  {118.0f, 70.0f}, {110.0f, 118.0f}, {62.0f, 100.0f}, /* trapezoid */
};
#elif PRIM_MODE == GL_QUAD_STRIP
static const float prim_v[][2] = {
    {5.5f, 10.3f},   {10.2f, 50.1f},  {35.1f, 5.9f},   {30.7f, 62.2f},  {65.3f, 15.4f},
    {60.6f, 80.8f},  {90.9f, 30.2f},  {80.4f, 100.7f}, {117.2f, 50.6f}, {100.1f, 117.3f},
};
#elif PRIM_MODE == GL_POLYGON
static const float prim_v[][2] = {
    {40.3f, 5.6f},   {90.1f, 8.2f},   {116.4f, 45.5f}, {108.8f, 95.3f},  {70.2f, 117.7f},
    {25.5f, 105.1f}, {5.9f, 60.4f},
};
#else
#error "unsupported PRIM_MODE"
#endif

#define PRIM_NV ((int)(sizeof(prim_v) / sizeof(prim_v[0])))

static void prim_emit(unsigned int color_base)
{
    int i;
    glBegin(PRIM_MODE);
    for (i = 0; i < PRIM_NV; i++) {
        scene_color_ub(color_base + (unsigned int)i);
        glVertex2f(prim_v[i][0], prim_v[i][1]);
    }
    glEnd();
}

static void setup(void)
{
    glViewport(0, 0, SCENE_WIDTH, SCENE_HEIGHT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0.0, SCENE_WIDTH, 0.0, SCENE_HEIGHT, -1.0, 1.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glShadeModel(PRIM_SHADE);
#ifdef PRIM_POINT_SIZE
    glPointSize(PRIM_POINT_SIZE);
#endif
}

static void draw(void)
{
    glClearColor(0.1f, 0.1f, 0.15f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);

    /* bottom left: as given, sub-pixel offset */
    glLoadIdentity();
    glTranslatef(3.3f, 2.6f, 0.0f);
    prim_emit(0u);

    /* top right: rotated 17 degrees about the cell centre */
    glLoadIdentity();
    glTranslatef(192.0f, 192.0f, 0.0f);
    glRotatef(17.0f, 0.0f, 0.0f, 1.0f);
    glTranslatef(-60.0f, -60.0f, 0.0f);
    prim_emit(40u);

    /* bottom right: mirrored in x (windings flip) */
    glLoadIdentity();
    glTranslatef(252.0f, 4.0f, 0.0f);
    glScalef(-1.0f, 1.0f, 1.0f);
    prim_emit(80u);

    /* top left: small */
    glLoadIdentity();
    glTranslatef(10.7f, 140.2f, 0.0f);
    glScalef(0.45f, 0.45f, 1.0f);
    prim_emit(120u);
    glTranslatef(130.0f, 0.0f, 0.0f);
    glScalef(0.5f, 0.5f, 1.0f);
    prim_emit(160u);
    glLoadIdentity();
}

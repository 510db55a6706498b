/*
 * bench.c - parametrised timing programs for `make bench` (src/bin/fixedgl-report/bench.rs).
 * Built twice like the scenes (against Mesa's OSMesa and against fixedgl) and run with
 * the scene protocol's output lines (renderer, gl_error, frames, ms_per_frame; see
 * c_tests/scene.h). These are measurements, not differential scenes.
 *
 *   bench MODE [--frames N] [--out FILE] [--size S] [--triangles N] [--count N]
 *              [--feature F] [--variant never|off|on]
 *
 *   mesh      a lit wavy grid of about N triangles (all front-facing, covering ~80% of the
 *             window) at SxS: the scaling curves
 *   clear     glClear(colour | depth) + glFinish only, no geometry: the per-frame fixed cost
 *   vertex    N x glVertex3f inside one glBegin(GL_POINTS)/glEnd, every point outside the
 *             view volume (clipped, nothing rasterised)
 *   normal    the same with a glNormal3f before each glVertex3f
 *   color     the same with a glColor3f before each glVertex3f
 *   drawarrays  the same N points through one glDrawArrays(GL_POINTS): the draw cost
 *             without the per-call cost
 *   leaveout  a lit scene (4 large quads and a 64x32 sphere, two lights) at SxS with one
 *             optional feature F never touched (never), set up then switched off (off), or
 *             on (on)
 *
 * ms_per_frame covers the frame loop only, after one untimed warm-up frame; min_frame_ms is
 * the fastest single frame of the loop (robust against preemption on a shared machine). Each
 * frame (draw + glFinish) runs in bench_frame(), which callgrind can count alone. The call-cost
 * modes also print calls_ms_per_frame: the part spent between glBegin and glEnd (Mesa
 * draws full vertex buffers there too; fixedgl draws at glEnd/glFinish).
 */
#define _POSIX_C_SOURCE 199309L
#include <GL/gl.h>
#include <GL/osmesa.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#define BENCH_PI 3.14159265358979323846f

static int size = 512;
static long triangles = 16384;
static long count = 200000;
static const char *feature = "none";
static const char *variant = "never";
static const char *mode = NULL;

static double now_ms(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec * 1000.0 + (double)ts.tv_nsec / 1.0e6;
}

static void *xmalloc(size_t n)
{
    void *p = malloc(n);
    if (!p) {
        fprintf(stderr, "bench: out of memory\n");
        exit(1);
    }
    return p;
}

static void lightv(GLenum light, GLenum pname, float a, float b, float c, float d)
{
    GLfloat v[4];
    v[0] = a; v[1] = b; v[2] = c; v[3] = d;
    glLightfv(light, pname, v);
}

static void matv(GLenum face, GLenum pname, float a, float b, float c, float d)
{
    GLfloat v[4];
    v[0] = a; v[1] = b; v[2] = c; v[3] = d;
    glMaterialfv(face, pname, v);
}

/* ---- mesh: grid of g x g cells, two triangles each, drawn as one strip per row ---- */
static int grid;
static float *mesh_pos, *mesh_nrm;

static void mesh_setup(void)
{
    int i, j;
    grid = (int)floor(sqrt((double)triangles / 2.0) + 0.5);
    if (grid < 1)
        grid = 1;
    mesh_pos = (float *)xmalloc(sizeof(float) * 3u * (size_t)(grid + 1) * (size_t)(grid + 1));
    mesh_nrm = (float *)xmalloc(sizeof(float) * 3u * (size_t)(grid + 1) * (size_t)(grid + 1));
    for (j = 0; j <= grid; j++)
        for (i = 0; i <= grid; i++) {
            float u = (float)i / (float)grid, v = (float)j / (float)grid;
            float x = -0.9f + 1.8f * u, y = -0.9f + 1.8f * v;
            float k = 3.0f * BENCH_PI;
            float z = 0.08f * sinf(k * u) * cosf(k * v);
            float dzdx = 0.08f * k * cosf(k * u) * cosf(k * v) / 1.8f;
            float dzdy = -0.08f * k * sinf(k * u) * sinf(k * v) / 1.8f;
            float len = sqrtf(dzdx * dzdx + dzdy * dzdy + 1.0f);
            size_t o = 3u * ((size_t)j * (size_t)(grid + 1) + (size_t)i);
            mesh_pos[o] = x; mesh_pos[o + 1] = y; mesh_pos[o + 2] = z;
            mesh_nrm[o] = -dzdx / len; mesh_nrm[o + 1] = -dzdy / len; mesh_nrm[o + 2] = 1.0f / len;
        }
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-1.0, 1.0, -1.0, 1.0, -1.0, 1.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHTING);
    lightv(GL_LIGHT0, GL_POSITION, -0.4f, 0.5f, 1.0f, 0.0f);
    glEnable(GL_LIGHT0);
    matv(GL_FRONT, GL_DIFFUSE, 0.3f, 0.55f, 0.8f, 1.0f);
    matv(GL_FRONT, GL_SPECULAR, 0.6f, 0.6f, 0.6f, 1.0f);
    glMaterialf(GL_FRONT, GL_SHININESS, 32.0f);
    printf("triangles %ld\n", 2L * grid * grid);
}

static void mesh_draw(void)
{
    int i, j;
    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    for (j = 0; j < grid; j++) {
        const float *p0 = mesh_pos + 3u * (size_t)j * (size_t)(grid + 1);
        const float *n0 = mesh_nrm + 3u * (size_t)j * (size_t)(grid + 1);
        const float *p1 = p0 + 3 * (grid + 1), *n1 = n0 + 3 * (grid + 1);
        glBegin(GL_TRIANGLE_STRIP);
        for (i = 0; i <= grid; i++) {
            glNormal3fv(n1 + 3 * i);
            glVertex3fv(p1 + 3 * i);
            glNormal3fv(n0 + 3 * i);
            glVertex3fv(p0 + 3 * i);
        }
        glEnd();
    }
}

/* ---- clear: the fixed cost ---- */
static void clear_setup(void) { glEnable(GL_DEPTH_TEST); }
static void clear_draw(void)
{
    glClearColor(0.1f, 0.2f, 0.3f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
}

/* ---- call costs: points outside the view volume ---- */
static float *point_pos;
static void calls_setup(void)
{
    long i;
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    point_pos = (float *)xmalloc(sizeof(float) * 3u * (size_t)count);
    for (i = 0; i < count; i++) {
        point_pos[3 * i] = 3.0f + (float)(i & 1023) * 0.001f;
        point_pos[3 * i + 1] = (float)(i & 255) * 0.002f;
        point_pos[3 * i + 2] = 0.0f;
    }
    if (strcmp(mode, "drawarrays") == 0) {
        glEnableClientState(GL_VERTEX_ARRAY);
        glVertexPointer(3, GL_FLOAT, 0, point_pos);
    }
}

/* Time spent inside glBegin/glEnd making the calls (glEnd and glFinish excluded). */
static double calls_ms;

static void calls_draw(void)
{
    long i;
    double t0;
    if (strcmp(mode, "drawarrays") == 0) {
        glDrawArrays(GL_POINTS, 0, (GLsizei)count);
        return;
    }
    glBegin(GL_POINTS);
    t0 = now_ms();
    if (strcmp(mode, "vertex") == 0) {
        for (i = 0; i < count; i++)
            glVertex3f(3.0f + (float)(i & 1023) * 0.001f, (float)(i & 255) * 0.002f, 0.0f);
    } else if (strcmp(mode, "normal") == 0) {
        for (i = 0; i < count; i++) {
            glNormal3f((float)(i & 127) * 0.004f, 0.5f, (float)(i & 63) * 0.01f);
            glVertex3f(3.0f + (float)(i & 1023) * 0.001f, (float)(i & 255) * 0.002f, 0.0f);
        }
    } else {
        for (i = 0; i < count; i++) {
            glColor3f((float)(i & 127) * 0.004f, 0.5f, (float)(i & 63) * 0.01f);
            glVertex3f(3.0f + (float)(i & 1023) * 0.001f, (float)(i & 255) * 0.002f, 0.0f);
        }
    }
    calls_ms += now_ms() - t0;
    glEnd();
}

/* ---- leave-out: one optional feature never touched, set up then off, or on ---- */
static int is(const char *f) { return strcmp(feature, f) == 0; }

/* Sets `feature` up as `on` would, for variants off and on. */
static void feature_on(void)
{
    if (strncmp(feature, "light", 5) == 0 && feature[5] >= '2' && feature[5] <= '7' && !feature[6]) {
        GLenum l = (GLenum)(GL_LIGHT0 + (feature[5] - '0'));
        lightv(l, GL_POSITION, 0.5f, 0.4f, 1.5f, 1.0f);
        lightv(l, GL_DIFFUSE, 0.3f, 0.2f, 0.4f, 1.0f);
        lightv(l, GL_SPECULAR, 0.5f, 0.5f, 0.5f, 1.0f);
        glLightf(l, GL_LINEAR_ATTENUATION, 0.2f);
        glLightf(l, GL_SPOT_CUTOFF, 60.0f);
        glEnable(l);
    } else if (is("specular")) {
        matv(GL_FRONT_AND_BACK, GL_SPECULAR, 0.6f, 0.6f, 0.6f, 1.0f);
        glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 30.0f);
    } else if (is("attenuation")) {
        glLightf(GL_LIGHT1, GL_CONSTANT_ATTENUATION, 1.5f);
        glLightf(GL_LIGHT1, GL_LINEAR_ATTENUATION, 0.3f);
        glLightf(GL_LIGHT1, GL_QUADRATIC_ATTENUATION, 0.1f);
    } else if (is("spot")) {
        lightv(GL_LIGHT1, GL_SPOT_DIRECTION, -0.5f, -0.3f, -1.0f, 0.0f);
        glLightf(GL_LIGHT1, GL_SPOT_EXPONENT, 8.0f);
        glLightf(GL_LIGHT1, GL_SPOT_CUTOFF, 50.0f);
    } else if (is("local_viewer")) {
        glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, GL_TRUE);
    } else if (is("two_side")) {
        glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
    } else if (is("color_material")) {
        glColorMaterial(GL_FRONT, GL_DIFFUSE);
        glEnable(GL_COLOR_MATERIAL);
    } else if (is("normalize")) {
        glEnable(GL_NORMALIZE);
    } else if (is("depth_test")) {
        glDepthFunc(GL_LEQUAL);
        glEnable(GL_DEPTH_TEST);
    } else if (is("depth_write")) {
        glDepthFunc(GL_ALWAYS);
        glEnable(GL_DEPTH_TEST);
    } else if (is("blend")) {
        glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
        glEnable(GL_BLEND);
    } else if (is("alpha_test")) {
        glAlphaFunc(GL_GREATER, 0.25f);
        glEnable(GL_ALPHA_TEST);
    } else if (is("fog")) {
        GLfloat c[4] = {0.5f, 0.5f, 0.6f, 1.0f};
        glFogi(GL_FOG_MODE, GL_LINEAR);
        glFogf(GL_FOG_START, 0.0f);
        glFogf(GL_FOG_END, 4.0f);
        glFogfv(GL_FOG_COLOR, c);
        glEnable(GL_FOG);
    } else if (is("scissor")) {
        glScissor(16, 16, size - 32, size - 32);
        glEnable(GL_SCISSOR_TEST);
    } else if (is("stencil")) {
        glStencilFunc(GL_ALWAYS, 1, 0xff);
        glStencilOp(GL_KEEP, GL_KEEP, GL_REPLACE);
        glEnable(GL_STENCIL_TEST);
    } else if (is("color_mask")) {
        glColorMask(GL_TRUE, GL_TRUE, GL_FALSE, GL_TRUE);
    } else {
        fprintf(stderr, "bench: unknown feature '%s'\n", feature);
        exit(1);
    }
}

/* Switches `feature` off again after feature_on(), leaving its other parameters set. */
static void feature_off(void)
{
    if (strncmp(feature, "light", 5) == 0)
        glDisable((GLenum)(GL_LIGHT0 + (feature[5] - '0')));
    else if (is("specular"))
        matv(GL_FRONT_AND_BACK, GL_SPECULAR, 0.0f, 0.0f, 0.0f, 1.0f);
    else if (is("attenuation")) {
        glLightf(GL_LIGHT1, GL_CONSTANT_ATTENUATION, 1.0f);
        glLightf(GL_LIGHT1, GL_LINEAR_ATTENUATION, 0.0f);
        glLightf(GL_LIGHT1, GL_QUADRATIC_ATTENUATION, 0.0f);
    } else if (is("spot"))
        glLightf(GL_LIGHT1, GL_SPOT_CUTOFF, 180.0f);
    else if (is("local_viewer"))
        glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, GL_FALSE);
    else if (is("two_side"))
        glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_FALSE);
    else if (is("color_material")) {
        /* While enabled, the material diffuse tracked the current colour; put it back. */
        glDisable(GL_COLOR_MATERIAL);
        matv(GL_FRONT_AND_BACK, GL_DIFFUSE, 0.3f, 0.5f, 0.7f, 0.8f);
    }
    else if (is("normalize"))
        glDisable(GL_NORMALIZE);
    else if (is("depth_test"))
        glDisable(GL_DEPTH_TEST);
    else if (is("depth_write"))
        glDepthMask(GL_FALSE); /* test on with GL_ALWAYS and no writes: no effect at all */
    else if (is("blend"))
        glDisable(GL_BLEND);
    else if (is("alpha_test"))
        glDisable(GL_ALPHA_TEST);
    else if (is("fog"))
        glDisable(GL_FOG);
    else if (is("scissor"))
        glDisable(GL_SCISSOR_TEST);
    else if (is("stencil"))
        glDisable(GL_STENCIL_TEST);
    else if (is("color_mask"))
        glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
}

static void leaveout_setup(void)
{
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-0.5, 0.5, -0.5, 0.5, 1.0, 6.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glEnable(GL_CULL_FACE);
    glEnable(GL_LIGHTING);
    lightv(GL_LIGHT0, GL_POSITION, -0.4f, 0.6f, 1.0f, 0.0f);
    lightv(GL_LIGHT0, GL_DIFFUSE, 0.6f, 0.6f, 0.6f, 1.0f);
    glEnable(GL_LIGHT0);
    lightv(GL_LIGHT1, GL_POSITION, 1.0f, -0.5f, 0.5f, 1.0f);
    lightv(GL_LIGHT1, GL_DIFFUSE, 0.5f, 0.35f, 0.2f, 1.0f);
    lightv(GL_LIGHT1, GL_SPECULAR, 0.8f, 0.7f, 0.5f, 1.0f);
    glEnable(GL_LIGHT1);
    matv(GL_FRONT_AND_BACK, GL_AMBIENT, 0.3f, 0.4f, 0.5f, 1.0f);
    matv(GL_FRONT_AND_BACK, GL_DIFFUSE, 0.3f, 0.5f, 0.7f, 0.8f);
    if (strcmp(variant, "never") != 0)
        feature_on();
    if (strcmp(variant, "off") == 0)
        feature_off();
}

static void leaveout_draw(void)
{
    int q, i, j;
    const int slices = 64, stacks = 32;
    glClearColor(0.05f, 0.05f, 0.1f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
    glLoadIdentity();
    glTranslatef(0.0f, 0.0f, -3.0f);
    glBegin(GL_QUADS);
    for (q = 0; q < 4; q++) {
        float z = -0.9f + 0.2f * (float)q, o = 0.08f * (float)q;
        glColor3f(0.9f - 0.2f * (float)q, 0.3f + 0.15f * (float)q, 0.5f);
        glNormal3f(-0.2f, -0.2f, 0.96f); glVertex3f(-1.4f + o, -1.4f + o, z);
        glNormal3f(0.2f, -0.2f, 0.96f); glVertex3f(1.4f - o, -1.4f + o, z);
        glNormal3f(0.2f, 0.2f, 0.96f); glVertex3f(1.4f - o, 1.4f - o, z);
        glNormal3f(-0.2f, 0.2f, 0.96f); glVertex3f(-1.4f + o, 1.4f - o, z);
    }
    glEnd();
    for (i = 0; i < stacks; i++) {
        glBegin(GL_TRIANGLE_STRIP);
        for (j = 0; j <= slices; j++) {
            int k;
            for (k = 1; k >= 0; k--) {
                float lat = -0.5f * BENCH_PI + BENCH_PI * (float)(i + k) / (float)stacks;
                float lon = 2.0f * BENCH_PI * (float)(j % slices) / (float)slices;
                float nx = cosf(lat) * sinf(lon), ny = sinf(lat), nz = cosf(lat) * cosf(lon);
                glColor3f(0.5f + 0.5f * nx, 0.5f + 0.5f * ny, 0.5f + 0.5f * nz);
                glNormal3f(nx, ny, nz);
                glVertex3f(0.8f * nx, 0.8f * ny, 0.8f * nz);
            }
        }
        glEnd();
    }
}

/* One frame: the unit that callgrind counts (--toggle-collect=bench_frame). */
static void (*frame_draw)(void);
__attribute__((noinline)) void bench_frame(void);
__attribute__((noinline)) void bench_frame(void)
{
    frame_draw();
    glFinish();
}

static int write_pam(const char *path, const unsigned char *buf, int w, int h)
{
    FILE *f = fopen(path, "wb");
    int y;
    if (!f)
        return 0;
    fprintf(f, "P7\nWIDTH %d\nHEIGHT %d\nDEPTH 4\nMAXVAL 255\nTUPLTYPE RGB_ALPHA\nENDHDR\n", w, h);
    for (y = h - 1; y >= 0; y--)
        if (fwrite(buf + (size_t)y * (size_t)w * 4u, 4u, (size_t)w, f) != (size_t)w) {
            fclose(f);
            return 0;
        }
    return fclose(f) == 0;
}

static long arg_long(const char *flag, const char *v, long lo, long hi)
{
    char *end = NULL;
    long n = strtol(v, &end, 10);
    if (!end || *end || n < lo || n > hi) {
        fprintf(stderr, "bench: bad %s value '%s'\n", flag, v);
        exit(1);
    }
    return n;
}

int main(int argc, char **argv)
{
    int frames = 1, i, f;
    const char *out = NULL;
    void (*setup)(void), (*draw)(void);
    OSMesaContext ctx;
    unsigned char *buf;
    const GLubyte *renderer;
    double t0, t1, min_frame = 0.0;
    GLenum err;

    if (argc < 2) {
        fprintf(stderr, "usage: %s mesh|clear|vertex|normal|color|drawarrays|leaveout [options]\n",
                argv[0]);
        return 1;
    }
    mode = argv[1];
    for (i = 2; i < argc; i++) {
        if (i + 1 >= argc) {
            fprintf(stderr, "bench: %s needs a value\n", argv[i]);
            return 1;
        }
        if (strcmp(argv[i], "--frames") == 0)
            frames = (int)arg_long("--frames", argv[++i], 1, 1000000);
        else if (strcmp(argv[i], "--out") == 0)
            out = argv[++i];
        else if (strcmp(argv[i], "--size") == 0)
            size = (int)arg_long("--size", argv[++i], 1, 4096);
        else if (strcmp(argv[i], "--triangles") == 0)
            triangles = arg_long("--triangles", argv[++i], 2, 16000000);
        else if (strcmp(argv[i], "--count") == 0)
            count = arg_long("--count", argv[++i], 1, 100000000);
        else if (strcmp(argv[i], "--feature") == 0)
            feature = argv[++i];
        else if (strcmp(argv[i], "--variant") == 0)
            variant = argv[++i];
        else {
            fprintf(stderr, "bench: unknown argument '%s'\n", argv[i]);
            return 1;
        }
    }
    if (strcmp(mode, "mesh") == 0) {
        setup = mesh_setup;
        draw = mesh_draw;
    } else if (strcmp(mode, "clear") == 0) {
        setup = clear_setup;
        draw = clear_draw;
    } else if (strcmp(mode, "vertex") == 0 || strcmp(mode, "normal") == 0 ||
               strcmp(mode, "color") == 0 || strcmp(mode, "drawarrays") == 0) {
        setup = calls_setup;
        draw = calls_draw;
    } else if (strcmp(mode, "leaveout") == 0) {
        if (strcmp(variant, "never") && strcmp(variant, "off") && strcmp(variant, "on")) {
            fprintf(stderr, "bench: bad --variant '%s'\n", variant);
            return 1;
        }
        setup = leaveout_setup;
        draw = leaveout_draw;
    } else {
        fprintf(stderr, "bench: unknown mode '%s'\n", mode);
        return 1;
    }

    ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, NULL);
    buf = (unsigned char *)calloc((size_t)size * (size_t)size, 4u);
    if (!ctx || !buf || !OSMesaMakeCurrent(ctx, buf, GL_UNSIGNED_BYTE, size, size)) {
        fprintf(stderr, "bench: context creation failed\n");
        return 1;
    }
    renderer = glGetString(GL_RENDERER);
    setup();
    frame_draw = draw;
    bench_frame(); /* warm-up frame (llvmpipe compiles its shaders on first use) */
    calls_ms = 0.0;
    t0 = now_ms();
    for (f = 0; f < frames; f++) {
        double s = now_ms();
        bench_frame();
        s = now_ms() - s;
        if (f == 0 || s < min_frame)
            min_frame = s;
    }
    t1 = now_ms();
    err = glGetError();
    printf("renderer %s\n", renderer ? (const char *)renderer : "(null)");
    printf("gl_error 0x%04x\n", (unsigned int)err);
    printf("frames %d\n", frames);
    printf("ms_per_frame %.6f\n", (t1 - t0) / (double)frames);
    printf("min_frame_ms %.6f\n", min_frame);
    if (draw == calls_draw)
        printf("calls_ms_per_frame %.6f\n", calls_ms / (double)frames);
    fflush(stdout);
    if (out && !write_pam(out, buf, size, size)) {
        fprintf(stderr, "bench: cannot write %s\n", out);
        return 1;
    }
    OSMesaDestroyContext(ctx);
    free(buf);
    return 0;
}

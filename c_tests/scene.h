/*
 * scene.h - common driver for fixedgl differential scenes (header-only, defines main).
 *
 * A scene file looks like this:
 *
 *     /-* fixedgl-scene: size 256x256 budget_gt1_pct 0.02 *-/
 *     /-* What the scene covers, in a sentence. *-/
 *     #define SCENE_WIDTH 256
 *     #define SCENE_HEIGHT 256
 *     #include "../scene.h"
 *     static void setup(void) { ... }   (called once, after MakeCurrent)
 *     static void draw(void) { ... }    (called per frame; must clear and draw everything)
 *
 * The metadata line is read by the harness (src/bin/fixedgl-report): "size WxH" must
 * match SCENE_WIDTH x SCENE_HEIGHT, "budget_gt1_pct P" is the largest allowed percentage
 * of pixels with any channel off by more than 1 against Mesa llvmpipe. A budget other than
 * 0.02 needs a comment line containing "budget_reason:" explaining why.
 *
 * Optional macros (define before including): SCENE_DEPTH_BITS (default 24),
 * SCENE_STENCIL_BITS (default 8), SCENE_ACCUM_BITS (default 0).
 *
 * draw() must produce the same image on every frame (the final image must not depend on
 * --frames); it may use scene_frame (0-based index of the current frame) only for work
 * that does not change the result.
 *
 * Command line:  SCENE [--frames N] [--out FILE]
 *   --frames N   number of frames to draw (default 1, N >= 1)
 *   --out FILE   write the final user buffer to FILE (see format below)
 *
 * Standard output (one "key value" pair per line):
 *   renderer <GL_RENDERER string>
 *   gl_error 0x<hex>          first glGetError() after the last frame (0x0000 = none)
 *   frames <N>
 *   ms_per_frame <float>      wall time of the frame loop only (draw + glFinish per frame),
 *                             CLOCK_MONOTONIC, divided by N; excludes process start, context
 *                             creation, setup(), one untimed warm-up frame drawn before the
 *                             N timed ones, and writing the output file
 *
 * Output file format: binary PAM (netpbm "P7"), 8 bits per channel, RGBA:
 *   "P7\nWIDTH w\nHEIGHT h\nDEPTH 4\nMAXVAL 255\nTUPLTYPE RGB_ALPHA\nENDHDR\n"
 * followed by w*h*4 bytes R,G,B,A. As in every PAM file the first stored row is the TOP
 * row of the image, so the file holds the OSMesa user buffer (OSMESA_Y_UP = 1, row 0 =
 * bottom) with its rows written in reverse order (buffer row h-1 first); bytes within a
 * row are unchanged.
 *
 * Exit status: 0 on success; 1 on bad arguments, allocation failure, context creation or
 * OSMesaMakeCurrent failure, or failure to write the output file.
 */
#ifndef FIXEDGL_SCENE_H
#define FIXEDGL_SCENE_H

#define _POSIX_C_SOURCE 199309L
#include <GL/gl.h>
#include <GL/osmesa.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#if !defined(SCENE_WIDTH) || !defined(SCENE_HEIGHT)
#error "define SCENE_WIDTH and SCENE_HEIGHT before including scene.h"
#endif
#ifndef SCENE_DEPTH_BITS
#define SCENE_DEPTH_BITS 24
#endif
#ifndef SCENE_STENCIL_BITS
#define SCENE_STENCIL_BITS 8
#endif
#ifndef SCENE_ACCUM_BITS
#define SCENE_ACCUM_BITS 0
#endif

static void setup(void);
static void draw(void);

/* Index of the frame being drawn (0-based). */
static int scene_frame;

/* Small deterministic LCG (Numerical Recipes constants); never use rand() in scenes. */
static unsigned int scene_lcg_state = 12345u;
static inline void scene_srand(unsigned int seed) { scene_lcg_state = seed; }
static inline unsigned int scene_rand_u32(void)
{
    scene_lcg_state = scene_lcg_state * 1664525u + 1013904223u;
    return scene_lcg_state;
}
/* Uniform float in [0,1), 24 bits, exact in float. */
static inline float scene_randf(void) { return (float)(scene_rand_u32() >> 8) / 16777216.0f; }

/* A deterministic, well-spread colour for index i (as bytes). */
static inline void scene_color_ub(unsigned int i)
{
    glColor3ub((GLubyte)((i * 97u + 40u) & 255u), (GLubyte)((i * 57u + 180u) & 255u),
               (GLubyte)((i * 151u + 90u) & 255u));
}

static inline double scene_now_ms(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec * 1000.0 + (double)ts.tv_nsec / 1.0e6;
}

static inline int scene_write_pam(const char *path, const unsigned char *buf, int w, int h)
{
    FILE *f = fopen(path, "wb");
    int y;
    if (!f) {
        fprintf(stderr, "scene: cannot open %s for writing\n", path);
        return 0;
    }
    fprintf(f, "P7\nWIDTH %d\nHEIGHT %d\nDEPTH 4\nMAXVAL 255\nTUPLTYPE RGB_ALPHA\nENDHDR\n", w, h);
    for (y = h - 1; y >= 0; y--) {
        if (fwrite(buf + (size_t)y * (size_t)w * 4u, 4u, (size_t)w, f) != (size_t)w) {
            fclose(f);
            fprintf(stderr, "scene: short write to %s\n", path);
            return 0;
        }
    }
    if (fclose(f) != 0) {
        fprintf(stderr, "scene: error closing %s\n", path);
        return 0;
    }
    return 1;
}

int main(int argc, char **argv)
{
    int frames = 1;
    const char *out = NULL;
    int i;
    OSMesaContext ctx;
    unsigned char *buf;
    double t0, t1;
    const GLubyte *renderer;
    GLenum err;

    for (i = 1; i < argc; i++) {
        if (strcmp(argv[i], "--frames") == 0 && i + 1 < argc) {
            char *end = NULL;
            long v = strtol(argv[++i], &end, 10);
            if (!end || *end != '\0' || v < 1 || v > 1000000) {
                fprintf(stderr, "scene: bad --frames value '%s'\n", argv[i]);
                return 1;
            }
            frames = (int)v;
        } else if (strcmp(argv[i], "--out") == 0 && i + 1 < argc) {
            out = argv[++i];
        } else {
            fprintf(stderr, "usage: %s [--frames N] [--out FILE]\n", argv[0]);
            return 1;
        }
    }

    ctx = OSMesaCreateContextExt(OSMESA_RGBA, SCENE_DEPTH_BITS, SCENE_STENCIL_BITS,
                                 SCENE_ACCUM_BITS, NULL);
    if (!ctx) {
        fprintf(stderr, "scene: OSMesaCreateContextExt failed\n");
        return 1;
    }
    buf = (unsigned char *)calloc((size_t)SCENE_WIDTH * (size_t)SCENE_HEIGHT, 4u);
    if (!buf) {
        fprintf(stderr, "scene: out of memory\n");
        OSMesaDestroyContext(ctx);
        return 1;
    }
    if (!OSMesaMakeCurrent(ctx, buf, GL_UNSIGNED_BYTE, SCENE_WIDTH, SCENE_HEIGHT)) {
        fprintf(stderr, "scene: OSMesaMakeCurrent failed\n");
        free(buf);
        OSMesaDestroyContext(ctx);
        return 1;
    }
    renderer = glGetString(GL_RENDERER);

    setup();

    /* One untimed warm-up frame, so that one-time costs (llvmpipe compiles its shaders on
     * first use) do not count as per-frame time. */
    scene_frame = 0;
    draw();
    glFinish();

    t0 = scene_now_ms();
    for (scene_frame = 0; scene_frame < frames; scene_frame++) {
        draw();
        glFinish();
    }
    t1 = scene_now_ms();

    err = glGetError();
    printf("renderer %s\n", renderer ? (const char *)renderer : "(null)");
    printf("gl_error 0x%04x\n", (unsigned int)err);
    printf("frames %d\n", frames);
    printf("ms_per_frame %.6f\n", (t1 - t0) / (double)frames);
    fflush(stdout);

    if (out && !scene_write_pam(out, buf, SCENE_WIDTH, SCENE_HEIGHT)) {
        free(buf);
        OSMesaDestroyContext(ctx);
        return 1;
    }
    OSMesaDestroyContext(ctx);
    free(buf);
    return 0;
}

#endif /* FIXEDGL_SCENE_H */

/* The user's buffer across frames, rebinds and frees, for an OSMESA_RGBA context, which draws
 * in the buffer itself from its first glFinish on: each glFinish leaves the frame in the
 * buffer bound at that time; what the program writes into its buffer between frames is
 * cleared over by the next frame; a buffer freed before the next OSMesaMakeCurrent (or before
 * unbinding) is never touched again. Run under valgrind and AddressSanitizer by
 * `make sanitize`, which fail on any access to a freed buffer. The pixel checks also hold on
 * Mesa's OSMesa, which copies its own buffer at each glFinish. */
#include <GL/gl.h>
#include <GL/osmesa.h>
#include <stdlib.h>
#include <string.h>

#include "check.h"

#define W 64
#define H 48

/* Clear to (red, 0, 1, 1), then a yellow triangle over the bottom-left corner. */
static void draw(float red)
{
    glClearColor(red, 0.0f, 1.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glBegin(GL_TRIANGLES);
    glColor3f(1.0f, 1.0f, 0.0f);
    glVertex2f(-1.0f, -1.0f);
    glVertex2f(0.0f, -1.0f);
    glVertex2f(-1.0f, 0.0f);
    glEnd();
}

static int pixel_is(const unsigned char *buffer, int x, int y, unsigned char r, unsigned char g,
                    unsigned char b, unsigned char a)
{
    const unsigned char *p = buffer + ((size_t)y * W + (size_t)x) * 4;
    return p[0] == r && p[1] == g && p[2] == b && p[3] == a;
}

/* The frame of draw(red) is in `buffer`, rows bottom first: every pixel but the triangle's
 * holds the clear colour. */
static int holds_frame(const unsigned char *buffer, float red)
{
    unsigned char r = red > 0.5f ? 255 : 0;
    int x, y;
    if (!pixel_is(buffer, 2, 2, 255, 255, 0, 255))
        return 0;
    for (y = H / 2 + 1; y < H; y++)
        for (x = 0; x < W; x++)
            if (!pixel_is(buffer, x, y, r, 0, 255, 255))
                return 0;
    return 1;
}

static unsigned char *new_buffer(void)
{
    unsigned char *buffer = malloc((size_t)W * H * 4);
    if (buffer)
        memset(buffer, 0x5a, (size_t)W * H * 4);
    return buffer;
}

int main(void)
{
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 16, 0, 0, NULL);
    unsigned char *a = new_buffer(), *b = new_buffer(), *c = new_buffer();
    CHECK(ctx != NULL && a != NULL && b != NULL && c != NULL);
    if (!ctx || !a || !b || !c)
        return check_summary();

    /* Two frames into `a`: the first glFinish copies, the second draws in place. */
    CHECK(OSMesaMakeCurrent(ctx, a, GL_UNSIGNED_BYTE, W, H));
    draw(0.0f);
    glFinish();
    CHECK(holds_frame(a, 0.0f));
    draw(1.0f);
    glFinish();
    CHECK(holds_frame(a, 1.0f));

    /* The program writes over its buffer between frames; the next frame clears over it. */
    memset(a, 0x11, (size_t)W * H * 4);
    draw(1.0f);
    glFinish();
    CHECK(holds_frame(a, 1.0f));

    /* `a` is freed before `b` is bound: the next frames go to `b` alone. */
    free(a);
    CHECK(OSMesaMakeCurrent(ctx, b, GL_UNSIGNED_BYTE, W, H));
    draw(0.0f);
    glFinish();
    CHECK(holds_frame(b, 0.0f));

    /* Drawn for `b`, not finished, then `b` is freed and `c` bound: the work goes to `c`. */
    draw(1.0f);
    free(b);
    CHECK(OSMesaMakeCurrent(ctx, c, GL_UNSIGNED_BYTE, W, H));
    glFinish();
    CHECK(holds_frame(c, 1.0f));

    /* Drawn for `c`, not finished, then `c` is freed before unbinding and destroying. */
    draw(0.0f);
    free(c);
    CHECK(OSMesaMakeCurrent(NULL, NULL, GL_UNSIGNED_BYTE, 0, 0));
    OSMesaDestroyContext(ctx);
    CHECK(glGetError() == GL_NO_ERROR);
    return check_summary();
}

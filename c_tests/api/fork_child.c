/* fork after drawing: a context whose frames went to its draw thread keeps drawing in a
 * forked child (which has no such thread) with the parent's pixels, and the parent carries
 * on. Before the fix the child's first glClear went to the missing thread and its glFinish
 * waited for ever; alarm() in both turns such a hang into a failure. The child reports
 * through a pipe and then ends by SIGKILL: what the vanished thread owned (its stack's
 * buffers, the runtime's record of it) cannot be freed in the child, and valgrind's or
 * LeakSanitizer's check at a normal exit would count it as leaked. */
#define _POSIX_C_SOURCE 200809L
#include <GL/gl.h>
#include <GL/osmesa.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include "check.h"

#define W 128
#define H 128

/* A lit frame with enough vertex work to go to the draw thread. */
static void frame(void)
{
    glClear(GL_COLOR_BUFFER_BIT);
    for (int s = 0; s < 40; s++) {
        glBegin(GL_TRIANGLE_STRIP);
        for (int i = 0; i < 80; i++) {
            glNormal3f(0.1f * (float)(i % 5), 0.3f, 1.0f);
            glVertex3f(-0.9f + 0.0225f * (float)(i / 2), -0.9f + 0.045f * (float)s + 0.04f * (float)(i % 2), 0.0f);
        }
        glEnd();
    }
    glFinish();
}

static unsigned long sum(const unsigned char *pixels)
{
    unsigned long total = 0;
    for (int i = 0; i < W * H * 4; i++)
        total += pixels[i];
    return total;
}

int main(void)
{
    static unsigned char pixels[W * H * 4];
    alarm(60);
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 16, 0, 0, NULL);
    CHECK(ctx != NULL);
    CHECK(OSMesaMakeCurrent(ctx, pixels, GL_UNSIGNED_BYTE, W, H));
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    for (int i = 0; i < 4; i++)
        frame();
    unsigned long parent_sum = sum(pixels);
    CHECK(parent_sum > 0);
    int report[2];
    CHECK(pipe(report) == 0);
    pid_t child = fork();
    CHECK(child >= 0);
    if (child == 0) {
        alarm(30); /* (alarms are not inherited) */
        for (int i = 0; i < 4; i++)
            frame();
        char same = sum(pixels) == parent_sum && glGetError() == GL_NO_ERROR ? 'y' : 'n';
        OSMesaDestroyContext(ctx);
        if (write(report[1], &same, 1) != 1)
            _exit(1);
        raise(SIGKILL);
    }
    close(report[1]);
    char verdict = 0;
    CHECK(read(report[0], &verdict, 1) == 1);
    CHECK(verdict == 'y');
    int status = 0;
    CHECK(waitpid(child, &status, 0) == child);
    CHECK(WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL);
    frame();
    CHECK(sum(pixels) == parent_sum);
    CHECK_ERROR(GL_NO_ERROR);
    OSMesaDestroyContext(ctx);
    return check_summary();
}

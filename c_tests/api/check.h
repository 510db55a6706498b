/* Tiny assertion helpers for the C API tests: count checks, report failures with their line,
 * and print the closing "N passed, M failed" line. */
#ifndef FIXEDGL_CHECK_H
#define FIXEDGL_CHECK_H

#include <stdio.h>

static int checks_passed;
static int checks_failed;

#define CHECK(cond)                                                              \
    do {                                                                         \
        if (cond) {                                                              \
            checks_passed++;                                                     \
        } else {                                                                 \
            checks_failed++;                                                     \
            fprintf(stderr, "%s:%d: check failed: %s\n", __FILE__, __LINE__, #cond); \
        }                                                                        \
    } while (0)

/* The next glGetError must be `expected`, and the one after it GL_NO_ERROR. */
#define CHECK_ERROR(expected)                                                    \
    do {                                                                         \
        GLenum got_ = glGetError();                                              \
        if (got_ == (GLenum)(expected) && glGetError() == GL_NO_ERROR) {         \
            checks_passed++;                                                     \
        } else {                                                                 \
            checks_failed++;                                                     \
            fprintf(stderr, "%s:%d: expected GL error 0x%04x, got 0x%04x\n", __FILE__, \
                    __LINE__, (unsigned)(expected), (unsigned)got_);             \
        }                                                                        \
    } while (0)

static int check_summary(void)
{
    printf("%d passed, %d failed\n", checks_passed, checks_failed);
    return checks_failed == 0 ? 0 : 1;
}

#endif

/* The C tests' shared checks: counters, CHECK, EXPECT_STATUS and the
 * closing "N passed, N failed" line. Include once per test program. */
#ifndef POSEWARP_TEST_CHECK_H
#define POSEWARP_TEST_CHECK_H

#include "posewarp.h"

#include <stdio.h>
#include <string.h>

static int passed, failed;

/* A condition that must hold; on failure prints it with the last error. */
#define CHECK(cond)                                                                       \
    do {                                                                                  \
        if (cond) {                                                                       \
            passed++;                                                                     \
        } else {                                                                          \
            char m_[512];                                                                 \
            pw_last_error(m_, sizeof m_);                                                 \
            failed++;                                                                     \
            fprintf(stderr, "%s:%d: CHECK failed: %s (last error: %s)\n", __FILE__, __LINE__, #cond, m_); \
        }                                                                                 \
    } while (0)

/* A call must fail with `want` and leave a message naming the function. */
#define EXPECT_STATUS(call, want, fname)                                       \
    do {                                                                       \
        pw_status got_ = (call);                                               \
        char msg_[512];                                                        \
        pw_last_error(msg_, sizeof msg_);                                      \
        if (got_ == (want) && strstr(msg_, fname) != NULL) {                   \
            passed++;                                                          \
        } else {                                                               \
            failed++;                                                          \
            fprintf(stderr, "%s:%d: %s gave %s (%s), wanted %s\n", __FILE__,   \
                    __LINE__, #call, pw_status_name(got_), msg_,               \
                    pw_status_name(want));                                     \
        }                                                                      \
    } while (0)

/* Prints the closing line ctest's log shows and returns the exit code. */
static int check_summary(const char *name) {
    printf("%s: %d passed, %d failed\n", name, passed, failed);
    return failed == 0 ? 0 : 1;
}

#endif

/* harness.h — the smallest test harness that does the job.
 *
 * Each tests/test_*.c is its own program. It keeps a struct tally, calls its
 * test functions, and ends with tally_report(), which prints
 * "SUITE: N passed, N failed" for tests/run.sh to add up. */
#ifndef PRV_TEST_HARNESS_H
#define PRV_TEST_HARNESS_H

#include <math.h>
#include <stdio.h>

struct tally {
    int passed;
    int failed;
};

#define CHECK(t, cond, ...)                                              \
    do {                                                                 \
        if (cond) {                                                      \
            (t)->passed++;                                               \
        } else {                                                         \
            (t)->failed++;                                               \
            fprintf(stderr, "FAIL %s:%d: %s: ", __FILE__, __LINE__, #cond); \
            fprintf(stderr, __VA_ARGS__);                                \
            fputc('\n', stderr);                                         \
        }                                                                \
    } while (0)

/* |got - want| <= tol, with both values in the failure message. */
#define CHECK_NEAR(t, got, want, tol, what)                              \
    do {                                                                 \
        double got_ = (got), want_ = (want), tol_ = (tol);               \
        CHECK(t, fabs(got_ - want_) <= tol_,                             \
              "%s: got %.10g, want %.10g (tol %.3g)", what, got_, want_, tol_); \
    } while (0)

/* Relative closeness: |got - want| <= rel * |want|. */
#define CHECK_REL(t, got, want, rel, what)                               \
    do {                                                                 \
        double w_ = (want);                                              \
        CHECK_NEAR(t, got, w_, (rel) * fabs(w_), what);                  \
    } while (0)

static inline int tally_report(const struct tally *t, const char *suite)
{
    printf("%s: %d passed, %d failed\n", suite, t->passed, t->failed);
    return t->failed ? 1 : 0;
}

#endif

/* claim.h — statements about run measures, parsed and checked.
 *
 * A claim is one line of text in one of four forms:
 *
 *   A ~ V +- TOL      value: met when |A − V| <= TOL       (TOL > 0; "±" too)
 *   A in LO .. HI     range: met when LO <= A <= HI        (LO < HI)
 *   A > B             trend: met when A − B > 0
 *   A < B             trend: met when B − A > 0
 *
 * A and B are operands: a number, or NAME.KEY, a measure KEY of the run or
 * case NAME. NAME may itself hold dots ("clearance-100bar-h-0.04mm"); the
 * operand is split at the first dot that is followed by a letter or '_', so
 * KEY starts with a letter and may be a path ("solver.steps"). V, TOL, LO and
 * HI are numbers. Tokens are separated by blanks.
 *
 * Values come from a caller's lookup. A value that does not exist (NaN, e.g.
 * a settling time that was never reached) makes the claim not met. The
 * semantics and the misfit are those of the calibration targets
 * (analysis/calibrate.c), so that both can share this module. */
#ifndef PRV_CLAIM_H
#define PRV_CLAIM_H

#include <stddef.h>

#define CLAIM_NAME_MAX 128
#define CLAIM_KEY_MAX 64
#define CLAIM_NAN_MISFIT 100.0 /* a value that does not exist: ten tolerances off */

enum claim_kind { CLAIM_VALUE, CLAIM_RANGE, CLAIM_GREATER, CLAIM_LESS };

struct claim_operand {
    int is_number;             /* 1: number holds the value */
    double number;
    char name[CLAIM_NAME_MAX]; /* otherwise NAME.KEY */
    char key[CLAIM_KEY_MAX];
};

struct claim {
    enum claim_kind kind;
    struct claim_operand lhs;
    struct claim_operand rhs;  /* trends only */
    double value, tol;         /* CLAIM_VALUE */
    double lo, hi;             /* CLAIM_RANGE */
};

/* Returns 0 and stores the value of NAME.KEY in *value (NaN when the
 * measure does not exist), or nonzero when NAME or KEY is unknown. */
typedef int (*claim_lookup_fn)(const char *name, const char *key, double *value, void *ctx);

struct claim_result {
    double a, b;    /* the operands' values; b is NaN unless a trend */
    int met;        /* 1 when the claim holds */
    double misfit;  /* the calibration's squared scaled misfit, >= 0 */
};

/* Parses TEXT. Returns 0, or -1 with a message saying what was expected. */
int claim_parse(const char *text, struct claim *c, char *err, size_t errlen);

/* Parses one operand: a number or NAME.KEY. Returns 0 or -1. */
int claim_parse_operand(const char *text, struct claim_operand *op);

/* Looks the operands up and checks the claim. Returns 0, or -1 when the
 * lookup rejects an operand (err names it). */
int claim_eval(const struct claim *c, claim_lookup_fn lookup, void *ctx,
               struct claim_result *res, char *err, size_t errlen);

/* The check on given operand values: met (0/1) in *met, the misfit returned.
 * Identical to calibrate.c's target_misfit. */
double claim_check(const struct claim *c, double a, double b, int *met);

/* The claim written back in canonical form ("a.b ~ 100 +- 20"). */
void claim_format(const struct claim *c, char *out, size_t outlen);

#endif

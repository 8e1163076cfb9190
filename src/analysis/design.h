/* design.h — the runs of a study: which values of the varied parameters
 * each run takes.
 *
 * A study varies a few parameters of a case, its keys. A key is given
 * either levels or a distribution:
 *
 *   levels        a list of values; LO .. HI in N points, evenly spaced
 *                 (linear) or evenly spaced in log (LO > 0); the end points
 *                 are LO and HI exactly;
 *   distribution  normal MEAN SD, truncated to the parameter's allowed
 *                 range; or uniform LO HI, LO < HI inside that range.
 *
 * A design turns its keys into runs:
 *
 *   grid         every combination of the keys' levels, keys in the given
 *                order, the last key varying fastest (as nested loops);
 *   monte-carlo  `runs` independent draws: key j of run i is the key's
 *                inverse CDF at the next uniform of gsl_rng mt19937 seeded
 *                with `seed` (row by row, key by key);
 *   lhs          Latin hypercube of `runs` points: per key, `runs` strata of
 *                equal probability, one point in each, the strata in a
 *                random order per key (gsl_ran_shuffle), the point uniform
 *                inside its stratum, then through the inverse CDF;
 *   sobol        the first `runs` points of GSL's Sobol sequence
 *                (gsl_qrng_sobol) in as many dimensions as there are keys,
 *                coordinate j through key j's inverse CDF. GSL's sequence
 *                has at most 40 dimensions (gsl_qrng_sobol->max_dimension):
 *                more keys are an error. The seed is not used.
 *
 * A grid needs levels for every key, the other designs a distribution for
 * every key. Outer keys take levels: their full factorial (last outer key
 * fastest) is crossed with the runs of the design, which are the same at
 * every outer point (common random numbers). Runs are ordered outer point
 * major, design run minor: run r = o * n_design_runs + i.
 *
 * The result is a matrix of SI values, one row per run in run order, one
 * column per key: the design keys in order, then the outer keys. Every value
 * lies inside its parameter's allowed range (a sample that rounding puts
 * on an open lower bound is moved just inside it). The same spec and seed
 * give the same matrix bit for bit: no global state, no clock, no threads.
 * GSL's mt19937 takes seed 0 as its default seed, 4357.
 *
 * Errors say what was expected. design_key_check leaves out the key's name,
 * so that a loader can put FILE:LINE: [section] key: in front; design_build
 * checks every key again and puts "KEY: " in front of a key's error. No I/O. */
#ifndef PRV_DESIGN_H
#define PRV_DESIGN_H

#include <stddef.h>

#include "model/params.h"

#define DESIGN_MAX_RUNS 1000000 /* runs of a study, outer points included */
#define DESIGN_MIN_MASS 1e-12   /* least probability a truncation may leave */

enum design_kind { DESIGN_GRID, DESIGN_MONTE_CARLO, DESIGN_LHS, DESIGN_SOBOL };
enum design_levels_kind { LEVELS_NONE, LEVELS_LIST, LEVELS_LINEAR, LEVELS_LOG };
enum design_dist_kind { DIST_NONE, DIST_NORMAL, DIST_UNIFORM };

struct design_levels {
    enum design_levels_kind kind;
    const double *values; /* LEVELS_LIST: n values, SI, the caller's */
    long n;               /* values in the list, or points in the range */
    double lo, hi;        /* LEVELS_LINEAR, LEVELS_LOG: the end points, SI */
};

struct design_dist {
    enum design_dist_kind kind;
    double mean, sd;      /* DIST_NORMAL, SI; truncated to the allowed range */
    double lo, hi;        /* DIST_UNIFORM, SI */
};

struct design_key {
    const struct param_def *param; /* what varies: name, unit, allowed range */
    struct design_levels levels;   /* grid and outer keys; kind LEVELS_NONE if not */
    struct design_dist dist;       /* the other designs; kind DIST_NONE if not */
};

struct design_spec {
    enum design_kind kind;
    const struct design_key *keys;  /* n_keys >= 1 */
    size_t n_keys;
    const struct design_key *outer; /* may be NULL when n_outer is 0 */
    size_t n_outer;
    long runs;                      /* monte-carlo, lhs, sobol: >= 1 */
    unsigned long seed;             /* monte-carlo, lhs */
};

struct design {
    size_t n_runs;         /* rows: n_outer_points * n_design_runs */
    size_t n_cols;         /* n_keys + n_outer */
    double *x;             /* n_runs × n_cols, row-major: x[r * n_cols + j], SI */
    size_t *outer;         /* n_runs: the outer point of run r */
    size_t n_outer_points; /* 1 when there are no outer keys */
    size_t n_design_runs;  /* runs of the design at each outer point */
};

/* The design called WORD ("grid", "monte-carlo", "lhs", "sobol"): 0 and the
 * kind in *kind, or -1 with a message listing the names. */
int design_kind_parse(const char *word, enum design_kind *kind, char *err, size_t errlen);
const char *design_kind_name(enum design_kind kind);

/* Checks one key of a design of KIND (an outer key when OUTER is 1): a
 * numeric parameter (a choice takes a list of integer values only); values
 * or a distribution but not both, the one the design needs; well formed and
 * inside the allowed range. Returns 0, or -1 with a message. */
int design_key_check(const struct design_key *k, enum design_kind kind, int outer, char *err,
                     size_t errlen);

/* The inverse CDF of a checked key's distribution at u in [0, 1]; u = 0
 * and u = 1 give the ends of its support (inside an open bound). For a
 * truncated normal x = μ + σ Φ⁻¹(Φ(a) + u (Φ(b) − Φ(a))), a and b the
 * bounds in standard units, evaluated on whichever tail (Φ or its
 * complement Q) holds the point, so a truncation far in a tail keeps full
 * precision. */
double design_quantile(const struct design_key *k, double u);

/* Key j of spec, j < n_keys + n_outer: the design keys, then the outer
 * keys, in the order of a design's columns. */
const struct design_key *design_key_at(const struct design_spec *spec, size_t j);

/* Builds the runs of spec into *d. Returns 0, or -1 with a message and *d
 * left empty (nothing to free). */
int design_build(const struct design_spec *spec, struct design *d, char *err, size_t errlen);
void design_free(struct design *d);

#endif

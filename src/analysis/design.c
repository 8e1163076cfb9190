/* design.c — grids, Monte Carlo, Latin hypercubes and Sobol points over the
 * keys of a study. */
#include "analysis/design.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <gsl/gsl_cdf.h>
#include <gsl/gsl_qrng.h>
#include <gsl/gsl_randist.h>
#include <gsl/gsl_rng.h>

#include "util/error.h"

static const char *const kind_names[] = {"grid", "monte-carlo", "lhs", "sobol"};
#define N_KINDS (sizeof kind_names / sizeof kind_names[0])

int design_kind_parse(const char *word, enum design_kind *kind, char *err, size_t errlen)
{
    for (size_t i = 0; i < N_KINDS; i++)
        if (strcmp(word, kind_names[i]) == 0) {
            *kind = (enum design_kind)i;
            return 0;
        }
    return err_set(err, errlen, "unknown design '%s': expected grid, monte-carlo, lhs or sobol",
                   word);
}

const char *design_kind_name(enum design_kind kind)
{
    return (size_t)kind < N_KINDS ? kind_names[kind] : "?";
}

/* "a grid", "an lhs": the design in a sentence. */
static const char *a_design(enum design_kind kind)
{
    return kind == DESIGN_LHS ? "an" : "a";
}

/* ---- Values and ranges ------------------------------------------------------ */

/* An SI value as the edges write it, "14 mm", into buf. */
static const char *show(const struct param_def *p, double si, char *buf, size_t len)
{
    snprintf(buf, len, "%.6g%s%s", param_display(p, si), p->unit ? " " : "",
             p->unit ? p->unit : "");
    return buf;
}

/* x moved into the allowed range: rounding at a bound, or an inverse CDF at
 * the very end of (0, 1), must not leave it. */
static double inside(const struct param_def *p, double x)
{
    x = fmin(fmax(x, p->min), p->max);
    if (p->min_open && x <= p->min)
        x = nextafter(p->min, p->max);
    return x;
}

/* Level i of n. Ranges give their end points exactly. */
static double level(const struct design_levels *lv, size_t i)
{
    if (lv->kind == LEVELS_LIST)
        return lv->values[i];
    size_t last = (size_t)lv->n - 1;
    double t = (double)i / (double)last;
    if (i == 0 || i == last)
        return i == 0 ? lv->lo : lv->hi;
    if (lv->kind == LEVELS_LOG)
        return lv->lo * pow(lv->hi / lv->lo, t);
    return lv->lo + t * (lv->hi - lv->lo);
}

static int check_list(const struct design_key *k, const char *range, char *err, size_t errlen)
{
    const struct design_levels *lv = &k->levels;
    char a[64];
    if (lv->n < 1 || !lv->values)
        return err_set(err, errlen, "no values: expected a list of values, or LO .. HI in N points");
    for (long i = 0; i < lv->n; i++) {
        double v = lv->values[i];
        if (!param_in_range(k->param, v))
            return err_set(err, errlen, "value %s is outside the allowed range %s",
                           show(k->param, v, a, sizeof a), range);
        if (k->param->kind == UK_CHOICE && v != floor(v))
            return err_set(err, errlen, "value %g: expected the index of one of %s", v, range);
    }
    return 0;
}

static int check_span(const struct design_key *k, const char *range, char *err, size_t errlen)
{
    const struct design_levels *lv = &k->levels;
    const struct param_def *p = k->param;
    char a[64], b[64];
    if (p->kind == UK_CHOICE)
        return err_set(err, errlen, "a choice takes a list of values, not a range");
    if (lv->n < 2 || lv->n > DESIGN_MAX_RUNS)
        return err_set(err, errlen, "a range in %ld points: expected 2 to %d points", lv->n,
                       DESIGN_MAX_RUNS);
    show(p, lv->lo, a, sizeof a), show(p, lv->hi, b, sizeof b);
    if (!(lv->lo < lv->hi))
        return err_set(err, errlen, "range %s .. %s: expected LO < HI", a, b);
    if (lv->kind == LEVELS_LOG && !(lv->lo > 0))
        return err_set(err, errlen, "log range from %s: expected LO > 0", a);
    if (!param_in_range(p, lv->lo) || !param_in_range(p, lv->hi))
        return err_set(err, errlen, "range %s .. %s: expected both ends inside the allowed range %s",
                       a, b, range);
    return 0;
}

/* ---- The truncated normal --------------------------------------------------- */

/* A key's distribution, ready to sample. The normal is truncated to the
 * allowed range [lo, hi], in standard units a .. b, Φ and Q = 1 − Φ at both
 * ends; mass is the probability inside, from the tail that holds it so that
 * a truncation far in a tail keeps its digits. */
struct sampler {
    const struct design_key *k;
    double Pa, Qb, mass;
};

static struct sampler sampler_of(const struct design_key *k)
{
    struct sampler s = {k, 0.0, 0.0, 1.0};
    const struct design_dist *ds = &k->dist;
    if (ds->kind != DIST_NORMAL)
        return s;
    double a = (k->param->min - ds->mean) / ds->sd, b = (k->param->max - ds->mean) / ds->sd;
    s.Pa = gsl_cdf_ugaussian_P(a);
    s.Qb = gsl_cdf_ugaussian_Q(b);
    if (!(a < b))
        s.mass = 0.0;
    else if (a > 0) /* all in the upper tail: Φ(a) and Φ(b) round to 1 */
        s.mass = gsl_cdf_ugaussian_Q(a) - s.Qb;
    else
        s.mass = gsl_cdf_ugaussian_P(b) - s.Pa;
    return s;
}

static double sample(const struct sampler *s, double u)
{
    const struct design_dist *ds = &s->k->dist;
    double x;
    if (ds->kind == DIST_UNIFORM) {
        x = ds->lo + u * (ds->hi - ds->lo);
    } else {
        /* The point has probability `below` under it and `above` over it:
         * invert the smaller, which carries full relative precision. */
        double below = s->Pa + u * s->mass, above = s->Qb + (1.0 - u) * s->mass;
        double z = below < above ? gsl_cdf_ugaussian_Pinv(below) : gsl_cdf_ugaussian_Qinv(above);
        x = ds->mean + ds->sd * z;
    }
    return inside(s->k->param, x);
}

double design_quantile(const struct design_key *k, double u)
{
    struct sampler s = sampler_of(k);
    return sample(&s, u);
}

static int check_dist(const struct design_key *k, const char *range, char *err, size_t errlen)
{
    const struct design_dist *ds = &k->dist;
    const struct param_def *p = k->param;
    char a[64], b[64];
    if (p->kind == UK_CHOICE)
        return err_set(err, errlen, "a choice takes a list of values, not a distribution");
    if (ds->kind == DIST_UNIFORM) {
        show(p, ds->lo, a, sizeof a), show(p, ds->hi, b, sizeof b);
        if (!(ds->lo < ds->hi))
            return err_set(err, errlen, "uniform %s .. %s: expected LO < HI", a, b);
        /* LO may be an open lower bound: the draws lie above it. */
        if (!(ds->lo >= p->min) || !param_in_range(p, ds->hi))
            return err_set(err, errlen,
                           "uniform %s .. %s: expected LO and HI inside the allowed range %s", a, b,
                           range);
        return 0;
    }
    show(p, ds->mean, a, sizeof a), show(p, ds->sd, b, sizeof b);
    if (!isfinite(ds->mean) || !isfinite(ds->sd) || !(ds->sd > 0))
        return err_set(err, errlen, "normal %s, sd %s: expected a finite mean and sd > 0", a, b);
    struct sampler s = sampler_of(k);
    if (!(s.mass >= DESIGN_MIN_MASS))
        return err_set(err, errlen,
                       "normal %s, sd %s leaves %.3g of its probability inside the allowed range "
                       "%s: expected a mean within a few sd of that range",
                       a, b, s.mass, range);
    return 0;
}

/* The key on its own: its parameter, and its values or distribution. */
static int check_alone(const struct design_key *k, char *err, size_t errlen)
{
    const struct param_def *p = k->param;
    if (!p)
        return err_set(err, errlen, "no parameter to vary");
    if (p->kind == UK_TABLE || p->kind == UK_PRESSURE_LIST)
        return err_set(err, errlen, "cannot be varied: it is a list, not a number");
    int has_levels = k->levels.kind != LEVELS_NONE, has_dist = k->dist.kind != DIST_NONE;
    if (has_levels == has_dist)
        return err_set(err, errlen,
                       "%s: expected either values (a list, or LO .. HI in N points) or a "
                       "distribution (normal MEAN SD, uniform LO HI)",
                       has_levels ? "both values and a distribution" : "nothing to vary");
    char range[128];
    param_format_range(p, range, sizeof range);
    if (has_dist)
        return check_dist(k, range, err, errlen);
    if (k->levels.kind == LEVELS_LIST)
        return check_list(k, range, err, errlen);
    return check_span(k, range, err, errlen);
}

int design_key_check(const struct design_key *k, enum design_kind kind, int outer, char *err,
                     size_t errlen)
{
    if (check_alone(k, err, errlen) != 0)
        return -1;
    if (outer && k->levels.kind == LEVELS_NONE)
        return err_set(err, errlen, "an outer key takes values, not a distribution");
    if (!outer && kind == DESIGN_GRID && k->levels.kind == LEVELS_NONE)
        return err_set(err, errlen,
                       "a grid design takes values (a list, or LO .. HI in N points), not a "
                       "distribution");
    if (!outer && kind != DESIGN_GRID && k->dist.kind == DIST_NONE)
        return err_set(err, errlen,
                       "%s %s design needs a distribution (normal MEAN SD, uniform LO HI), not "
                       "values",
                       a_design(kind), design_kind_name(kind));
    return 0;
}

/* ---- The spec as a whole ---------------------------------------------------- */

const struct design_key *design_key_at(const struct design_spec *spec, size_t j)
{
    return j < spec->n_keys ? &spec->keys[j] : &spec->outer[j - spec->n_keys];
}

static int check_keys(const struct design_spec *spec, char *err, size_t errlen)
{
    size_t n = spec->n_keys + spec->n_outer;
    for (size_t j = 0; j < n; j++) {
        const struct design_key *k = design_key_at(spec, j);
        if (design_key_check(k, spec->kind, j >= spec->n_keys, err, errlen) != 0)
            return k->param ? err_prefix(err, errlen, "%s: ", k->param->name) : -1;
        for (size_t i = 0; i < j; i++)
            if (strcmp(design_key_at(spec, i)->param->name, k->param->name) == 0)
                return err_set(err, errlen, "%s: varied twice: expected each key once",
                               k->param->name);
    }
    return 0;
}

/* Runs of the full factorial of n keys (a double: it may be huge). */
static double factorial_runs(const struct design_key *keys, size_t n)
{
    double runs = 1.0;
    for (size_t j = 0; j < n; j++)
        runs *= (double)keys[j].levels.n;
    return runs;
}

static int check_spec(const struct design_spec *spec, char *err, size_t errlen)
{
    if ((size_t)spec->kind >= N_KINDS)
        return err_set(err, errlen, "unknown design kind %d", (int)spec->kind);
    if (spec->n_keys == 0 || !spec->keys)
        return err_set(err, errlen, "no keys to vary: expected at least one");
    if (spec->n_outer > 0 && !spec->outer)
        return err_set(err, errlen, "no outer keys given");
    if (check_keys(spec, err, errlen) != 0)
        return -1;
    const char *kind = design_kind_name(spec->kind);
    if (spec->kind != DESIGN_GRID && spec->runs < 1)
        return err_set(err, errlen, "runs = %ld: expected at least 1 run for %s %s design",
                       spec->runs, a_design(spec->kind), kind);
    unsigned max_dim = gsl_qrng_sobol->max_dimension;
    if (spec->kind == DESIGN_SOBOL && spec->n_keys > max_dim)
        return err_set(err, errlen,
                       "a sobol design of %zu keys: GSL's Sobol sequence has at most %u "
                       "dimensions; expected at most %u keys (outer keys do not count)",
                       spec->n_keys, max_dim, max_dim);
    double design_runs = spec->kind == DESIGN_GRID ? factorial_runs(spec->keys, spec->n_keys)
                                                   : (double)spec->runs;
    double total = design_runs * factorial_runs(spec->outer, spec->n_outer);
    if (total > DESIGN_MAX_RUNS)
        return err_set(err, errlen, "%s %s design of %.0f runs: expected at most %d runs",
                       a_design(spec->kind), kind, total, DESIGN_MAX_RUNS);
    return 0;
}

/* ---- The runs --------------------------------------------------------------- */

/* Point `index` of the full factorial of n keys, last key fastest, into
 * row[0 .. n-1]. */
static void factorial_point(const struct design_key *keys, size_t n, size_t index, double *row)
{
    for (size_t j = n; j-- > 0;) {
        size_t levels = (size_t)keys[j].levels.n;
        row[j] = level(&keys[j].levels, index % levels);
        index /= levels;
    }
}

/* Monte Carlo, row by row; LHS, key by key: the shuffle of the strata,
 * then a point in each. */
static int fill_random(const struct design_spec *spec, const struct sampler *sm,
                       struct design *d, char *err, size_t errlen)
{
    size_t n = d->n_design_runs, cols = d->n_cols;
    gsl_rng *rng = gsl_rng_alloc(gsl_rng_mt19937);
    size_t *strata = spec->kind == DESIGN_LHS ? malloc(n * sizeof *strata) : NULL;
    if (!rng || (spec->kind == DESIGN_LHS && !strata)) {
        free(strata);
        if (rng)
            gsl_rng_free(rng);
        return err_set(err, errlen, "%s design: out of memory", design_kind_name(spec->kind));
    }
    gsl_rng_set(rng, spec->seed);
    if (spec->kind == DESIGN_MONTE_CARLO)
        for (size_t i = 0; i < n; i++)
            for (size_t j = 0; j < spec->n_keys; j++)
                d->x[i * cols + j] = sample(&sm[j], gsl_rng_uniform_pos(rng));
    for (size_t j = 0; strata && j < spec->n_keys; j++) {
        for (size_t i = 0; i < n; i++)
            strata[i] = i;
        gsl_ran_shuffle(rng, strata, n, sizeof *strata);
        for (size_t i = 0; i < n; i++) {
            double u = ((double)strata[i] + gsl_rng_uniform_pos(rng)) / (double)n;
            d->x[i * cols + j] = sample(&sm[j], u);
        }
    }
    free(strata);
    gsl_rng_free(rng);
    return 0;
}

/* GSL's Sobol points lie in (0, 1); its 30-bit sequence runs far beyond
 * DESIGN_MAX_RUNS points. */
static int fill_sobol(const struct design_spec *spec, const struct sampler *sm, struct design *d,
                      char *err, size_t errlen)
{
    gsl_qrng *q = gsl_qrng_alloc(gsl_qrng_sobol, (unsigned)spec->n_keys);
    if (!q)
        return err_set(err, errlen, "sobol design: out of memory");
    int rc = 0;
    for (size_t i = 0; rc == 0 && i < d->n_design_runs; i++) {
        double *row = &d->x[i * d->n_cols];
        if (gsl_qrng_get(q, row) != 0)
            rc = err_set(err, errlen, "sobol design: GSL gives no point %zu", i + 1);
        for (size_t j = 0; rc == 0 && j < spec->n_keys; j++)
            row[j] = sample(&sm[j], row[j]);
    }
    gsl_qrng_free(q);
    return rc;
}

static int fill_sampled(const struct design_spec *spec, struct design *d, char *err,
                        size_t errlen)
{
    struct sampler *sm = malloc(spec->n_keys * sizeof *sm);
    if (!sm)
        return err_set(err, errlen, "%s design: out of memory", design_kind_name(spec->kind));
    for (size_t j = 0; j < spec->n_keys; j++)
        sm[j] = sampler_of(&spec->keys[j]);
    int rc = spec->kind == DESIGN_SOBOL ? fill_sobol(spec, sm, d, err, errlen)
                                        : fill_random(spec, sm, d, err, errlen);
    free(sm);
    return rc;
}

/* The design's runs repeated at every outer point, the outer values beside. */
static void cross_outer(const struct design_spec *spec, struct design *d)
{
    size_t n = d->n_design_runs, cols = d->n_cols;
    for (size_t o = 0; o < d->n_outer_points; o++)
        for (size_t i = 0; i < n; i++) {
            size_t r = o * n + i;
            double *row = &d->x[r * cols];
            if (o > 0)
                memcpy(row, &d->x[i * cols], spec->n_keys * sizeof *row);
            factorial_point(spec->outer, spec->n_outer, o, row + spec->n_keys);
            d->outer[r] = o;
        }
}

int design_build(const struct design_spec *spec, struct design *d, char *err, size_t errlen)
{
    memset(d, 0, sizeof *d);
    if (check_spec(spec, err, errlen) != 0)
        return -1;
    struct design out = {0};
    out.n_cols = spec->n_keys + spec->n_outer;
    out.n_design_runs = spec->kind == DESIGN_GRID
                            ? (size_t)factorial_runs(spec->keys, spec->n_keys)
                            : (size_t)spec->runs;
    out.n_outer_points = (size_t)factorial_runs(spec->outer, spec->n_outer);
    out.n_runs = out.n_design_runs * out.n_outer_points;
    out.x = malloc(out.n_runs * out.n_cols * sizeof *out.x);
    out.outer = malloc(out.n_runs * sizeof *out.outer);
    if (!out.x || !out.outer) {
        design_free(&out);
        return err_set(err, errlen, "a design of %zu runs: out of memory", out.n_runs);
    }
    if (spec->kind == DESIGN_GRID) {
        for (size_t i = 0; i < out.n_design_runs; i++)
            factorial_point(spec->keys, spec->n_keys, i, &out.x[i * out.n_cols]);
    } else if (fill_sampled(spec, &out, err, errlen) != 0) {
        design_free(&out);
        return -1;
    }
    cross_outer(spec, &out);
    *d = out;
    return 0;
}

void design_free(struct design *d)
{
    free(d->x);
    free(d->outer);
    memset(d, 0, sizeof *d);
}

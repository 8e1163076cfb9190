/* test_ticks.c — extended Wilkinson tick selection and tick label format. */
#include "harness.h"
#include "plot/ticks.h"

#include <string.h>

static const double nice[] = {1, 5, 2, 2.5, 4, 3};

/* step = q·10^k with q in Q */
static int step_is_nice(double step)
{
    double mantissa = step / pow(10.0, floor(log10(step) + 1e-12));
    for (size_t i = 0; i < sizeof nice / sizeof nice[0]; i++)
        if (fabs(mantissa - nice[i]) < 1e-9 * nice[i])
            return 1;
    return 0;
}

static int ticks_are_multiples(const struct plot_ticks *tk)
{
    for (int i = 0; i < tk->n; i++) {
        double k = tk->v[i] / tk->step;
        if (fabs(k - round(k)) > 1e-6)
            return 0;
        if (i > 0 && !(tk->v[i] > tk->v[i - 1]))
            return 0;
    }
    return 1;
}

static int labels_distinct(const struct plot_ticks *tk)
{
    char a[64], b[64];
    for (int i = 1; i < tk->n; i++) {
        plot_ticks_format(tk, tk->v[i - 1], a, sizeof a);
        plot_ticks_format(tk, tk->v[i], b, sizeof b);
        if (strcmp(a, b) == 0 || strchr(b, 'e'))
            return 0;
    }
    return 1;
}

static void check_range(struct tally *t, double lo, double hi, int target)
{
    struct plot_ticks tk;
    int rc = plot_ticks_choose(lo, hi, target, 1, &tk);
    CHECK(t, rc == 0, "[%g, %g] target %d: rc %d", lo, hi, target, rc);
    if (rc != 0)
        return;
    double tol = 1e-9 * tk.step;
    CHECK(t, tk.n >= 2 && tk.n <= 10, "[%g, %g] m=%d: %d ticks", lo, hi,
          target, tk.n);
    CHECK(t, step_is_nice(tk.step), "[%g, %g]: step %g not q*10^k", lo, hi,
          tk.step);
    CHECK(t, ticks_are_multiples(&tk), "[%g, %g]: ticks not k*step %g", lo, hi,
          tk.step);
    CHECK(t, tk.v[0] <= lo + tol && tk.v[tk.n - 1] >= hi - tol,
          "[%g, %g]: ticks %.12g..%.12g do not cover", lo, hi, tk.v[0],
          tk.v[tk.n - 1]);
    CHECK(t, tk.lo <= lo && tk.hi >= hi, "[%g, %g]: axis %.12g..%.12g", lo, hi,
          tk.lo, tk.hi);
    CHECK(t, tk.lo == fmin(tk.v[0], lo) && tk.hi == fmax(tk.v[tk.n - 1], hi),
          "[%g, %g]: axis not at the outer ticks", lo, hi);
    CHECK(t, labels_distinct(&tk), "[%g, %g]: labels repeat", lo, hi);
}

static void test_table(struct tally *t)
{
    static const double ranges[][2] = {
        {0, 0.5},        {98.3, 117.2}, {0, 0.153},  {0, 1e-9},
        {5, 5 + 1e-9},   {0, 1e9},      {-37, -2},   {-3.2, 7.9},
        {-1e-3, 2e-3},   {0.001, 1000}, {0, 500},    {1.0, 1.0000001},
        {-1e9, 3e8},     {12.5, 12.75}, {0, 153},    {101325, 101326},
    };
    for (size_t i = 0; i < sizeof ranges / sizeof ranges[0]; i++)
        for (int m = 3; m <= 8; m++)
            check_range(t, ranges[i][0], ranges[i][1], m);
}

/* The ranges the brief names get the round ticks an engineer would draw. */
static void test_known_answers(struct tally *t)
{
    struct plot_ticks tk;
    plot_ticks_choose(0, 0.5, 5, 1, &tk);
    CHECK_NEAR(t, tk.step, 0.1, 1e-15, "0-0.5 step");
    CHECK(t, tk.n == 6, "0-0.5: %d ticks", tk.n);
    char label[64];
    plot_ticks_format(&tk, tk.v[3], label, sizeof label);
    CHECK(t, strcmp(label, "0.3") == 0, "0.3 printed as %s", label);

    plot_ticks_choose(98.3, 117.2, 5, 1, &tk);
    CHECK(t, tk.v[0] >= 95 && tk.v[tk.n - 1] <= 120, "98.3-117.2: %g..%g",
          tk.v[0], tk.v[tk.n - 1]);
    CHECK(t, fmod(tk.step, 2.5) == 0, "98.3-117.2: step %g", tk.step);

    plot_ticks_choose(0, 0.153, 5, 1, &tk);
    CHECK(t, tk.v[0] == 0 && tk.v[tk.n - 1] <= 0.2 + 1e-12,
          "0-0.153: %g..%g", tk.v[0], tk.v[tk.n - 1]);

    plot_ticks_choose(0, 500, 6, 1, &tk);
    CHECK(t, tk.step == 100 && tk.v[0] == 0 && tk.v[tk.n - 1] == 500,
          "0-500 ms: step %g, %g..%g", tk.step, tk.v[0], tk.v[tk.n - 1]);
}

static void test_degenerate(struct tally *t)
{
    static const double values[] = {0.0, 1.0, -37.0, 1e9, 1e-9};
    for (size_t i = 0; i < sizeof values / sizeof values[0]; i++) {
        struct plot_ticks tk;
        double v = values[i];
        int rc = plot_ticks_choose(v, v, 5, 1, &tk);
        CHECK(t, rc == 0 && tk.n >= 2 && tk.n <= 10, "lo == hi == %g: rc %d n %d",
              v, rc, tk.n);
        CHECK(t, tk.v[0] <= v && tk.v[tk.n - 1] >= v, "%g not covered", v);
        CHECK(t, step_is_nice(tk.step) && ticks_are_multiples(&tk),
              "%g: ticks not round", v);
    }
    struct plot_ticks tk;
    CHECK(t, plot_ticks_choose(NAN, 1, 5, 1, &tk) == -1, "NAN accepted");
    CHECK(t, plot_ticks_choose(0, INFINITY, 5, 1, &tk) == -1, "inf accepted");
    /* reversed limits are the same range */
    CHECK(t, plot_ticks_choose(0.5, 0, 5, 1, &tk) == 0 && tk.v[0] == 0 &&
                 tk.v[tk.n - 1] == 0.5,
          "reversed range");
}

static void test_fixed_range(struct tally *t)
{
    struct plot_ticks tk;
    int rc = plot_ticks_choose(0.02, 0.48, 5, 0, &tk);
    CHECK(t, rc == 0, "fixed range rc %d", rc);
    CHECK(t, tk.lo == 0.02 && tk.hi == 0.48, "fixed range moved: %g..%g",
          tk.lo, tk.hi);
    CHECK(t, tk.n >= 2 && tk.v[0] >= 0.02 && tk.v[tk.n - 1] <= 0.48,
          "ticks outside fixed range: %g..%g", tk.v[0], tk.v[tk.n - 1]);
    CHECK(t, ticks_are_multiples(&tk) && step_is_nice(tk.step),
          "fixed-range ticks not round");
}

static void test_format(struct tally *t)
{
    struct plot_ticks tk;
    plot_ticks_choose(-37, -2, 5, 1, &tk);
    char label[64];
    plot_ticks_format(&tk, tk.v[0], label, sizeof label);
    CHECK(t, strcmp(label, "\xE2\x88\x92" "40") == 0, "-40 printed as %s", label);
    plot_ticks_choose(-1, 1, 5, 1, &tk);
    plot_ticks_format(&tk, -1e-17, label, sizeof label);
    CHECK(t, strcmp(label, "0.0") == 0, "tiny negative printed as %s", label);
    /* one number of decimals per axis: 2.5 steps need one */
    plot_ticks_choose(98.3, 117.2, 7, 1, &tk);
    plot_ticks_format(&tk, 100, label, sizeof label);
    CHECK(t, tk.step != 2.5 || strcmp(label, "100.0") == 0,
          "100 on a 2.5-step axis printed as %s", label);
    CHECK(t, plot_ticks_minor_count(&tk) >= 3 && plot_ticks_minor_count(&tk) <= 5,
          "minor count %d", plot_ticks_minor_count(&tk));
}

int main(void)
{
    struct tally t = {0, 0};
    test_table(&t);
    test_known_answers(&t);
    test_degenerate(&t);
    test_fixed_range(&t);
    test_format(&t);
    return tally_report(&t, "ticks");
}

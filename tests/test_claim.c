/* test_claim.c — claim expressions: parsing, evaluation, NaN, misfit. */
#include <math.h>
#include <string.h>

#include "analysis/claim.h"
#include "harness.h"

struct fake {
    const char *name, *key;
    double value;
};

static const struct fake table[] = {
    {"r100", "t_settle_ms", 116.0},
    {"r100v2", "t_settle_ms", 143.8},
    {"r100", "overshoot_bar", 2.743},
    {"r100", "override_bar", 8.535},
    {"clearance-100bar-h-0.04mm", "t_settle_ms", 120.0},
    {"r100", "solver.steps", 1234},
    {"r192", "t_settle_ms", NAN}, /* never settled */
};

static int lookup(const char *name, const char *key, double *value, void *ctx)
{
    int *calls = ctx;
    (*calls)++;
    for (size_t i = 0; i < sizeof table / sizeof table[0]; i++)
        if (!strcmp(table[i].name, name) && !strcmp(table[i].key, key)) {
            *value = table[i].value;
            return 0;
        }
    return -1;
}

static void eval(struct tally *t, const char *text, int want_met, double want_a, double want_b)
{
    struct claim c;
    struct claim_result r;
    char err[256] = "";
    int calls = 0;
    int rc = claim_parse(text, &c, err, sizeof err);
    CHECK(t, rc == 0, "parse '%s': %s", text, err);
    if (rc != 0)
        return;
    rc = claim_eval(&c, lookup, &calls, &r, err, sizeof err);
    CHECK(t, rc == 0, "eval '%s': %s", text, err);
    CHECK(t, r.met == want_met, "'%s': met %d, want %d", text, r.met, want_met);
    if (isnan(want_a))
        CHECK(t, isnan(r.a), "'%s': a = %g, want NaN", text, r.a);
    else
        CHECK_NEAR(t, r.a, want_a, 1e-12, text);
    if (isnan(want_b))
        CHECK(t, isnan(r.b), "'%s': b = %g, want NaN", text, r.b);
    else
        CHECK_NEAR(t, r.b, want_b, 1e-12, text);
}

static void test_forms(struct tally *t)
{
    eval(t, "r100.t_settle_ms ~ 100 +- 20", 1, 116.0, NAN);
    eval(t, "r100.t_settle_ms ~ 100 +- 10", 0, 116.0, NAN);
    eval(t, "r100.t_settle_ms ~ 100 \xC2\xB1 20", 1, 116.0, NAN);
    eval(t, "r100.override_bar in 4 .. 9", 1, 8.535, NAN);
    eval(t, "r100.override_bar in 9 .. 12", 0, 8.535, NAN);
    eval(t, "r100v2.t_settle_ms > r100.t_settle_ms", 1, 143.8, 116.0);
    eval(t, "r100v2.t_settle_ms < r100.t_settle_ms", 0, 143.8, 116.0);
    eval(t, "r100.t_settle_ms < 200", 1, 116.0, 200.0);
    eval(t, "200 > r100.t_settle_ms", 1, 200.0, 116.0);
    eval(t, "clearance-100bar-h-0.04mm.t_settle_ms > r100.t_settle_ms", 1, 120.0, 116.0);
    eval(t, "r100.solver.steps > 1000", 1, 1234, 1000);
    /* Range ends are inclusive, as in calibrate.c. */
    eval(t, "r100.override_bar in 8.535 .. 9", 1, 8.535, NAN);
    /* A trend is strict. */
    eval(t, "r100.t_settle_ms > 116", 0, 116.0, 116.0);
}

static void test_nan(struct tally *t)
{
    /* A measure that does not exist makes every form fail, never pass. */
    eval(t, "r192.t_settle_ms ~ 160 +- 30", 0, NAN, NAN);
    eval(t, "r192.t_settle_ms in 0 .. 1e9", 0, NAN, NAN);
    eval(t, "r192.t_settle_ms > r100.t_settle_ms", 0, NAN, 116.0);
    eval(t, "r192.t_settle_ms < r100.t_settle_ms", 0, NAN, 116.0);
    eval(t, "r100.t_settle_ms < r192.t_settle_ms", 0, 116.0, NAN);
    struct claim c;
    char err[256];
    claim_parse("r192.t_settle_ms ~ 160 +- 30", &c, err, sizeof err);
    int met = 1;
    CHECK_NEAR(t, claim_check(&c, NAN, 0.0, &met), CLAIM_NAN_MISFIT, 0, "NaN misfit");
    CHECK(t, met == 0, "NaN is not met");
}

static void test_misfit(struct tally *t)
{
    struct claim c;
    char err[256];
    int met;
    claim_parse("a.x ~ 100 +- 20", &c, err, sizeof err);
    CHECK_NEAR(t, claim_check(&c, 130, 0, &met), 2.25, 1e-12, "value misfit ((130-100)/20)^2");
    CHECK(t, !met, "130 is outside 100 +- 20");
    claim_parse("a.x in 4 .. 9", &c, err, sizeof err);
    CHECK_NEAR(t, claim_check(&c, 10.25, 0, &met), 1.0, 1e-12, "range misfit (1.25/1.25)^2");
    CHECK_NEAR(t, claim_check(&c, 5, 0, &met), 0.0, 0, "inside the range");
    claim_parse("a.x > b.y", &c, err, sizeof err);
    CHECK_NEAR(t, claim_check(&c, 101, 100, &met), 0.25, 1e-12, "trend margin 1 % of 2 %");
    CHECK(t, met, "101 > 100");
    CHECK_NEAR(t, claim_check(&c, 103, 100, &met), 0.0, 0, "trend with a clear margin");
}

static void parse_fails(struct tally *t, const char *text, const char *want_in_msg)
{
    struct claim c;
    char err[256] = "";
    int rc = claim_parse(text, &c, err, sizeof err);
    CHECK(t, rc != 0, "'%s' should not parse", text);
    CHECK(t, strstr(err, want_in_msg) != NULL, "'%s': message '%s' lacks '%s'", text, err,
          want_in_msg);
}

static void test_errors(struct tally *t)
{
    parse_fails(t, "", "expected");
    parse_fails(t, "r100.t_settle_ms ~ 100", "expected");
    parse_fails(t, "r100.t_settle_ms ~ 100 +- 0", "TOL must be > 0");
    parse_fails(t, "r100.t_settle_ms ~ abc +- 5", "must be numbers");
    parse_fails(t, "r100.t_settle_ms in 9 .. 4", "LO must be < HI");
    parse_fails(t, "r100.t_settle_ms in 4 - 9", "expected");
    parse_fails(t, "r100.t_settle_ms >= 4", "expected");
    parse_fails(t, "nodot ~ 1 +- 1", "left side");
    parse_fails(t, "r100.x > .y", "right side");
    parse_fails(t, "1 < 2", "at least one NAME.KEY");
    parse_fails(t, "3 ~ 3 +- 1", "at least one NAME.KEY");
    /* An unknown measure is an error of the evaluation, not a false claim. */
    struct claim c;
    struct claim_result r;
    char err[256] = "";
    int calls = 0;
    claim_parse("r100.nope_ms > 1", &c, err, sizeof err);
    CHECK(t, claim_eval(&c, lookup, &calls, &r, err, sizeof err) != 0, "unknown key fails");
    CHECK(t, strstr(err, "r100.nope_ms") != NULL, "message names it: %s", err);
}

static void test_operands(struct tally *t)
{
    struct claim_operand op;
    CHECK(t, claim_parse_operand("volume-100bar-V1-1.5L.t_settle_ms", &op) == 0, "dotted name");
    CHECK(t, !strcmp(op.name, "volume-100bar-V1-1.5L") && !strcmp(op.key, "t_settle_ms"),
          "split %s | %s", op.name, op.key);
    CHECK(t, claim_parse_operand("transient-100bar.solver.steps", &op) == 0, "key path");
    CHECK(t, !strcmp(op.name, "transient-100bar") && !strcmp(op.key, "solver.steps"),
          "split %s | %s", op.name, op.key);
    CHECK(t, claim_parse_operand("-1.5e3", &op) == 0 && op.is_number && op.number == -1500,
          "number");
    CHECK(t, claim_parse_operand("a.b-c", &op) != 0, "a key has no '-'");
    struct claim c;
    char err[256], text[256];
    claim_parse("  r100v2.t_settle_ms   >  r100.t_settle_ms ", &c, err, sizeof err);
    claim_format(&c, text, sizeof text);
    CHECK(t, !strcmp(text, "r100v2.t_settle_ms > r100.t_settle_ms"), "format: %s", text);
    claim_parse("x.y ~ 100 +- 20", &c, err, sizeof err);
    claim_format(&c, text, sizeof text);
    CHECK(t, !strcmp(text, "x.y ~ 100 +- 20"), "format: %s", text);
}

int main(void)
{
    struct tally t = {0, 0};
    test_forms(&t);
    test_nan(&t);
    test_misfit(&t);
    test_errors(&t);
    test_operands(&t);
    return tally_report(&t, "claim");
}

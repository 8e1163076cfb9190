/* test_report.c — `prv report` on fixture data made here: metrics files,
 * tiny cairo figures, a valve file and a report source using every
 * directive. */
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cairo-svg.h>
#include <cairo.h>

#include "analysis/claim.h"
#include "harness.h"
#include "shell.h"
#include "model/params.h"
#include "report/buf.h"
#include "report/format.h"
#include "report/json.h"
#include "report/report.h"

int cmd_report(int argc, char **argv);

/* LeakSanitizer hook (read only in ASan builds): fontconfig, reached through
 * cairo's text in the fixture figures, keeps a cache it never frees. */
const char *__lsan_default_suppressions(void);
const char *__lsan_default_suppressions(void)
{
    return "leak:libfontconfig.so\n";
}

static char root[256];

static void path_in(char *out, size_t outlen, const char *rel)
{
    snprintf(out, outlen, "%s/%s", root, rel);
}

static void write_text(const char *rel, const char *text)
{
    char path[512];
    path_in(path, sizeof path, rel);
    FILE *fp = fopen(path, "w");
    if (fp) {
        fputs(text, fp);
        fclose(fp);
    }
}

/* ---- Fixtures -------------------------------------------------------------- */

struct fixture_case {
    const char *name;
    double p_settled, overshoot, t_settle; /* t_settle NaN: null */
    long steps;
};

static const struct fixture_case cases[] = {
    {"transient-100bar", 100.04, 2.743, 116.0, 4321},
    {"transient-192bar", 192.31, 3.125, 154.2, 5120},
    {"clearance-100bar-h-0.04mm", 100.01, 2.854, NAN, 3999},
};
#define N_CASES (sizeof cases / sizeof cases[0])

static void write_metrics(const struct fixture_case *c)
{
    char rel[256], text[2048], settle[32];
    if (isnan(c->t_settle))
        snprintf(settle, sizeof settle, "null");
    else
        snprintf(settle, sizeof settle, "%.9g", c->t_settle);
    snprintf(text, sizeof text,
             "{\n  \"case\": \"%s\",\n  \"x0_mm\": 1.23,\n  \"p_settled_bar\": %.9g,\n"
             "  \"overshoot_bar\": %.9g,\n  \"overshoot_pct\": 2.5,\n  \"t_peak_ms\": 69.2,\n"
             "  \"period_ms\": null,\n  \"t_settle_ms\": %s,\n  \"p_crack_pilot_bar\": 95.5,\n"
             "  \"p_crack_main_bar\": 99.1,\n  \"solver\": {\n"
             "    \"library\": \"SUNDIALS CVODE 6.5.0\",\n    \"steps\": %ld,\n"
             "    \"rhs_evals\": %ld,\n    \"events\": 7\n  }\n}\n",
             c->name, c->p_settled, c->overshoot, settle, c->steps, 2 * c->steps);
    snprintf(rel, sizeof rel, "data/%s.metrics.json", c->name);
    write_text(rel, text);
}

static void write_figure(const char *name, double hue)
{
    char path[512], rel[256];
    snprintf(rel, sizeof rel, "figures/%s.svg", name);
    path_in(path, sizeof path, rel);
    cairo_surface_t *s = cairo_svg_surface_create(path, 120, 80);
    cairo_t *cr = cairo_create(s);
    cairo_set_source_rgb(cr, hue, 0.3, 1 - hue);
    cairo_rectangle(cr, 10, 10, 100, 60);
    cairo_fill(cr);
    cairo_set_source_rgb(cr, 0, 0, 0);
    cairo_move_to(cr, 15, 50);
    cairo_set_font_size(cr, 14);
    cairo_show_text(cr, name);
    cairo_destroy(cr);
    cairo_surface_destroy(s);
    snprintf(rel, sizeof rel, "figures/%s.png", name);
    path_in(path, sizeof path, rel);
    cairo_surface_t *png = cairo_image_surface_create(CAIRO_FORMAT_RGB24, 12, 8);
    cairo_surface_write_to_png(png, path);
    cairo_surface_destroy(png);
}

static const char valve_ini[] =
    "; fixture valve\n"
    "[valve]\n"
    "variant = two-stage\n"
    "calibrated = d_a y0\n"
    "[main]\n"
    "y0 = 8.1 mm\n"
    "[orifices]\n"
    "d_a = 0.6005 mm\n"
    "[setting]\n"
    "p_set = 100 bar\n";

static const char included_md[] =
    "# Calibration record\n\nSome text.\n\n## Targets\n\n| a | b |\n|---|---|\n| 1 | 2 |\n";

/* The source: every directive; a figure referenced before it appears. */
static const char report_md[] =
    "# Fixture report\n"
    "\n"
    "## The valve\n"
    "\n"
    "See @fig-step (before it appears) and @fig-pressures. The settled pressure is\n"
    "VAL1[{{transient-100bar.p_settled_bar:%.2f}}] bar, VAL2[{{transient-192bar.overshoot_bar:%.3f}}],\n"
    "VAL3[{{clearance-100bar-h-0.04mm.solver.steps:%d}}] steps, and never settled:\n"
    "VAL4[{{clearance-100bar-h-0.04mm.t_settle_ms:%.1f}}]. Table ref @tab-metrics.\n"
    "\n"
    "| case | settle |\n"
    "|---|---|\n"
    "| 192 bar | VAL5[{{transient-192bar.t_settle_ms:%.1f}}] |\n"
    "\n"
    "```prv figure\n"
    "name: pressures\n"
    "caption: Pressures at *100 bar*, p<sub>1</sub> settles at\n"
    "  {{transient-100bar.p_settled_bar:%.1f}} bar; compare @fig-step.\n"
    "```\n"
    "\n"
    "### A subsection\n"
    "\n"
    "```prv figure\n"
    "name: step\n"
    "caption: The step.\n"
    "```\n"
    "\n"
    "```prv table\n"
    "name: metrics\n"
    "caption: Measures per case.\n"
    "cases: transient-100bar, transient-192bar, clearance-100bar-h-0.04mm\n"
    "columns: p_settled_bar, overshoot_bar:%.3f, t_settle_ms, period_ms, x0_mm\n"
    "```\n"
    "\n"
    "## Parameters\n"
    "\n"
    "```prv params\n"
    "name: params\n"
    "```\n"
    "\n"
    "## Claims\n"
    "\n"
    "```prv claims\n"
    "name: claims\n"
    "file: claims.ini\n"
    "csv: claims.csv\n"
    "```\n"
    "\n"
    "The optimum is {{verdict:optimum}}; the wrong one {{verdict:wrong}}.\n"
    "\n"
    "## Study\n"
    "\n"
    "```prv study\n"
    "name: tolerance\n"
    "caption: The tolerance study.\n"
    "study: tiny\n"
    "measures: zeta_lin, t_settle_ms\n"
    "```\n"
    "\n"
    "## Solver\n"
    "\n"
    "```prv solver\n"
    "cases: transient-100bar, transient-192bar\n"
    "```\n"
    "\n"
    "## Calibration\n"
    "\n"
    "```prv include\n"
    "file: %ROOT%/calib.md\n"
    "```\n"
    "\n"
    "## Provenance\n"
    "\n"
    "```prv provenance\n"
    "```\n";

#define N_FIGURE_BLOCKS 2
/* The claims: two fitted and one structural claim that hold; a prediction
 * that holds (an interior optimum of a study's table), one that fails, one
 * below its resolution and one whose two tests part ways. */
static const char claims_ini[] =
    "[settle-100]\nstatement = P3\nclaim = Settling at 100 bar\npaper = about 100 ms\n"
    "basis = fitted\ntarget = settle_100\ntest = transient-100bar.t_settle_ms ~ 100 +- 20\n"
    "[settle-192]\nstatement = P3\nclaim = Settling at 192 bar\npaper = about 160 ms\n"
    "basis = fitted\ntarget = settle_192\ntest = transient-192bar.t_settle_ms ~ 160 +- 30\n"
    "[order]\nstatement = P11\nclaim = Order of opening\npaper = pilot first\n"
    "basis = structural\nwhy = by construction\n"
    "test = transient-100bar.p_crack_pilot_bar < transient-100bar.p_crack_main_bar\n"
    "[wrong]\nstatement = P3\nclaim = Wrong on purpose\npaper = 50 ms\nbasis = predicted\n"
    "test = transient-100bar.t_settle_ms ~ 50 +- 5\n"
    "[same-peak]\nstatement = P15\nclaim = Same peak time\npaper = later\nbasis = predicted\n"
    "test = clearance-100bar-h-0.04mm.t_peak_ms > transient-100bar.t_peak_ms\n"
    "[mixed]\nstatement = P6\nclaim = Two tests\npaper = both\nbasis = predicted\n"
    "test = transient-192bar.overshoot_bar > transient-100bar.overshoot_bar,\n"
    "       clearance-100bar-h-0.04mm.t_settle_ms < 200\n"
    "[optimum]\nstatement = P17\nclaim = An optimum\npaper = optimum\nbasis = predicted\n"
    "test = min tiny.t_settle_ms over h where p_set = 100 and variant = two-stage\n";

static const char tiny_study[] =
    "run,h [mm],p_set [bar],variant,t_settle_ms,status\n"
    "1,0.03,100,two-stage,130,ok\n2,0.04,100,two-stage,120,ok\n3,0.05,100,two-stage,110,ok\n"
    "4,0.06,100,two-stage,118,ok\n5,0.07,100,two-stage,125,ok\n6,0.03,192,two-stage,170,ok\n"
    "7,0.05,192,two-stage,150,ok\n8,0.07,192,two-stage,140,\"a \"\"bad\"\", run\"\n"
    "9,0.05,100,no-spool,90,ok\n";

/* Its summary as prv study writes it (io/study_table.h), cut to two groups. */
static const char tiny_summary[] =
    "{\"study\": \"tiny\", \"runs\": 8, \"failed\": 1,\n"
    " \"spec\": [\"zeta_lin >= 0.1\", \"t_settle_ms <= 200\"],\n"
    " \"groups\": [\n"
    "  {\"outer\": {\"p_set [bar]\": 100.0}, \"runs\": 5, \"failed\": 0,\n"
    "   \"measures\": {\"zeta_lin\": {\"count\": 5, \"q05\": 0.0421, \"q50\": 0.1234, "
    "\"q95\": 0.159},\n"
    "                \"t_settle_ms\": {\"count\": 4, \"q05\": 110, \"q50\": 120, \"q95\": 130}},\n"
    "   \"yield\": {\"met\": 4, \"of\": 5, \"share\": 0.8, \"wilson95\": [0.376, 0.964]}},\n"
    "  {\"outer\": {\"p_set [bar]\": 192.0}, \"runs\": 3, \"failed\": 1,\n"
    "   \"measures\": {\"zeta_lin\": {\"q05\": 0.05, \"q50\": 0.06, \"q95\": 0.07},\n"
    "                \"t_settle_ms\": {\"q05\": 140, \"q50\": 150, \"q95\": 170}},\n"
    "   \"yield\": {\"met\": 0, \"of\": 2, \"share\": 0.0, \"wilson95\": [0.0, 0.658]}}]}\n";

#define N_CLAIMS 7
#define N_CLAIMS_MET 4

/* report_md with %ROOT% replaced. */
static void write_source(const char *rel, const char *text)
{
    struct report_buf b;
    report_buf_init(&b);
    for (const char *p = text; *p;) {
        const char *q = strstr(p, "%ROOT%");
        if (!q) {
            report_buf_add(&b, p);
            break;
        }
        report_buf_addn(&b, p, (size_t)(q - p));
        report_buf_add(&b, root);
        p = q + 6;
    }
    write_text(rel, b.s);
    report_buf_free(&b);
}

static int make_fixtures(void)
{
    snprintf(root, sizeof root, "/tmp/prv-report-test-XXXXXX");
    if (!mkdtemp(root))
        return -1;
    const char *dirs[] = {"data", "figures", "cases", "cases/valves", "out"};
    for (size_t i = 0; i < sizeof dirs / sizeof dirs[0]; i++) {
        char path[512];
        path_in(path, sizeof path, dirs[i]);
        if (mkdir(path, 0755) != 0)
            return -1;
    }
    for (size_t i = 0; i < N_CASES; i++)
        write_metrics(&cases[i]);
    write_figure("pressures", 0.2);
    write_figure("step", 0.8);
    write_text("cases/valves/paper.ini", valve_ini);
    write_text("cases/transient-100bar.ini", "[case]\nvalve = valves/paper.ini\nrun = transient\n");
    write_text("calib.md", included_md);
    write_text("claims.ini", claims_ini);
    write_text("data/tiny.study.csv", tiny_study);
    write_text("data/tiny.summary.json", tiny_summary);
    write_source("report.md", report_md);
    return 0;
}

/* ---- Building -------------------------------------------------------------- */

static int build(const char *source_rel, const char *out_rel, const char *epoch, char *err,
                 size_t errlen)
{
    char source[512], data[512], figures[512], casesdir[512], out[512];
    path_in(source, sizeof source, source_rel);
    path_in(data, sizeof data, "data");
    path_in(figures, sizeof figures, "figures");
    path_in(casesdir, sizeof casesdir, "cases");
    path_in(out, sizeof out, out_rel);
    struct report_opts o = {source, data, figures, casesdir, out, epoch, "test", "prv report test"};
    return report_build(&o, err, errlen);
}

static char *read_out(const char *rel)
{
    char path[512];
    path_in(path, sizeof path, rel);
    return report_read_file(path, NULL, NULL, 0);
}

static int count(const char *hay, const char *needle)
{
    int n = 0;
    for (const char *p = hay; (p = strstr(p, needle)) != NULL; p += strlen(needle))
        n++;
    return n;
}

/* The number printed after MARKER (e.g. "VAL1["). */
static double value_after(const char *html, const char *marker)
{
    const char *p = strstr(html, marker);
    if (!p)
        return -12345.0;
    return strtod(p + strlen(marker), NULL);
}

static void test_build(struct tally *t)
{
    char err[4096] = "";
    int rc = build("report.md", "out/report.html", "1714521600", err, sizeof err);
    CHECK(t, rc == 0, "build: %s", err);
    char *html = read_out("out/report.html");
    CHECK(t, html != NULL, "report written");
    if (!html)
        return;
    CHECK(t, count(html, "data:image/svg+xml;base64,") == N_FIGURE_BLOCKS,
          "%d figures embedded, want %d", count(html, "data:image/svg+xml;base64,"),
          N_FIGURE_BLOCKS);
    CHECK(t, !strstr(html, "```prv") && !strstr(html, "language-prv"), "a prv block is left");
    CHECK(t, !strstr(html, "{{") && !strstr(html, "}}"), "an inline value is left");
    CHECK(t, !strstr(html, "@fig-") && !strstr(html, "@tab-"), "a reference is left");
    CHECK(t, !strstr(html, "<svg"), "figures are data URIs, not inlined SVG");
    /* Inline values are the metrics files' numbers. */
    CHECK_NEAR(t, value_after(html, "VAL1["), 100.04, 0.005, "VAL1 p_settled");
    CHECK_NEAR(t, value_after(html, "VAL2["), 3.125, 0.0005, "VAL2 overshoot");
    CHECK_NEAR(t, value_after(html, "VAL3["), 3999, 0, "VAL3 solver.steps");
    CHECK_NEAR(t, value_after(html, "VAL5["), 154.2, 0.05, "VAL5 in a GFM table");
    CHECK(t, strstr(html, "VAL4[<span class=\"na\"") != NULL, "null prints as a marked dash");
    /* Numbering in document order, references resolved before definitions. */
    CHECK(t, strstr(html, "<a href=\"#fig-step\">Figure 2</a>") != NULL, "forward reference");
    CHECK(t, strstr(html, "<a href=\"#fig-pressures\">Figure 1</a>") != NULL, "reference");
    CHECK(t, strstr(html, "<a href=\"#tab-metrics\">Table 1</a>") != NULL, "table reference");
    CHECK(t, strstr(html, "id=\"fig-pressures\"") && strstr(html, "id=\"tab-claims\""), "anchors");
    CHECK(t, strstr(html, "<span class=\"label\">Figure 1.</span> Pressures at <em>100 bar</em>"),
          "caption is Markdown with its number");
    CHECK(t, strstr(html, "settles at 100.0 bar"), "inline value in a caption");
    /* Contents and numbered headings; the date comes from SOURCE_DATE_EPOCH. */
    CHECK(t, strstr(html, "<nav class=\"toc\""), "contents");
    CHECK(t, strstr(html, "<span class=\"secno\">1.1</span>A subsection"), "numbered h3");
    CHECK(t, strstr(html, "date 2024-05-01"), "date from SOURCE_DATE_EPOCH");
    CHECK(t, strstr(html, "@media print") && strstr(html, "size:A4"), "print style sheet");
    free(html);
}

static void test_tables(struct tally *t)
{
    char *html = read_out("out/report.html");
    if (!html)
        return;
    /* Metrics table: headers with units, explicit format, nulls. */
    CHECK(t, strstr(html, "T<sub>s</sub></span> <span class=\"unit\">[ms]</span>"),
          "header: the measure table's symbol and unit");
    CHECK(t, strstr(html, "<td class=\"num\">3.125</td>"), "column format %%.3f");
    CHECK(t, strstr(html, "<td class=\"num\">154.2</td>"), "default ms format");
    CHECK(t, count(html, "<td class=\"num na\"") == 4, "3 null periods + 1 null settle: %d",
          count(html, "<td class=\"num na\""));
    /* Every parameter of the one table is listed. */
    size_t n;
    const struct param_def *defs = param_table(&n);
    for (size_t i = 0; i < n; i++) {
        char want[96];
        snprintf(want, sizeof want, "<td><code>%s</code></td>", defs[i].name);
        CHECK(t, strstr(html, want) != NULL, "parameter %s is missing", defs[i].name);
    }
    CHECK(t, count(html, "A, calibrated") == 2, "two calibrated parameters: %d",
          count(html, "A, calibrated"));
    CHECK(t, strstr(html, "0.6005 mm"), "the valve file's value, not the default");
    /* Claims: a row per claim with its verdict, and the verdicts counted per basis. */
    CHECK(t, count(html, "<tr class=\"met\">") == N_CLAIMS_MET, "reproduced rows %d",
          count(html, "<tr class=\"met\">"));
    CHECK(t, count(html, "<tr class=\"miss\">") == 1 && count(html, "<tr class=\"partly\">") == 1 &&
                 count(html, "<tr class=\"noeffect\">") == 1,
          "one not reproduced, one partly, one without measurable effect");
    CHECK(t, strstr(html, "<strong>predicted</strong>: 1 of 4 reproduced, 1 partly, 1 not "
                          "reproduced, 1 no measurable effect; <strong>structural</strong>: 1 of "
                          "1 reproduced; <strong>fitted</strong>: 2 of 2 reproduced."),
          "claims summary per basis");
    CHECK(t, strstr(html, "min 110 ms at h = 0.05 mm"), "the optimum read off the study table");
    CHECK(t, strstr(html, "The optimum is reproduced; the wrong one not reproduced."),
          "verdicts inline in the prose");
    char *csv = read_out("out/claims.csv");
    CHECK(t, csv && !strncmp(csv, "id,claim,paper,model,verdict,basis\n", 35) &&
                 strstr(csv, "\"optimum\",\"An optimum\",\"optimum\",\"min 110 ms at h = 0.05 "
                             "mm\",\"reproduced\",\"predicted\"\n"),
          "claims.csv beside the report: %.200s", csv ? csv : "(none)");
    free(csv);
    /* The study's summary: a row per outer point, quantiles and the yield. */
    CHECK(t, strstr(html, "id=\"tab-tolerance\""), "the study table is numbered");
    CHECK(t, strstr(html, "<td>p<sub>set</sub> = 100&#160;bar</td><td class=\"num\">5</td>"
                          "<td class=\"num\">0</td><td class=\"num\">0.1234<br>"),
          "study row: outer point, runs, failed, median");
    CHECK(t, strstr(html, "0.0421&#160;&ndash;&#160;0.159</span>"),
          "the 5 and 95 %% quantiles; every run has a ζ_lin, so no count");
    CHECK(t, strstr(html, "110&#160;&ndash;&#160;130<br>4 of 5 runs have it</span>") &&
                 count(html, "runs have it") == 1,
          "a measure that one run lacks (it never settled) says over how many runs it is");
    CHECK(t, strstr(html, "4 of 5: 80.0&#160;%") && strstr(html, "37.6&#160;&ndash;&#160;96.4&#160;%"),
          "the yield with its Wilson interval");
    CHECK(t, strstr(html, "&#950;<sub>lin</sub> &#8805; 0.1, T<sub>s</sub> &#8804; 200&#160;ms"),
          "the spec in the header, in the measures' symbols");
    /* Solver table and the include with demoted headings. */
    CHECK(t, strstr(html, "<td class=\"num\">4321</td>") && strstr(html, "SUNDIALS CVODE 6.5.0"),
          "solver statistics");
    CHECK(t, strstr(html, "<h3>Calibration record</h3>") && strstr(html, "<h4>Targets</h4>"),
          "included headings demoted below h2");
    /* Provenance. */
    CHECK(t, strstr(html, "SHA-256") && strstr(html, "paper.ini") &&
             strstr(html, "transient-100bar.ini"), "case files hashed");
    CHECK(t, strstr(html, "cmark-gfm") && strstr(html, "GSL") && strstr(html, "SUNDIALS"),
          "library versions");
    CHECK(t, strstr(html, "pressures.svg") && strstr(html, "transient-192bar.metrics.json"),
          "inputs hashed");
    free(html);
}

static void test_deterministic(struct tally *t)
{
    char err[4096];
    CHECK(t, build("report.md", "out/again.html", "1714521600", err, sizeof err) == 0, "%s", err);
    char *a = read_out("out/report.html"), *b = read_out("out/again.html");
    CHECK(t, a && b && !strcmp(a, b), "two builds with one SOURCE_DATE_EPOCH differ");
    free(b);
    CHECK(t, build("report.md", "out/unset.html", NULL, err, sizeof err) == 0, "%s", err);
    b = read_out("out/unset.html");
    CHECK(t, b && strstr(b, "date unset") && strcmp(a ? a : "", b) != 0, "date unset");
    free(a);
    free(b);
    CHECK(t, build("report.md", "out/bad.html", "yesterday", err, sizeof err) != 0,
          "a malformed SOURCE_DATE_EPOCH is refused");
}

/* A source that must fail on LINE with WANT in the message, writing nothing. */
static void fails(struct tally *t, const char *what, const char *source, int line,
                  const char *want)
{
    char err[4096] = "", out[512], needle[64];
    write_source("bad.md", source);
    int rc = build("bad.md", "out/bad.html", "0", err, sizeof err);
    CHECK(t, rc != 0, "%s: the build should fail", what);
    snprintf(needle, sizeof needle, "bad.md:%d: ", line);
    CHECK(t, strstr(err, needle) != NULL, "%s: '%s' does not name line %d", what, err, line);
    CHECK(t, strstr(err, want) != NULL, "%s: '%s' lacks '%s'", what, err, want);
    path_in(out, sizeof out, "out/bad.html");
    CHECK(t, !file_exists(out), "%s: a report was written", what);
}

/* A measures: list longer than the study table's buffer is refused; it was
 * copied into the 1 kB buffer first (a stack overflow, found by
 * fuzz_report; the input is in fuzz/regressions/report/). 20000 characters
 * reach the return address, so the test crashed before the fix without
 * sanitizers too. */
static void too_many_measures(struct tally *t)
{
    static const char head[] = "```prv study\nstudy: tiny\nmeasures: zeta_lin";
    size_t n = sizeof head - 1, len = n + 20000 + 6;
    char *source = malloc(len);
    if (!source)
        return;
    memcpy(source, head, n);
    for (; n + 10 < len - 6; n += 10)
        memcpy(source + n, ", zeta_lin", 10);
    memcpy(source + n, "\n```\n", 6); /* with its NUL */
    fails(t, "a long measures list", source, 3,
          "prv study: expected measures: KEY, KEY, ... (at most 1023 characters)");
    free(source);
}

static void test_errors(struct tally *t)
{
    fails(t, "unknown key", "# T\n\nText\n\nvalue {{transient-100bar.nope_ms:%.1f}}\n", 5,
          "unknown key 'nope_ms'");
    fails(t, "unknown case", "# T\n\n| a |\n|---|\n| {{no-such-case.p_settled_bar}} |\n", 5,
          "unknown case 'no-such-case'");
    fails(t, "unknown figure", "# T\n\n```prv figure\nname: nowhere\ncaption: x\n```\n", 4,
          "unknown figure 'nowhere'");
    fails(t, "unknown reference", "# T\n\nSee\n@fig-nowhere.\n", 4, "unknown reference '@fig-nowhere'");
    fails(t, "unknown table reference", "# T\n\n@tab-x\n", 3, "unknown reference");
    fails(t, "unknown directive", "# T\n\n\n```prv chart\nname: x\n```\n", 4,
          "unknown directive");
    fails(t, "unknown column", "```prv table\ncases: transient-100bar\ncolumns: zeta\n```\n", 3,
          "unknown key 'zeta'");
    fails(t, "bad format", "x {{transient-100bar.p_settled_bar:%s}}\n", 1, "bad format");
    write_text("bad-claims.ini", "[a]\nstatement = P1\nclaim = x\npaper = y\nbasis = fitted\n"
                                 "test = transient-100bar.t_settle_ms ~ 100 +- 1\n");
    fails(t, "fitted without a target", "```prv claims\nfile: bad-claims.ini\n```\n", 2,
          "bad-claims.ini:5: [a] basis: a fitted claim names its calibration targets");
    write_text("bad-claims.ini", "[a]\nstatement = P1\nclaim = x\npaper = y\nbasis = predicted\n"
                                 "test = transient-100bar.t_settle_ms > 1,\n  transient-100bar.zz_ms < 1\n");
    fails(t, "claim on unknown key", "\n```prv claims\nfile: bad-claims.ini\n```\n", 3,
          "bad-claims.ini:7: [a] test: unknown key");
    fails(t, "duplicate figure",
          "```prv figure\nname: step\ncaption: a\n```\n\n```prv figure\nname: step\n```\n", 7,
          "defined twice");
    fails(t, "unknown field", "```prv figure\nname: step\ncolour: red\n```\n", 3,
          "unknown field 'colour'");
    fails(t, "unclosed value", "a\n\nb {{transient-100bar.p_settled_bar\n", 3, "without '}}'");
    fails(t, "reference in a caption",
          "```prv figure\nname: step\ncaption: see\n  @fig-elsewhere\n```\n", 3,
          "unknown reference");
    fails(t, "missing include", "# T\n\n```prv include\nfile: /nonexistent/x.md\n```\n", 4,
          "No such file");
    fails(t, "unknown study", "# T\n\n```prv study\nstudy: none\nmeasures: zeta_lin\n```\n", 4,
          "unknown study 'none'");
    fails(t, "unknown study measure",
          "```prv study\nstudy: tiny\nmeasures: zeta_lin, nope_ms\n```\n", 1,
          "the summary has no measure 'nope_ms'");
    fails(t, "missing valve file", "```prv params\nvalve: valves/none.ini\n```\n", 2,
          "prv params");
    /* Only a regular file is read: a device such as /dev/zero never ends
     * (prv report ran on, deaf to Ctrl-C), /dev/null read as an empty
     * document, a folder gave "Input/output error". */
    fails(t, "include of a device", "# T\n\n```prv include\nfile: /dev/null\n```\n", 4,
          "prv include: /dev/null: not a regular file (a character device)");
    fails(t, "include of a folder", "# T\n\n```prv include\nfile: /tmp\n```\n", 4,
          "prv include: /tmp: not a regular file (a directory)");
    too_many_measures(t);
}

/* A trend with a number on the left (analysis/claim.h: A and B are NAME.KEY
 * or a number) is judged as its mirror is, the number in the measure's
 * unit. The report printed the number as "" and refused the claim with
 * "'': expected CASE.KEY or a number". */
static void number_on_the_left(struct tally *t)
{
    write_text("left-claims.ini",
               "[below]\nstatement = P3\nclaim = Slower than 100 ms\npaper = slow\n"
               "basis = predicted\ntest = 100 < transient-100bar.t_settle_ms\n"
               "[above]\nstatement = P3\nclaim = Faster than 100 ms\npaper = fast\n"
               "basis = predicted\ntest = 100 > transient-100bar.t_settle_ms\n");
    write_source("left.md", "```prv claims\nfile: left-claims.ini\ncsv: left-claims.csv\n```\n");
    char err[4096] = "";
    CHECK(t, build("left.md", "out/left.html", "0", err, sizeof err) == 0,
          "a number on the left of a trend: %s", err);
    char *csv = read_out("out/left-claims.csv");
    CHECK(t, csv && strstr(csv, "\"below\",\"Slower than 100 ms\",\"slow\",\"100 ms vs 116 ms\","
                               "\"reproduced\",\"predicted\"\n") &&
                 strstr(csv, "\"above\",\"Faster than 100 ms\",\"fast\",\"100 ms vs 116 ms\","
                             "\"not reproduced\",\"predicted\"\n"),
          "the number in the measure's unit, judged against it: %s", csv ? csv : "(none)");
    free(csv);
}

/* The spec's conditions with each of their four comparisons, in the
 * yield's heading: the report wrote every comparison but >= as <=, so that
 * "zeta_lin > 0.1" read "ζ_lin ≤ 0.1". One it does not know stays as written. */
static void spec_comparisons(struct tally *t)
{
    write_text("data/ops.summary.json",
               "{\"study\": \"ops\", \"runs\": 5, \"failed\": 0,\n"
               " \"spec\": [\"zeta_lin > 0.1\", \"t_settle_ms < 200\", \"overshoot_bar <= 5\",\n"
               "          \"p_peak_bar >= 90\", \"zeta_lin == 0.2\"],\n"
               " \"groups\": [{\"outer\": {}, \"runs\": 5, \"failed\": 0,\n"
               "   \"measures\": {\"zeta_lin\": {\"q05\": 0.05, \"q50\": 0.06, \"q95\": 0.07}},\n"
               "   \"yield\": {\"met\": 4, \"of\": 5, \"share\": 0.8, \"wilson95\": [0.376, 0.964]}}]}\n");
    write_source("ops.md", "```prv study\nstudy: ops\nmeasures: zeta_lin\n```\n");
    char err[4096] = "";
    CHECK(t, build("ops.md", "out/ops.html", "0", err, sizeof err) == 0, "the spec's comparisons: %s",
          err);
    char *html = read_out("out/ops.html");
    CHECK(t, html && strstr(html, "&#950;<sub>lin</sub> &gt; 0.1, T<sub>s</sub> &lt; 200&#160;ms, "
                                  "P<sub>1</sub> &#8804; 5&#160;bar, p<sub>1,peak</sub> &#8805; 90&#160;bar, "
                                  "zeta_lin == 0.2<br>"),
          "each comparison as it is: %.300s", html && strstr(html, "yield<br>")
                                                ? strstr(html, "yield<br>") : "(none)");
    free(html);
}

/* ---- The command and the small modules -------------------------------------- */

static void test_command(struct tally *t)
{
    char source[512], data[512], figures[512], casesdir[512], out[512];
    path_in(source, sizeof source, "report.md");
    path_in(data, sizeof data, "data");
    path_in(figures, sizeof figures, "figures");
    path_in(casesdir, sizeof casesdir, "cases");
    path_in(out, sizeof out, "out/cmd/report.html");
    char *argv[] = {"report", source, "--data", data, "--figures", figures, "--cases", casesdir,
                    "-o", out, NULL};
    setenv("SOURCE_DATE_EPOCH", "1714521600", 1);
    CHECK(t, cmd_report(10, argv) == 0, "prv report exits 0");
    CHECK(t, file_exists(out), "prv report writes -o, creating its directory");
    char *bad_argv[] = {"report", source, "--data", data, NULL};
    CHECK(t, cmd_report(4, bad_argv) == 1, "missing options exit 1");
    unsetenv("SOURCE_DATE_EPOCH");
}

static void test_json(struct tally *t)
{
    struct report_json j;
    char err[512];
    int rc = report_json_parse("{\"a\": 1.5e2, \"n\": null, \"s\": \"x\\\"y\", \"o\": {\"k\": -3,"
                               " \"p\": {\"q\": true}}, \"z\": 0}", NULL, &j, err, sizeof err);
    CHECK(t, rc == 0, "parse: %s", err);
    if (rc == 0) {
        const struct report_json_entry *e = report_json_find(&j, "a");
        CHECK(t, e && e->type == RJ_NUMBER && e->number == 150, "number");
        e = report_json_find(&j, "n");
        CHECK(t, e && e->type == RJ_NULL && isnan(e->number), "null");
        e = report_json_find(&j, "s");
        CHECK(t, e && e->type == RJ_STRING && !strcmp(e->string, "x\"y"), "string");
        e = report_json_find(&j, "o.p.q");
        CHECK(t, e && e->type == RJ_BOOL && e->number == 1, "nested path");
        CHECK(t, report_json_find(&j, "o.k") && j.n == 6, "flat entries: %zu", j.n);
        report_json_free(&j);
    }
    /* The file's order, not the alphabet's; integers as numbers; \\u decoded. */
    rc = report_json_parse("{\"zeta\": 1, \"alpha\": 2, \"m\": {\"y\": 3, \"b\": 4},"
                           " \"unit\": \"\\u00b0C\"}", NULL, &j, err, sizeof err);
    CHECK(t, rc == 0 && j.n == 5 && !strcmp(j.entries[0].key, "zeta") &&
             !strcmp(j.entries[1].key, "alpha") && !strcmp(j.entries[2].key, "m.y") &&
             !strcmp(j.entries[3].key, "m.b") && j.entries[3].number == 4,
          "key order: %s", rc == 0 && j.n ? j.entries[0].key : err);
    CHECK(t, rc == 0 && j.n == 5 && !strcmp(j.entries[4].string, "\xc2\xb0" "C"), "\\u00b0 is a degree sign");
    if (rc == 0)
        report_json_free(&j);
    /* Arrays (the provenance's files) by index: "files.0.path". */
    rc = report_json_parse("{\"files\": [{\"path\": \"a.ini\"}, {\"path\": \"b.ini\"}], "
                           "\"sets\": [\"h=1mm\"], \"none\": []}", NULL, &j, err, sizeof err);
    const struct report_json_entry *e1 = rc == 0 ? report_json_find(&j, "files.1.path") : NULL;
    const struct report_json_entry *e2 = rc == 0 ? report_json_find(&j, "sets.0") : NULL;
    CHECK(t, e1 && e1->type == RJ_STRING && !strcmp(e1->string, "b.ini") && e2 &&
             !strcmp(e2->string, "h=1mm") && j.n == 3,
          "arrays by index: %s", rc == 0 ? "" : err);
    if (rc == 0)
        report_json_free(&j);
    /* jansson's line and column: the end of the offending token. */
    CHECK(t, report_json_parse("{\"a\": 1,\n \"b\" 2}", NULL, &j, err, sizeof err) != 0 &&
             !strcmp(err, "line 2, column 6: ':' expected near '2'"), "missing colon: %s", err);
    CHECK(t, report_json_parse("{\"a\": 1} x", NULL, &j, err, sizeof err) != 0 &&
             strstr(err, "line 1, column 10: end of file expected"), "trailing text: %s", err);
    CHECK(t, report_json_parse("{\"a\": 1, \"a\": 2}", NULL, &j, err, sizeof err) != 0 &&
             strstr(err, "duplicate object key"), "a key twice: %s", err);
    CHECK(t, report_json_parse("[1, 2]", "m.json", &j, err, sizeof err) != 0 &&
             !strcmp(err, "m.json: expected an object {...} of metrics"), "not an object: %s", err);
    /* Two members that flatten to one dotted key are a key given twice:
     * {{NAME.o.k}} would otherwise read whichever came first. The first was
     * found by make fuzz (fuzz/regressions/json/): an object named "" puts
     * its members at the top. */
    rc = report_json_parse("{\"\":{\"sol\":0},\"sol\":0}", "m.json", &j, err, sizeof err);
    CHECK(t, rc != 0 && !strcmp(err, "m.json: 'sol' is given twice (a nested key reads as "
                                     "'OUTER.KEY', an array's element as 'ARRAY.N')"),
          "an object named \"\": %s", err);
    if (rc == 0)
        report_json_free(&j);
    rc = report_json_parse("{\"o.k\": 1, \"o\": {\"k\": 2}}", NULL, &j, err, sizeof err);
    CHECK(t, rc != 0 && strstr(err, "'o.k' is given twice"), "a dotted key and a nested one: %s",
          err);
    if (rc == 0)
        report_json_free(&j);
    rc = report_json_parse("{\"a\": [1], \"a.0\": 2}", NULL, &j, err, sizeof err);
    CHECK(t, rc != 0 && strstr(err, "'a.0' is given twice"), "an array and a dotted key: %s", err);
    if (rc == 0)
        report_json_free(&j);
}

/* A metrics file that is not JSON: the error names the file, the line and
 * the column, through the report as through the reader. */
static void test_json_file(struct tally *t)
{
    char path[512], err[1024];
    struct report_json j;
    path_in(path, sizeof path, "data/broken.metrics.json");
    write_text("data/broken.metrics.json", "{\n  \"p_peak_bar\": 112.5,\n  \"zeta\": tru\n}\n");
    CHECK(t, report_json_load(path, &j, err, sizeof err) != 0, "broken file refused");
    char want[600];
    snprintf(want, sizeof want, "%s:3:13: invalid token near 'tru'", path);
    CHECK(t, !strcmp(err, want), "got '%s', want '%s'", err, want);
    write_source("broken.md", "# T\n\nPeak {{broken.p_peak_bar:%.1f}} bar.\n");
    CHECK(t, build("broken.md", "out/broken.html", NULL, err, sizeof err) != 0 &&
             strstr(err, "broken.md:3:") && strstr(err, want), "through the report: %s", err);
    CHECK(t, report_json_load("/nonexistent/x.json", &j, err, sizeof err) != 0 &&
             strstr(err, "/nonexistent/x.json: No such file"), "missing file: %s", err);
}

static void test_format(struct tally *t)
{
    char out[64];
    report_format_value(3.14159, "%.2f", out, sizeof out);
    CHECK(t, !strcmp(out, "3.14"), "%s", out);
    report_format_value(41.6, "%d", out, sizeof out);
    CHECK(t, !strcmp(out, "42"), "%%d rounds: %s", out);
    report_format_value(NAN, "%.1f", out, sizeof out);
    CHECK(t, !strcmp(out, REPORT_NA), "NaN is a dash");
    report_format_value(-0.001, "%.1f", out, sizeof out);
    CHECK(t, !strcmp(out, "0.0"), "no negative zero: %s", out);
    report_format_display(-0.0211, "%.3f", out, sizeof out);
    CHECK(t, !strcmp(out, "\xe2\x88\x92" "0.021"), "a reader's minus sign: %s", out);
    report_format_display(-0.001, "%.1f", out, sizeof out);
    CHECK(t, !strcmp(out, "0.0"), "no negative zero for a reader either: %s", out);
    report_format_display(2.5, "%.1f", out, sizeof out);
    CHECK(t, !strcmp(out, "2.5"), "a positive value as it is: %s", out);
    char tight[8]; /* "−12.5" and its terminator: 8 bytes */
    report_format_display(-12.5, "%.1f", tight, sizeof tight);
    CHECK(t, !strcmp(tight, "\xe2\x88\x92" "12.5"), "the sign fits exactly: %s", tight);
    report_format_display(-123.5, "%.1f", tight, sizeof tight);
    CHECK(t, !strcmp(tight, "-123.5"), "a hyphen where the sign does not fit: %s", tight);
    CHECK(t, !report_format_ok("%s") && !report_format_ok("%.1f%n") && !report_format_ok("x%f"),
          "only one numeric conversion");
    CHECK(t, report_format_ok("%+8.3e") && report_format_ok("%g"), "flags, width, precision");
    CHECK(t, !strcmp(report_key_unit("overshoot_pct"), "%") &&
             !strcmp(report_key_unit("x0_mm"), "mm") && !strcmp(report_key_unit("zeta"), ""),
          "units from suffixes");
    struct report_buf b;
    report_buf_init(&b);
    report_buf_base64(&b, (const unsigned char *)"prvsim!", 7);
    CHECK(t, b.s && !strcmp(b.s, "cHJ2c2ltIQ=="), "base64: %s", b.s ? b.s : "");
    report_buf_free(&b);
}

int main(void)
{
    struct tally t = {0, 0};
    test_json(&t);
    test_format(&t);
    if (make_fixtures() != 0) {
        fprintf(stderr, "fixtures: %s\n", strerror(errno));
        t.failed++;
        return tally_report(&t, "report");
    }
    test_build(&t);
    test_tables(&t);
    test_deterministic(&t);
    test_errors(&t);
    number_on_the_left(&t);
    spec_comparisons(&t);
    test_command(&t);
    test_json_file(&t);
    if (!getenv("PRV_KEEP_FIXTURES"))
        remove_scratch(root, "/tmp/prv-report-test-");
    else
        printf("fixtures kept in %s\n", root);
    return tally_report(&t, "report");
}

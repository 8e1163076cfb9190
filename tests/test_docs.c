/* test_docs.c — the repository stands on its own, and docs/model.md is what
 * the code cites.
 *
 * Over every file git knows (tracked, or new and not ignored):
 *   - no file points outside the repository (a sibling "shared" folder, an
 *     absolute path of the machine it was written on);
 *   - the model is named by its path, docs/model.md, never bare;
 *   - every citation of docs/model.md (the file, a section sign and a
 *     heading, then labels such as (F2)) names a heading and labels that
 *     docs/model.md has.
 * And docs/model.md's parameter tables agree with the one parameter table
 * (model/params.h) and with cases/valves/paper.ini: every key has one row
 * with its default, its paper-valve value and its source. LICENSE is the
 * GPL version 3, and CITATION.cff cites this version under it.
 *
 * The scanners are tried first on small texts with known faults, so that a
 * scanner that finds nothing cannot pass for a clean tree. */
#include <ctype.h>
#include <stdarg.h>
#include <stdlib.h>
#include <string.h>

#include "cli/commands.h"
#include "harness.h"
#include "load.h"
#include "shell.h"

/* Needles are split in two so that this file does not contain them. */
static const char *const OUTSIDE[] = {
    "../" "shared", "/work" "/", "shared/" "model", "shared/" "paper", "shared " "folder",
};
#define N_OUTSIDE (sizeof OUTSIDE / sizeof OUTSIDE[0])

static const char MODEL_NAME[] = "model" ".md";
static const char MODEL_PATH[] = "docs/" "model" ".md";
static const char SECTION_SIGN[] = "\xc2\xa7"; /* § in UTF-8 */

#define MAX_HEADINGS 128
#define MAX_LABELS 256
#define NAME_LEN 96

/* What docs/model.md offers to cite. */
struct doc_index {
    char headings[MAX_HEADINGS][NAME_LEN];
    size_t n_headings;
    char labels[MAX_LABELS][16];
    size_t n_labels;
    int duplicates; /* labels defined more than once */
};

/* ---- Text helpers -------------------------------------------------------------- */

/* All of fp, NUL-terminated (it may hold NULs of its own); NULL when out of memory. */
static char *slurp(FILE *fp, size_t *len)
{
    size_t cap = 4096, n = 0;
    char *buf = malloc(cap);
    for (size_t got; buf && (got = fread(buf + n, 1, cap - n - 1, fp)) > 0;) {
        n += got;
        if (n + 1 < cap)
            continue;
        char *grown = realloc(buf, 2 * cap);
        if (!grown)
            free(buf);
        buf = grown;
        cap *= 2;
    }
    if (buf)
        buf[n] = '\0';
    *len = n;
    return buf;
}

static int is_binary(const char *buf, size_t len)
{
    return memchr(buf, '\0', len < 8000 ? len : 8000) != NULL;
}

static int line_of(const char *text, const char *at)
{
    int line = 1;
    for (const char *p = text; p < at; p++)
        line += *p == '\n';
    return line;
}

static const char *line_end(const char *p)
{
    const char *nl = strchr(p, '\n');
    return nl ? nl : p + strlen(p);
}

/* The start of the line after p's, or NULL at the end. */
static const char *next_line(const char *p)
{
    const char *nl = strchr(p, '\n');
    return nl && nl[1] ? nl + 1 : NULL;
}

/* How much of the text at p a message quotes: up to 40 bytes, not past its line. */
static int excerpt(const char *p)
{
    size_t n = (size_t)(line_end(p) - p);
    return n < 40 ? (int)n : 40;
}

static int is_word_char(char c)
{
    return isalnum((unsigned char)c) || c == '_' || c == '-';
}

/* One fault, printed as "NAME:LINE: what" (silent when name is NULL: the
 * planted faults of test_scanners). */
static void fault(const char *name, int line, const char *fmt, ...)
{
    if (!name)
        return;
    va_list ap;
    va_start(ap, fmt);
    fprintf(stderr, "  %s:%d: ", name, line);
    vfprintf(stderr, fmt, ap);
    fputc('\n', stderr);
    va_end(ap);
}

/* Length of a label "(F2)", "(R)", "(D10)", "(C1d)" at p, or 0. */
static size_t label_at(const char *p)
{
    if (p[0] != '(' || !isupper((unsigned char)p[1]))
        return 0;
    size_t i = 2;
    while (i < 4 && isdigit((unsigned char)p[i]))
        i++;
    if (islower((unsigned char)p[i]))
        i++;
    return p[i] == ')' ? i + 1 : 0;
}

/* ---- The index of docs/model.md ------------------------------------------------ */

static int has_label(const struct doc_index *ix, const char *label, size_t len)
{
    for (size_t i = 0; i < ix->n_labels; i++)
        if (strlen(ix->labels[i]) == len && strncmp(ix->labels[i], label, len) == 0)
            return 1;
    return 0;
}

static void add_label(struct doc_index *ix, const char *p, size_t len, const char *doc_name,
                      int line)
{
    if (has_label(ix, p, len)) {
        fault(doc_name, line, "label %.*s defined again", (int)len, p);
        ix->duplicates++;
    } else if (ix->n_labels < MAX_LABELS) {
        snprintf(ix->labels[ix->n_labels++], sizeof ix->labels[0], "%.*s", (int)len, p);
    }
}

static void add_heading(struct doc_index *ix, const char *p, const char *end)
{
    while (*p == '#')
        p++;
    while (p < end && *p == ' ')
        p++;
    while (end > p && end[-1] == ' ')
        end--;
    if (ix->n_headings < MAX_HEADINGS)
        snprintf(ix->headings[ix->n_headings++], NAME_LEN, "%.*s", (int)(end - p), p);
}

/* Headings are outside code fences. A label is defined where a line of a
 * code fence or the first cell of a table row begins with it, and the
 * paper's statements (P1), (P2) ... where a list item begins with one;
 * prose and other list items only refer to labels. */
static void doc_index_build(const char *doc, const char *doc_name, struct doc_index *ix)
{
    memset(ix, 0, sizeof *ix);
    int fenced = 0;
    for (const char *line = doc; line; line = next_line(line)) {
        const char *end = line_end(line), *p = line;
        while (p < end && *p == ' ')
            p++;
        if (strncmp(p, "```", 3) == 0) {
            fenced = !fenced;
            continue;
        }
        if (!fenced && *line == '#') {
            add_heading(ix, line, end);
            continue;
        }
        int item = !fenced && p + 2 < end && p[0] == '-' && p[1] == ' ';
        if (!fenced && *p != '|' && !item)
            continue;
        if (*p == '|' || item)
            for (p++; p < end && *p == ' '; p++) {}
        size_t len = label_at(p);
        if (len && (!item || p[1] == 'P'))
            add_label(ix, p, len, doc_name, line_of(doc, line));
    }
}

/* The heading that the text at p (just after "§") names: the longest
 * heading that p starts with, ending where a word ends. */
static const char *heading_at(const struct doc_index *ix, const char *p)
{
    const char *best = NULL;
    for (size_t i = 0; i < ix->n_headings; i++) {
        size_t n = strlen(ix->headings[i]);
        if (strncmp(p, ix->headings[i], n) == 0 && !isalnum((unsigned char)p[n]) &&
            (!best || n > strlen(best)))
            best = ix->headings[i];
    }
    return best;
}

/* ---- Scanners: each returns the number of faults, printing each one ------------ */

static int scan_outside(const char *text, const char *name)
{
    int faults = 0;
    for (size_t k = 0; k < N_OUTSIDE; k++)
        for (const char *p = strstr(text, OUTSIDE[k]); p; p = strstr(p + 1, OUTSIDE[k])) {
            fault(name, line_of(text, p), "refers outside the repository: \"%.*s\"",
                  excerpt(p), p);
            faults++;
        }
    return faults;
}

/* The model's file name standing alone, not as docs/model.md (nor as part of a
 * longer name). */
static int scan_bare(const char *text, const char *name)
{
    int faults = 0;
    size_t dir = strlen(MODEL_PATH) - strlen(MODEL_NAME);
    for (const char *p = strstr(text, MODEL_NAME); p; p = strstr(p + 1, MODEL_NAME)) {
        if (p > text && is_word_char(p[-1]))
            continue;
        if ((size_t)(p - text) >= dir && strncmp(p - dir, MODEL_PATH, dir) == 0)
            continue;
        fault(name, line_of(text, p), "names the model as \"%s\"; write %s", MODEL_NAME,
              MODEL_PATH);
        faults++;
    }
    return faults;
}

/* A "§Heading" at p (just after the sign): a fault unless docs/model.md has it.
 * Sets *after to where the name ends. */
static int check_heading_ref(const struct doc_index *ix, const char *text, const char *p,
                             const char *name, const char **after)
{
    const char *h = heading_at(ix, p);
    *after = h ? p + strlen(h) : p;
    if (h)
        return 0;
    fault(name, line_of(text, p), "no heading in %s matches \"%s%.*s\"", MODEL_PATH,
          SECTION_SIGN, excerpt(p), p);
    return 1;
}

/* Every citation of docs/model.md: a section sign, a heading and labels, on
 * the citation's line. */
static int scan_citations(const char *text, const char *name, const struct doc_index *ix)
{
    int faults = 0;
    size_t sign = strlen(SECTION_SIGN);
    for (const char *c = strstr(text, MODEL_PATH); c; c = strstr(c + 1, MODEL_PATH)) {
        const char *p = c + strlen(MODEL_PATH), *end = line_end(p);
        while (*p == '`' || *p == ' ')
            p++;
        if (strncmp(p, SECTION_SIGN, sign) == 0)
            faults += check_heading_ref(ix, text, p + sign, name, &p);
        for (; p < end; p++) {
            size_t len = label_at(p);
            if (len && !has_label(ix, p, len)) {
                fault(name, line_of(text, p), "%s has no label %.*s", MODEL_PATH, (int)len, p);
                faults++;
            }
        }
    }
    return faults;
}

/* Every "§Name" of docs/model.md itself ("§" alone, as in `§`, is no reference). */
static int scan_own_refs(const char *doc, const char *name, const struct doc_index *ix)
{
    int faults = 0;
    size_t sign = strlen(SECTION_SIGN);
    for (const char *p = strstr(doc, SECTION_SIGN); p; p = strstr(p + sign, SECTION_SIGN)) {
        const char *after;
        if (isalnum((unsigned char)p[sign]))
            faults += check_heading_ref(ix, doc, p + sign, name, &after);
    }
    return faults;
}

/* ---- The scanners on texts with known faults ---------------------------------- */

static const char SAMPLE_DOC[] =
    "# Model\n## Flows\n```text\n(F2)  Q2 = G_a (p1 - p2)\n# not a heading\n"
    "(C1d) dp1/dt\n```\n(M1) in prose is a reference\n## Seats and stops\n| (E1) | lift-off |\n";

static void test_scanners(struct tally *t)
{
    struct doc_index ix;
    doc_index_build(SAMPLE_DOC, NULL, &ix);
    CHECK(t, ix.n_headings == 3, "headings outside fences: %zu", ix.n_headings);
    CHECK(t, ix.n_labels == 3 && has_label(&ix, "(E1)", 4) && has_label(&ix, "(C1d)", 5),
          "labels in fences and first table cells, not in prose: %zu", ix.n_labels);
    CHECK(t, ix.duplicates == 0, "no duplicate labels in the sample");
    struct doc_index twice;
    doc_index_build("```\n(F2) a\n(F2) b\n```\n", NULL, &twice);
    CHECK(t, twice.duplicates == 1, "a label defined twice is found");

    CHECK(t, scan_outside("see ../" "shared" "/paper.txt for it", NULL) >= 1,
          "a sibling folder is found");
    CHECK(t, scan_outside("/* docs/model.md */", NULL) == 0, "docs/model.md is inside");
    CHECK(t, scan_bare("as `model" ".md` says", NULL) == 1, "a bare model name is found");
    CHECK(t, scan_bare("docs/model" ".md, paper.calibration.md, datamodel" ".md", NULL) == 0,
          "the path and other names pass");

    const char *good = "/* docs/model" ".md §Flows (F2); §Seats and stops, (E1) */";
    CHECK(t, scan_citations(good, NULL, &ix) == 0, "a good citation passes");
    CHECK(t, scan_citations("docs/model" ".md §Flowz (F2)", NULL, &ix) == 1,
          "an unknown heading is found");
    CHECK(t, scan_citations("docs/model" ".md §Flows (F9)", NULL, &ix) == 1,
          "an unknown label is found");
    CHECK(t, scan_citations("`docs/model" ".md` §Seats and stop", NULL, &ix) == 1,
          "a heading cut short is found");
    CHECK(t, scan_own_refs("see §Flows and §Seats and stops, but not `§`", NULL, &ix) == 0,
          "references inside the model pass");
    CHECK(t, scan_own_refs("see §Flow", NULL, &ix) == 1, "a wrong inside reference is found");
}

/* ---- The repository ------------------------------------------------------------ */

/* NUL-separated paths of every file git tracks or would track. */
static char *repository_files(size_t *len)
{
    FILE *p = popen("git ls-files -z --cached --others --exclude-standard 2>/dev/null", "r");
    if (!p)
        return NULL;
    char *names = slurp(p, len);
    pclose(p);
    return names;
}

static void check_file(struct tally *t, const char *path, const struct doc_index *ix)
{
    size_t len;
    char *text = slurp_file(path, &len);
    if (!text || is_binary(text, len)) {
        free(text); /* deleted in the work tree, or a PNG: nothing to read */
        return;
    }
    int faults = scan_outside(text, path) + scan_bare(text, path) +
                 scan_citations(text, path, ix);
    CHECK(t, faults == 0, "%s: %d faults (above)", path, faults);
    free(text);
}

static void test_repository(struct tally *t, const struct doc_index *ix)
{
    size_t len = 0;
    char *files = repository_files(&len);
    CHECK(t, files && len > 0, "git ls-files lists the repository (run from its top)");
    int n = 0, has_model = 0;
    for (size_t at = 0; files && at < len; at += strlen(files + at) + 1, n++) {
        check_file(t, files + at, ix);
        has_model |= strcmp(files + at, MODEL_PATH) == 0;
    }
    CHECK(t, has_model, "%s is one of the %d files", MODEL_PATH, n);
    free(files);
}

/* ---- The parameter tables ------------------------------------------------------ */

#define MAX_CELLS 8

/* Splits a table row "| a | b |" into trimmed cells; returns how many. */
static int split_row(const char *line, const char *end, char cells[MAX_CELLS][256])
{
    int n = 0;
    const char *p = line + 1;
    while (p < end && n < MAX_CELLS) {
        const char *bar = memchr(p, '|', (size_t)(end - p));
        if (!bar)
            break;
        const char *a = p, *b = bar;
        while (a < b && *a == ' ')
            a++;
        while (b > a && b[-1] == ' ')
            b--;
        snprintf(cells[n++], 256, "%.*s", (int)(b - a), a);
        p = bar + 1;
    }
    return n;
}

/* The cell holds want, alone or followed by a space and an explanation. */
static int cell_starts(const char *cell, const char *want)
{
    size_t n = strlen(want);
    return strncmp(cell, want, n) == 0 && (cell[n] == '\0' || cell[n] == ' ');
}

struct param_row {
    char cells[MAX_CELLS][256];
    int line;
};

/* The first line of the section "## Parameters", or NULL. */
static const char *parameters_section(const char *doc)
{
    const char *heading = strstr(doc, "\n## Parameters\n");
    return heading ? next_line(heading + 1) : NULL;
}

/* The rows of the tables under "## Parameters" whose key cell is `name`. */
static int find_rows(const char *doc, const char *name, struct param_row *row)
{
    char key[80];
    snprintf(key, sizeof key, "`%s`", name);
    int found = 0;
    for (const char *line = parameters_section(doc); line; line = next_line(line)) {
        if (strncmp(line, "## ", 3) == 0)
            break;
        char cells[MAX_CELLS][256];
        if (*line != '|' || split_row(line, line_end(line), cells) != 6 ||
            strcmp(cells[1], key) != 0)
            continue;
        if (found++ == 0) {
            memcpy(row->cells, cells, sizeof cells);
            row->line = line_of(doc, line);
        }
    }
    return found;
}

static void check_param_row(struct tally *t, const char *doc, const struct param_def *d,
                            const struct case_def *paper, size_t index)
{
    struct param_row row;
    int n = find_rows(doc, d->name, &row);
    CHECK(t, n == 1, "%s: %d rows for `%s` under Parameters, want 1", MODEL_PATH, n, d->name);
    if (n != 1)
        return;
    struct case_params defaults;
    params_defaults(&defaults);
    char def[128], ours[128];
    param_format_value(&defaults, d, def, sizeof def);
    param_format_value(&paper->params, d, ours, sizeof ours);
    CHECK(t, cell_starts(row.cells[2], def), "%s:%d: `%s` default \"%s\", params.c has \"%s\"",
          MODEL_PATH, row.line, d->name, row.cells[2], def);
    if (strcmp(def, ours) == 0)
        CHECK(t, row.cells[3][0] == '\0', "%s:%d: `%s`: paper.ini keeps the default, the "
              "paper valve cell says \"%s\"", MODEL_PATH, row.line, d->name, row.cells[3]);
    else
        CHECK(t, cell_starts(row.cells[3], ours), "%s:%d: `%s` paper valve \"%s\", paper.ini "
              "has \"%s\"", MODEL_PATH, row.line, d->name, row.cells[3], ours);
    size_t n_src = strlen(d->source);
    const char *src = row.cells[4];
    CHECK(t, strncmp(src, d->source, n_src) == 0 && (src[n_src] == '\0' || src[n_src] == ','),
          "%s:%d: `%s` source \"%s\", params.c has \"%s\"", MODEL_PATH, row.line, d->name, src,
          d->source);
    int calibrated = index < CASE_PARAMS_MAX && paper->calibrated[index];
    CHECK(t, (strstr(src, "calibrated") != NULL) == calibrated,
          "%s:%d: `%s` is %scalibrated in paper.ini, the source says \"%s\"", MODEL_PATH,
          row.line, d->name, calibrated ? "" : "not ", src);
}

/* Every row of the parameter tables names a parameter that exists. */
static void check_no_stale_rows(struct tally *t, const char *doc)
{
    const char *start = parameters_section(doc);
    CHECK(t, start != NULL, "%s has a Parameters section", MODEL_PATH);
    for (const char *line = start; line; line = next_line(line)) {
        if (strncmp(line, "## ", 3) == 0)
            break;
        char cells[MAX_CELLS][256];
        if (*line != '|' || split_row(line, line_end(line), cells) != 6 || cells[1][0] != '`')
            continue;
        char name[256];
        snprintf(name, sizeof name, "%.*s", (int)strlen(cells[1]) - 2, cells[1] + 1);
        CHECK(t, param_find(name) != NULL, "%s:%d: row for `%s`, which params.c does not have",
              MODEL_PATH, line_of(doc, line), name);
    }
}

static void test_parameter_tables(struct tally *t, const char *doc)
{
    struct case_def *paper = load_valve(t, "cases/valves/paper.ini");
    if (!paper)
        return;
    size_t n;
    const struct param_def *table = param_table(&n);
    for (size_t i = 0; i < n; i++)
        check_param_row(t, doc, &table[i], paper, i);
    check_no_stale_rows(t, doc);
    unload(paper);
}

/* ---- Licence and citation ------------------------------------------------------ */

/* The text has a line that is exactly want. */
static int has_line(const char *text, const char *want)
{
    size_t n = strlen(want);
    for (const char *line = text; line; line = next_line(line))
        if (strncmp(line, want, n) == 0 && (line[n] == '\n' || line[n] == '\0'))
            return 1;
    return 0;
}

static void test_licence_and_citation(struct tally *t)
{
    char *licence = slurp_file("LICENSE", NULL);
    CHECK(t, licence && strstr(licence, "GNU GENERAL PUBLIC LICENSE") &&
                 strstr(licence, "Version 3, 29 June 2007"),
          "LICENSE is the GNU GPL, version 3");
    free(licence);
    char *cff = slurp_file("CITATION.cff", NULL);
    char version[64];
    snprintf(version, sizeof version, "version: %s", PRV_VERSION);
    CHECK(t, cff && has_line(cff, "cff-version: 1.2.0"), "CITATION.cff is CFF 1.2.0");
    CHECK(t, cff && has_line(cff, version), "CITATION.cff cites prv %s (PRV_VERSION)",
          PRV_VERSION);
    CHECK(t, cff && has_line(cff, "license: GPL-3.0-or-later"),
          "CITATION.cff gives the licence of LICENSE and README");
    CHECK(t, cff && strstr(cff, "title: Simulation of Dynamics of a Compound Pressure Relief "
                                "Valve"), "CITATION.cff cites the paper by its title");
    free(cff);
}

int main(void)
{
    struct tally t = {0};
    test_scanners(&t);

    char *doc = slurp_file(MODEL_PATH, NULL);
    CHECK(&t, doc != NULL, "%s can be read (run from the repository's top)", MODEL_PATH);
    if (doc) {
        struct doc_index ix;
        doc_index_build(doc, MODEL_PATH, &ix);
        CHECK(&t, ix.duplicates == 0, "%s defines each label once", MODEL_PATH);
        CHECK(&t, ix.n_labels > 40 && ix.n_headings > 10, "%s: %zu labels, %zu headings",
              MODEL_PATH, ix.n_labels, ix.n_headings);
        CHECK(&t, scan_own_refs(doc, MODEL_PATH, &ix) == 0, "%s's own § references",
              MODEL_PATH);
        test_repository(&t, &ix);
        test_parameter_tables(&t, doc);
        free(doc);
    }
    test_licence_and_citation(&t);
    return tally_report(&t, "docs");
}

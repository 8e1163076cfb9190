/* fuzz_report.c — the report's directives and inline values (src/report/).
 *
 * The input is a report source. It is parsed as report.c parses it
 * (cmark-gfm, the table extension, source positions), and every fenced
 * block "prv TYPE" goes through the report's readers: its body through
 * report_block_parse with the fields report.c allows, its label through
 * report_labels_add, then the block's own reader (figure, table, params,
 * solver, study, claims, include), each writing its HTML into a buffer that
 * is dropped. Last, {{NAME.KEY:FMT}}, {{verdict:ID}} and @fig-/@tab-
 * references are expanded in the prose (report_inline_expand), captions
 * too.
 *
 * What `prv report` does besides is left out: ```prv provenance (it asks
 * git, two processes per input), the page and its output file. The readers
 * read the repository's cases/ (valve files) and report/ (the source's
 * folder: claims.ini), and the made-up metrics, study tables and figures of
 * report_data.h. A claims block's csv: goes into an output set of TMP/out
 * that is aborted after each input. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <cmark-gfm-core-extensions.h>
#include <cmark-gfm.h>

#include "fuzz.h"
#include "report/block.h"
#include "report/buf.h"
#include "report/claims.h"
#include "report/figure.h"
#include "report/inline.h"
#include "report/inputs.h"
#include "report/labels.h"
#include "report/params.h"
#include "report/studysum.h"
#include "report/table.h"
#include "report_data.h"
#include "util/outset.h"

enum kind { K_FIGURE, K_TABLE, K_PARAMS, K_SOLVER, K_STUDY, K_CLAIMS, K_INCLUDE, K_PROVENANCE };

/* The directives and their fields, as report.c's table has them. */
static const struct {
    const char *word;
    enum kind kind;
    const char *fields;
    int takes_rows;
} kinds[] = {
    {"figure", K_FIGURE, "name|caption", 0},
    {"table", K_TABLE, "name|caption|cases|columns", 0},
    {"params", K_PARAMS, "name|caption|valve", 0},
    {"solver", K_SOLVER, "name|caption|cases", 0},
    {"study", K_STUDY, "name|caption|study|measures", 0},
    {"claims", K_CLAIMS, "name|caption|file|csv", 0},
    {"include", K_INCLUDE, "file|demote", 0},
    {"provenance", K_PROVENANCE, "", 0},
};

struct run {
    struct report_inputs in;
    struct report_labels labels;
    struct outset os;
    char cases_dir[FUZZ_PATH_MAX], source_dir[FUZZ_PATH_MAX];
    struct report_err e;
};

static int find_kind(const char *info)
{
    char first[16] = "", second[32] = "", third[8] = "";
    if (!info || sscanf(info, "%15s %31s %7s", first, second, third) < 2 || strcmp(first, "prv")
        || third[0])
        return -1;
    for (size_t i = 0; i < sizeof kinds / sizeof kinds[0]; i++)
        if (!strcmp(kinds[i].word, second))
            return (int)i;
    return -1;
}

static int line_of(cmark_node *node, void *ctx)
{
    (void)ctx;
    for (cmark_node *p = node; p; p = cmark_node_parent(p))
        if (cmark_node_get_start_line(p) > 0)
            return cmark_node_get_start_line(p);
    return 0;
}

/* A caption's values and references, in a document of its own. */
static void expand_caption(struct run *r, const struct report_block *b)
{
    const struct report_field *cap = report_block_get(b, "caption");
    if (!cap)
        return;
    cmark_node *doc = cmark_parse_document(cap->value, strlen(cap->value), CMARK_OPT_DEFAULT);
    if (doc) {
        report_inline_expand(doc, &r->in, &r->labels, line_of, NULL, &r->e);
        cmark_node_free(doc);
    }
}

static int read_include(struct run *r, const struct report_block *b)
{
    const struct report_field *file = report_block_need(b, "file", &r->e);
    char msg[1024];
    size_t len;
    char *text = file ? report_inputs_read(&r->in, file->value, &len, msg, sizeof msg) : NULL;
    free(text);
    return text ? 0 : -1;
}

static int read_body(struct run *r, const struct report_block *b, enum kind kind,
                     struct report_buf *html)
{
    const struct report_field *name = report_block_get(b, "name");
    switch (kind) {
    case K_FIGURE:
        if (!report_block_need(b, "name", &r->e))
            return -1;
        return report_figure_html(&r->in, name->value, name->value, name->line, html, &r->e);
    case K_TABLE:
        return report_table_html(b, &r->in, html, &r->e);
    case K_PARAMS:
        return report_params_html(b, r->cases_dir, &r->in, html, &r->e);
    case K_SOLVER:
        return report_solver_html(b, &r->in, html, &r->e);
    case K_STUDY:
        return report_study_html(b, &r->in, html, &r->e);
    case K_CLAIMS:
        return report_claims_html(b, r->source_dir, &r->in, &r->os, html, &r->e);
    case K_INCLUDE:
        return read_include(r, b);
    default:
        return 0;
    }
}

static void directive(struct run *r, cmark_node *node, int k)
{
    struct report_block b;
    int line = cmark_node_get_start_line(node);
    if (report_block_parse(&b, kinds[k].word, cmark_node_get_literal(node), line,
                           kinds[k].fields, kinds[k].takes_rows, &r->e) == 0) {
        enum kind kind = kinds[k].kind;
        const struct report_field *name = report_block_get(&b, "name");
        int number = 0;
        if (kind <= K_CLAIMS)
            number = report_labels_add(&r->labels, kind == K_FIGURE ? LABEL_FIGURE : LABEL_TABLE,
                                       name ? name->value : "", name ? name->line : line, &r->e);
        struct report_buf html;
        report_buf_init(&html);
        if (number >= 0 && read_body(r, &b, kind, &html) == 0)
            expand_caption(r, &b);
        report_buf_free(&html);
    }
    report_block_free(&b);
}

static void directives(struct run *r, cmark_node *doc)
{
    cmark_iter *it = cmark_iter_new(doc);
    cmark_event_type ev;
    while ((ev = cmark_iter_next(it)) != CMARK_EVENT_DONE) {
        cmark_node *node = cmark_iter_get_node(it);
        if (ev != CMARK_EVENT_ENTER || cmark_node_get_type(node) != CMARK_NODE_CODE_BLOCK)
            continue;
        int k = find_kind(cmark_node_get_fence_info(node));
        if (k >= 0)
            directive(r, node, k);
    }
    cmark_iter_free(it);
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    char data_dir[FUZZ_PATH_MAX], figures_dir[FUZZ_PATH_MAX], out_dir[FUZZ_PATH_MAX];
    char err[1024];
    fuzz_report_data(data_dir, figures_dir);
    fuzz_tmp_path(out_dir, "out");
    struct run *r = calloc(1, sizeof *r);
    if (!r)
        return 0;
    if (outset_open(&r->os, out_dir, err, sizeof err) != 0) {
        fprintf(stderr, "fuzz_report: %s\n", err);
        abort();
    }
    fuzz_root_path(r->cases_dir, "cases");
    fuzz_root_path(r->source_dir, "report");
    report_inputs_init(&r->in, data_dir, figures_dir);
    cmark_gfm_core_extensions_ensure_registered();
    cmark_parser *parser = cmark_parser_new(CMARK_OPT_SOURCEPOS);
    cmark_parser_attach_syntax_extension(parser, cmark_find_syntax_extension("table"));
    cmark_parser_feed(parser, (const char *)data, size);
    cmark_node *doc = cmark_parser_finish(parser);
    if (doc) {
        directives(r, doc);
        report_inline_expand(doc, &r->in, &r->labels, line_of, NULL, &r->e);
        cmark_node_free(doc);
    }
    cmark_parser_free(parser);
    report_inputs_free(&r->in);
    outset_abort(&r->os);
    free(r);
    return 0;
}

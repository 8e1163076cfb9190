/* report.c — directive expansion on the Markdown tree, and the HTML file. */
#include "report/report.h"

#include <ctype.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <cmark-gfm-core-extensions.h>
#include <cmark-gfm.h>

#include "report/buf.h"
#include "report/claims.h"
#include "report/studysum.h"
#include "report/figure.h"
#include "report/html.h"
#include "report/inline.h"
#include "report/labels.h"
#include "report/params.h"
#include "report/provenance.h"
#include "report/table.h"
#include "util/error.h"
#include "util/interrupt.h"
#include "util/outset.h"

#define MAX_DIRECTIVES 256
#define RENDER_OPTS CMARK_OPT_UNSAFE

enum dtype { D_FIGURE, D_TABLE, D_PARAMS, D_SOLVER, D_STUDY, D_CLAIMS, D_INCLUDE, D_PROVENANCE };

struct dspec {
    const char *word;
    enum dtype type;
    const char *fields;
    int takes_rows;
    const char *default_caption;
};

static const struct dspec specs[] = {
    {"figure", D_FIGURE, "name|caption", 0, NULL},
    {"table", D_TABLE, "name|caption|cases|columns", 0, NULL},
    {"params", D_PARAMS, "name|caption|valve", 0,
     "The parameters of the model: the value used, its allowed range, its source and "
     "where it is set."},
    {"solver", D_SOLVER, "name|caption|cases", 0, "CVODE's statistics per case."},
    {"study", D_STUDY, "name|caption|study|measures", 0, "The measures of a study."},
    {"claims", D_CLAIMS, "name|caption|file|csv", 0, "The paper's statements against the model."},
    {"include", D_INCLUDE, "file|demote", 0, NULL},
    {"provenance", D_PROVENANCE, "", 0, NULL},
};

struct directive {
    cmark_node *node;
    const struct dspec *spec;
    struct report_block block;
    int number;           /* Figure or Table number; 0 for the others */
    int heading_level;    /* of the last heading before it */
};

struct caption_line {
    cmark_node *para;
    int line;
};

struct ctx {
    const struct report_opts *o;
    cmark_parser *parser;
    cmark_node *doc;
    struct report_inputs in;
    struct report_labels labels;
    struct directive dirs[MAX_DIRECTIVES];
    int n_dirs;
    struct caption_line caps[MAX_DIRECTIVES];
    int n_caps;
    struct report_toc_entry toc[REPORT_TOC_MAX];
    int n_toc;
    cmark_node *front;    /* the block after the title: meta line and contents */
    char title[512];
    char date[32];
    struct report_provenance prov;
    struct report_err e;
    FILE *out;            /* OUT.html in its output set */
    struct outset *os;    /* that set: the claims' CSV goes beside it */
    char source_dir[4096];/* the report source's folder */
};

/* ---- Pass 1: directives and labels --------------------------------------- */

static const struct dspec *find_spec(const char *word)
{
    for (size_t i = 0; i < sizeof specs / sizeof specs[0]; i++)
        if (!strcmp(specs[i].word, word))
            return &specs[i];
    return NULL;
}

/* "prv TYPE": the spec, NULL for other code blocks; sets *bad on "prv ..." errors. */
static const struct dspec *directive_spec(const char *info, int line, struct report_err *e,
                                          int *bad)
{
    char first[16] = "", second[32] = "", third[8] = "";
    *bad = 0;
    if (!info || sscanf(info, "%15s %31s %7s", first, second, third) < 1 || strcmp(first, "prv"))
        return NULL;
    const struct dspec *s = second[0] && !third[0] ? find_spec(second) : NULL;
    if (!s) {
        *bad = 1;
        report_fail(e, line, "unknown directive '```%s' (expected prv figure, table, params, "
                    "solver, claims, include or provenance)", info);
    }
    return s;
}

static int register_directive(struct ctx *c, cmark_node *node, const struct dspec *s, int level)
{
    if (c->n_dirs == MAX_DIRECTIVES) {
        report_fail(&c->e, cmark_node_get_start_line(node), "more than %d directives",
                    MAX_DIRECTIVES);
        return -1;
    }
    struct directive *d = &c->dirs[c->n_dirs];
    int line = cmark_node_get_start_line(node);
    if (report_block_parse(&d->block, s->word, cmark_node_get_literal(node), line, s->fields,
                           s->takes_rows, &c->e) != 0) {
        report_block_free(&d->block);
        return -1;
    }
    c->n_dirs++;
    d->node = node;
    d->spec = s;
    d->heading_level = level;
    d->number = 0;
    if (s->type > D_CLAIMS)
        return 0;
    const struct report_field *name = report_block_get(&d->block, "name");
    if (s->type == D_FIGURE && !report_block_need(&d->block, "name", &c->e))
        return -1;
    enum report_label_kind kind = s->type == D_FIGURE ? LABEL_FIGURE : LABEL_TABLE;
    d->number = report_labels_add(&c->labels, kind, name ? name->value : "",
                                  name ? name->line : line, &c->e);
    return d->number < 0 ? -1 : 0;
}

static int collect_directives(struct ctx *c)
{
    cmark_iter *it = cmark_iter_new(c->doc);
    cmark_event_type ev;
    int rc = 0, level = 1;
    while (rc == 0 && (ev = cmark_iter_next(it)) != CMARK_EVENT_DONE) {
        cmark_node *node = cmark_iter_get_node(it);
        if (ev != CMARK_EVENT_ENTER)
            continue;
        if (cmark_node_get_type(node) == CMARK_NODE_HEADING)
            level = cmark_node_get_heading_level(node);
        if (cmark_node_get_type(node) != CMARK_NODE_CODE_BLOCK)
            continue;
        int bad;
        const struct dspec *s = directive_spec(cmark_node_get_fence_info(node),
                                               cmark_node_get_start_line(node), &c->e, &bad);
        if (bad)
            rc = -1;
        else if (s)
            rc = register_directive(c, node, s, level);
    }
    cmark_iter_free(it);
    return rc;
}

/* ---- Pass 2: blocks -------------------------------------------------------- */

static cmark_node *html_block(const char *html)
{
    cmark_node *n = cmark_node_new(CMARK_NODE_HTML_BLOCK);
    cmark_node_set_literal(n, html);
    return n;
}

/* The caption's Markdown as a paragraph headed by LABEL_HTML. */
static cmark_node *caption_paragraph(struct ctx *c, const char *md, const char *label_html,
                                     int line)
{
    cmark_node *cdoc = cmark_parse_document(md, strlen(md), CMARK_OPT_DEFAULT);
    cmark_node *para = cdoc ? cmark_node_first_child(cdoc) : NULL;
    if (para && cmark_node_get_type(para) == CMARK_NODE_PARAGRAPH) {
        cmark_node_unlink(para);
    } else {
        para = cmark_node_new(CMARK_NODE_PARAGRAPH);
        cmark_node *t = cmark_node_new(CMARK_NODE_TEXT);
        cmark_node_set_literal(t, md);
        cmark_node_append_child(para, t);
    }
    if (cdoc)
        cmark_node_free(cdoc);
    cmark_node *label = cmark_node_new(CMARK_NODE_HTML_INLINE);
    cmark_node_set_literal(label, label_html);
    cmark_node_prepend_child(para, label);
    if (c->n_caps < MAX_DIRECTIVES)
        c->caps[c->n_caps++] = (struct caption_line){para, line};
    return para;
}

/* Replaces D's node by OPEN, the caption paragraph, CLOSE. */
static void replace_captioned(struct ctx *c, struct directive *d, const char *open,
                              const char *close, const char *default_caption)
{
    const char *word = d->spec->type == D_FIGURE ? "Figure" : "Table";
    const struct report_field *cap = report_block_get(&d->block, "caption");
    const char *md = cap ? cap->value : default_caption ? default_caption : "";
    char label[96];
    snprintf(label, sizeof label, "<span class=\"label\">%s %d.</span>%s", word, d->number,
             md[0] ? " " : "");
    cmark_node_insert_before(d->node, html_block(open));
    cmark_node_insert_before(d->node,
                             caption_paragraph(c, md, label, cap ? cap->line : d->block.line));
    cmark_node_insert_before(d->node, html_block(close));
    cmark_node_free(d->node);
    d->node = NULL;
}

static void anchor_attr(struct report_buf *b, const struct directive *d, const char *prefix)
{
    const struct report_field *name = report_block_get(&d->block, "name");
    if (name) {
        report_buf_printf(b, " id=\"%s-", prefix);
        report_buf_html(b, name->value);
        report_buf_add(b, "\"");
    }
}

static int expand_figure(struct ctx *c, struct directive *d)
{
    const struct report_field *name = report_block_get(&d->block, "name");
    struct report_buf open;
    report_buf_init(&open);
    report_buf_add(&open, "<figure class=\"figure\"");
    anchor_attr(&open, d, "fig");
    report_buf_add(&open, ">\n");
    char alt[REPORT_LABEL_NAME + 32];
    snprintf(alt, sizeof alt, "Figure %d: %s", d->number, name->value);
    if (report_figure_html(&c->in, name->value, alt, name->line, &open, &c->e) != 0) {
        report_buf_free(&open);
        return -1;
    }
    report_buf_add(&open, "\n<figcaption>");
    replace_captioned(c, d, open.s, "</figcaption>\n</figure>", NULL);
    report_buf_free(&open);
    return 0;
}

static int table_body(struct ctx *c, struct directive *d, struct report_buf *body)
{
    switch (d->spec->type) {
    case D_TABLE:
        return report_table_html(&d->block, &c->in, body, &c->e);
    case D_PARAMS:
        return report_params_html(&d->block, c->o->cases_dir, &c->in, body, &c->e);
    case D_SOLVER:
        return report_solver_html(&d->block, &c->in, body, &c->e);
    case D_STUDY:
        return report_study_html(&d->block, &c->in, body, &c->e);
    default:
        return report_claims_html(&d->block, c->source_dir, &c->in, c->os, body, &c->e);
    }
}

static int expand_table(struct ctx *c, struct directive *d)
{
    struct report_buf open, close;
    report_buf_init(&open);
    report_buf_init(&close);
    report_buf_printf(&open, "<figure class=\"table %s\"", d->spec->word);
    anchor_attr(&open, d, "tab");
    report_buf_add(&open, ">\n<figcaption>");
    report_buf_add(&close, "</figcaption>\n<div class=\"table-wrap\">\n");
    int rc = table_body(c, d, &close);
    report_buf_add(&close, "</div>\n</figure>");
    if (rc == 0)
        replace_captioned(c, d, open.s, close.s, d->spec->default_caption);
    report_buf_free(&open);
    report_buf_free(&close);
    return rc;
}

static void demote_headings(cmark_node *doc, int shift)
{
    cmark_iter *it = cmark_iter_new(doc);
    cmark_event_type ev;
    while ((ev = cmark_iter_next(it)) != CMARK_EVENT_DONE) {
        cmark_node *n = cmark_iter_get_node(it);
        if (ev == CMARK_EVENT_ENTER && cmark_node_get_type(n) == CMARK_NODE_HEADING) {
            int level = cmark_node_get_heading_level(n) + shift;
            cmark_node_set_heading_level(n, level > 6 ? 6 : level);
        }
    }
    cmark_iter_free(it);
}

/* Markdown rendered with the table extension. */
static char *render_markdown(const char *text, size_t len, int shift)
{
    cmark_parser *p = cmark_parser_new(CMARK_OPT_DEFAULT);
    cmark_parser_attach_syntax_extension(p, cmark_find_syntax_extension("table"));
    cmark_parser_feed(p, text, len);
    cmark_node *doc = cmark_parser_finish(p);
    demote_headings(doc, shift);
    char *html = cmark_render_html(doc, RENDER_OPTS, cmark_parser_get_syntax_extensions(p));
    cmark_node_free(doc);
    cmark_parser_free(p);
    return html;
}

static int expand_include(struct ctx *c, struct directive *d)
{
    const struct report_field *file = report_block_need(&d->block, "file", &c->e);
    if (!file)
        return -1;
    const struct report_field *demote = report_block_get(&d->block, "demote");
    int shift = demote ? atoi(demote->value) : d->heading_level;
    if (shift < 0 || shift > 5) {
        report_fail(&c->e, demote->line, "prv include: 'demote:' wants 0 to 5");
        return -1;
    }
    size_t len;
    char msg[1024];
    char *text = report_inputs_read(&c->in, file->value, &len, msg, sizeof msg);
    if (!text) {
        report_fail(&c->e, file->line, "prv include: %s", msg);
        return -1;
    }
    char *html = render_markdown(text, len, shift);
    free(text);
    struct report_buf b;
    report_buf_init(&b);
    report_buf_add(&b, "<div class=\"included\">\n");
    report_buf_add(&b, html ? html : "");
    report_buf_add(&b, "</div>");
    free(html);
    cmark_node_insert_before(d->node, html_block(b.s));
    cmark_node_free(d->node);
    d->node = NULL;
    report_buf_free(&b);
    return 0;
}

static int expand_blocks(struct ctx *c)
{
    for (int i = 0; i < c->n_dirs; i++) {
        struct directive *d = &c->dirs[i];
        int rc = 0;
        if (prv_interrupted()) {
            report_fail(&c->e, 0, "interrupted");
            return -1;
        }
        if (d->spec->type == D_FIGURE)
            rc = expand_figure(c, d);
        else if (d->spec->type == D_INCLUDE)
            rc = expand_include(c, d);
        else if (d->spec->type != D_PROVENANCE)
            rc = expand_table(c, d);
        if (rc != 0)
            return -1;
    }
    return 0;
}

/* ---- Pass 3: inline values and references ---------------------------------- */

static int line_of(cmark_node *node, void *ctx)
{
    const struct ctx *c = ctx;
    for (cmark_node *p = node; p; p = cmark_node_parent(p))
        for (int i = 0; i < c->n_caps; i++)
            if (c->caps[i].para == p)
                return c->caps[i].line;
    for (cmark_node *p = node; p; p = cmark_node_parent(p))
        if (cmark_node_get_start_line(p) > 0)
            return cmark_node_get_start_line(p);
    return 0;
}

/* ---- Pass 4: headings and contents ----------------------------------------- */

static void plain_text(cmark_node *node, struct report_buf *out)
{
    cmark_iter *it = cmark_iter_new(node);
    cmark_event_type ev;
    while ((ev = cmark_iter_next(it)) != CMARK_EVENT_DONE) {
        cmark_node *n = cmark_iter_get_node(it);
        cmark_node_type t = cmark_node_get_type(n);
        if (ev == CMARK_EVENT_ENTER && (t == CMARK_NODE_TEXT || t == CMARK_NODE_CODE))
            report_buf_add(out, cmark_node_get_literal(n));
    }
    cmark_iter_free(it);
}

static void make_slug(struct ctx *c, const char *text, char *out, size_t outlen)
{
    size_t n = snprintf(out, outlen, "sec-");
    for (const char *p = text; *p && n + 2 < outlen; p++) {
        if (isalnum((unsigned char)*p))
            out[n++] = (char)tolower((unsigned char)*p);
        else if (n > 4 && out[n - 1] != '-')
            out[n++] = '-';
    }
    while (n > 4 && out[n - 1] == '-')
        n--;
    out[n] = '\0';
    char base[128];
    snprintf(base, sizeof base, "%s", out);
    for (int k = 2;; k++) {
        int taken = 0;
        for (int i = 0; i < c->n_toc && !taken; i++)
            taken = !strcmp(c->toc[i].id, out);
        if (!taken)
            return;
        snprintf(out, outlen, "%.100s-%d", base, k);
    }
}

/* The inline HTML of a heading: cmark's "<hN>...</hN>" without the tags. */
static char *heading_inner(struct ctx *c, cmark_node *h)
{
    char *html = cmark_render_html(h, RENDER_OPTS, cmark_parser_get_syntax_extensions(c->parser));
    char *start = html ? strchr(html, '>') : NULL, *end = html ? strstr(html, "</h") : NULL;
    char *inner = NULL;
    if (start && end && end > start) {
        size_t n = (size_t)(end - start - 1);
        inner = malloc(n + 1);
        if (inner) {
            memcpy(inner, start + 1, n);
            inner[n] = '\0';
        }
    }
    free(html);
    return inner;
}

static void number_heading(int level, int counters[2], char *out, size_t outlen)
{
    if (level == 2) {
        counters[0]++;
        counters[1] = 0;
        snprintf(out, outlen, "%d", counters[0]);
    } else if (level == 3) {
        counters[1]++;
        snprintf(out, outlen, "%d.%d", counters[0], counters[1]);
    } else {
        out[0] = '\0';
    }
}

static void replace_heading(struct ctx *c, cmark_node *h, int counters[2])
{
    int level = cmark_node_get_heading_level(h);
    char *inner = heading_inner(c, h);
    struct report_buf text, html;
    report_buf_init(&text);
    report_buf_init(&html);
    plain_text(h, &text);
    char id[128], number[16];
    make_slug(c, text.s ? text.s : "", id, sizeof id);
    if (level == 1 && !c->title[0]) {
        snprintf(c->title, sizeof c->title, "%s", text.s ? text.s : "");
        snprintf(id, sizeof id, "title");
    }
    number_heading(level, counters, number, sizeof number);
    report_buf_printf(&html, "<h%d id=\"%s\">", level, id);
    if (number[0])
        report_buf_printf(&html, "<span class=\"secno\">%s</span>", number);
    report_buf_printf(&html, "%s</h%d>", inner ? inner : "", level);
    if (number[0] && c->n_toc < REPORT_TOC_MAX) {
        struct report_toc_entry *t = &c->toc[c->n_toc++];
        t->level = level;
        snprintf(t->number, sizeof t->number, "%s", number);
        snprintf(t->id, sizeof t->id, "%s", id);
        t->html = inner;
        inner = NULL;
    }
    cmark_node *block = html_block(html.s);
    cmark_node_insert_before(h, block);
    if (level == 1 && !strcmp(id, "title") && !c->front) {
        c->front = html_block("");
        cmark_node_insert_after(block, c->front);
    }
    cmark_node_free(h);
    free(inner);
    report_buf_free(&text);
    report_buf_free(&html);
}

static void number_headings(struct ctx *c)
{
    cmark_node *heads[1024];
    int n = 0;
    for (cmark_node *p = cmark_node_first_child(c->doc); p && n < 1024; p = cmark_node_next(p))
        if (cmark_node_get_type(p) == CMARK_NODE_HEADING)
            heads[n++] = p;
    int counters[2] = {0, 0};
    for (int i = 0; i < n; i++)
        replace_heading(c, heads[i], counters);
    if (!c->front) {
        c->front = html_block("");
        cmark_node_prepend_child(c->doc, c->front);
    }
}

static void fill_front(struct ctx *c)
{
    struct report_buf b;
    report_buf_init(&b);
    report_buf_add(&b, "<p class=\"meta\">Built by <code>prv report</code> (prv ");
    report_buf_html(&b, c->o->prv_version);
    report_buf_add(&b, ") from <code>");
    report_buf_html(&b, c->o->source);
    report_buf_printf(&b, "</code> &middot; date %s", c->date);
    if (c->prov.git.available)
        report_buf_printf(&b, " &middot; commit <code>%.12s</code>%s", c->prov.git.commit,
                          c->prov.git.changed ? " with uncommitted changes" : "");
    else
        report_buf_add(&b, " &middot; git unavailable");
    report_buf_add(&b, "</p>\n");
    report_html_toc(&b, c->toc, c->n_toc);
    cmark_node_set_literal(c->front, b.s ? b.s : "");
    report_buf_free(&b);
}

/* ---- Pass 5: provenance ---------------------------------------------------- */

static int expand_provenance(struct ctx *c)
{
    for (int i = 0; i < c->n_dirs; i++) {
        struct directive *d = &c->dirs[i];
        if (d->spec->type != D_PROVENANCE)
            continue;
        struct report_buf b;
        report_buf_init(&b);
        int rc = report_provenance_html(&c->prov, &c->in, &b, &c->e);
        if (rc == 0) {
            cmark_node_insert_before(d->node, html_block(b.s));
            cmark_node_free(d->node);
            d->node = NULL;
        }
        report_buf_free(&b);
        if (rc != 0)
            return -1;
    }
    return 0;
}

static void init_provenance(struct ctx *c)
{
    c->prov.command = c->o->command;
    c->prov.prv_version = c->o->prv_version;
    c->prov.cases_dir = c->o->cases_dir;
    c->prov.epoch = c->o->epoch && c->o->epoch[0] ? c->o->epoch : NULL;
    c->prov.date = c->date;
    report_git_query(c->source_dir[0] ? c->source_dir : "/", &c->prov.git);
}

/* ---- Output ------------------------------------------------------------------ */

static int render_page(struct ctx *c)
{
    char *body = cmark_render_html(c->doc, RENDER_OPTS,
                                   cmark_parser_get_syntax_extensions(c->parser));
    if (!body) {
        report_fail(&c->e, 0, "out of memory");
        return -1;
    }
    struct report_buf page;
    report_buf_init(&page);
    report_html_page(&page, c->title[0] ? c->title : "prvsim report", body);
    free(body);
    /* A write error is kept by the stream and reported by the commit. */
    int rc = page.failed ? (report_fail(&c->e, 0, "out of memory"), -1) : 0;
    if (rc == 0)
        fputs(page.s, c->out);
    report_buf_free(&page);
    return rc;
}

static int parse_source(struct ctx *c)
{
    size_t len;
    char msg[1024];
    char *text = report_inputs_read(&c->in, c->o->source, &len, msg, sizeof msg);
    if (!text) {
        report_fail(&c->e, 0, "%s", msg);
        return -1;
    }
    cmark_gfm_core_extensions_ensure_registered();
    c->parser = cmark_parser_new(CMARK_OPT_SOURCEPOS);
    cmark_parser_attach_syntax_extension(c->parser, cmark_find_syntax_extension("table"));
    cmark_parser_feed(c->parser, text, len);
    c->doc = cmark_parser_finish(c->parser);
    free(text);
    return c->doc ? 0 : (report_fail(&c->e, 0, "cannot parse"), -1);
}

static int run_passes(struct ctx *c)
{
    char msg[sizeof c->e.msg];
    if (report_epoch_date(c->o->epoch, c->date, sizeof c->date, msg, sizeof msg) != 0) {
        report_fail(&c->e, 0, "%s", msg);
        return -1;
    }
    if (parse_source(c) != 0 || collect_directives(c) != 0 || expand_blocks(c) != 0)
        return -1;
    if (report_inline_expand(c->doc, &c->in, &c->labels, line_of, c, &c->e) != 0)
        return -1;
    number_headings(c);
    init_provenance(c);
    if (expand_provenance(c) != 0)
        return -1;
    fill_front(c);
    return render_page(c);
}

static void free_ctx(struct ctx *c)
{
    for (int i = 0; i < c->n_dirs; i++)
        report_block_free(&c->dirs[i].block);
    for (int i = 0; i < c->n_toc; i++)
        free(c->toc[i].html);
    if (c->doc)
        cmark_node_free(c->doc);
    if (c->parser)
        cmark_parser_free(c->parser);
    report_inputs_free(&c->in);
    free(c);
}

/* OUT.html in a new output set of its folder, opened before the work so
 * that an -o naming a folder or a device fails at once. */
static FILE *open_out(const char *out, struct outset *os, char *err, size_t errlen)
{
    char dir[OUTSET_PATH_MAX];
    const char *name;
    if (outset_split(out, dir, sizeof dir, &name, err, errlen) != 0 ||
        outset_open(os, dir, err, errlen) != 0)
        return NULL;
    FILE *fp = outset_fopen(os, name, err, errlen);
    if (!fp)
        outset_abort(os);
    return fp;
}

int report_build(const struct report_opts *o, char *err, size_t errlen)
{
    struct ctx *c = calloc(1, sizeof *c);
    if (!c)
        return err_set(err, errlen, "out of memory");
    struct outset os;
    c->out = open_out(o->out, &os, err, errlen);
    if (!c->out) {
        free(c);
        return REPORT_WRITE_FAILED;
    }
    c->o = o;
    c->os = &os;
    const char *slash = strrchr(o->source, '/');
    snprintf(c->source_dir, sizeof c->source_dir, "%.*s", slash ? (int)(slash - o->source) : 1,
             slash ? o->source : ".");
    report_inputs_init(&c->in, o->data_dir, o->figures_dir);
    int rc = run_passes(c);
    if (rc != 0) {
        if (c->e.line > 0)
            err_set(err, errlen, "%s:%d: %s", o->source, c->e.line, c->e.msg);
        else
            err_set(err, errlen, "%s: %s", o->source, c->e.msg);
        outset_abort(&os);
    } else {
        rc = outset_commit(&os, err, errlen) != 0 ? REPORT_WRITE_FAILED : 0;
    }
    free_ctx(c);
    return rc;
}

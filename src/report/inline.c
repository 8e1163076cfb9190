/* inline.c — expansion of inline values and cross-references. */
#include "report/inline.h"

#include <stdlib.h>
#include <string.h>

#include "analysis/claim.h"
#include "report/buf.h"
#include "report/format.h"

struct expander {
    struct report_inputs *in;
    const struct report_labels *labels;
    cmark_node *text;     /* the node being expanded */
    struct report_buf plain;
    int line;
    struct report_err *e;
};

static void insert(struct expander *x, cmark_node *node)
{
    cmark_node_insert_before(x->text, node);
}

static void flush_plain(struct expander *x)
{
    if (x->plain.len == 0)
        return;
    cmark_node *t = cmark_node_new(CMARK_NODE_TEXT);
    cmark_node_set_literal(t, x->plain.s);
    insert(x, t);
    x->plain.len = 0;
    x->plain.s[0] = '\0';
}

static void insert_html(struct expander *x, const char *html)
{
    flush_plain(x);
    cmark_node *h = cmark_node_new(CMARK_NODE_HTML_INLINE);
    cmark_node_set_literal(h, html);
    insert(x, h);
}

/* "verdict:ID" → the verdict of claim ID, as the claims table judged it. */
static int expand_verdict(struct expander *x, const char *id)
{
    const char *v = report_inputs_verdict(x->in, id);
    if (!v) {
        report_fail(x->e, x->line, "{{verdict:%s}}: no claim '%s' in the claims table", id, id);
        return -1;
    }
    report_buf_add(&x->plain, v);
    return 0;
}

/* "NAME.KEY" or "NAME.KEY:FMT" → the formatted value. */
static int expand_value(struct expander *x, char *inner)
{
    if (!strncmp(inner, "verdict:", 8))
        return expand_verdict(x, report_trim(inner + 8));
    char *colon = strchr(inner, ':');
    const char *fmt = NULL;
    if (colon) {
        *colon = '\0';
        fmt = report_trim(colon + 1);
    }
    struct claim_operand op;
    char *ref = report_trim(inner), msg[1024], text[64];
    if (claim_parse_operand(ref, &op) != 0 || op.is_number) {
        report_fail(x->e, x->line, "{{%s}}: expected {{NAME.KEY}} or {{NAME.KEY:FORMAT}}", ref);
        return -1;
    }
    if (fmt && !report_format_ok(fmt)) {
        report_fail(x->e, x->line, "{{%s:%s}}: bad format (expected one of %%f %%e %%g %%d, "
                    "e.g. %%.1f)", ref, fmt);
        return -1;
    }
    double v;
    if (report_inputs_value(x->in, op.name, op.key, &v, msg, sizeof msg) != 0) {
        report_fail(x->e, x->line, "{{%s}}: %s", ref, msg);
        return -1;
    }
    report_format_display(v, fmt ? fmt : report_key_format(op.key), text, sizeof text);
    if (!strcmp(text, REPORT_NA))
        insert_html(x, "<span class=\"na\" title=\"no value: not reached or none\">"
                       REPORT_NA "</span>");
    else
        report_buf_add(&x->plain, text);
    return 0;
}

/* At "@fig-" or "@tab-": the link. Returns the length consumed, or -1. */
static int expand_ref(struct expander *x, const char *at)
{
    enum report_label_kind kind = at[1] == 'f' ? LABEL_FIGURE : LABEL_TABLE;
    const char *name = at + 5;
    size_t n = 0;
    while (report_label_char((unsigned char)name[n]))
        n++;
    while (n > 0 && name[n - 1] == '.')
        n--;
    char want[REPORT_LABEL_NAME];
    snprintf(want, sizeof want, "%.*s", (int)n, name);
    const struct report_label *l = n ? report_labels_find(x->labels, kind, want) : NULL;
    if (!l) {
        report_fail(x->e, x->line, "unknown reference '%.5s%s': no %s block with 'name: %s'",
                    at, want, kind == LABEL_FIGURE ? "prv figure" : "table", want);
        return -1;
    }
    flush_plain(x);
    char url[REPORT_LABEL_NAME + 8], word[32];
    snprintf(url, sizeof url, "#%s-%s", report_label_prefix(kind), want);
    snprintf(word, sizeof word, "%s %d", report_label_word(kind), l->number);
    cmark_node *link = cmark_node_new(CMARK_NODE_LINK), *t = cmark_node_new(CMARK_NODE_TEXT);
    cmark_node_set_url(link, url);
    cmark_node_set_literal(t, word);
    cmark_node_append_child(link, t);
    insert(x, link);
    return (int)(5 + n);
}

static int is_ref(const char *p)
{
    return !strncmp(p, "@fig-", 5) || !strncmp(p, "@tab-", 5);
}

/* Expands one text node; 1 when it was replaced, 0 when untouched, -1. */
static int expand_text(struct expander *x, const char *lit)
{
    int changed = 0;
    for (const char *p = lit; *p;) {
        if (p[0] == '{' && p[1] == '{') {
            const char *end = strstr(p + 2, "}}");
            if (!end) {
                report_fail(x->e, x->line, "'{{' without '}}'");
                return -1;
            }
            char inner[512];
            snprintf(inner, sizeof inner, "%.*s", (int)(end - p - 2), p + 2);
            if (expand_value(x, inner) != 0)
                return -1;
            p = end + 2;
            changed = 1;
        } else if (is_ref(p)) {
            int used = expand_ref(x, p);
            if (used < 0)
                return -1;
            p += used;
            changed = 1;
        } else {
            report_buf_addn(&x->plain, p++, 1);
        }
    }
    if (changed)
        flush_plain(x);
    return changed;
}

/* The text nodes under ROOT, collected before the tree changes. */
static cmark_node **text_nodes(cmark_node *root, size_t *count)
{
    size_t n = 0, cap = 256;
    cmark_node **v = malloc(cap * sizeof *v);
    cmark_iter *it = cmark_iter_new(root);
    cmark_event_type ev;
    while (v && (ev = cmark_iter_next(it)) != CMARK_EVENT_DONE) {
        cmark_node *node = cmark_iter_get_node(it);
        if (ev != CMARK_EVENT_ENTER || cmark_node_get_type(node) != CMARK_NODE_TEXT)
            continue;
        if (n == cap) {
            cmark_node **w = realloc(v, 2 * cap * sizeof *v);
            if (!w) {
                free(v);
                v = NULL;
                break;
            }
            v = w;
            cap *= 2;
        }
        v[n++] = node;
    }
    cmark_iter_free(it);
    *count = n;
    return v;
}

int report_inline_expand(cmark_node *root, struct report_inputs *in,
                         const struct report_labels *labels, report_line_fn line_of,
                         void *line_ctx, struct report_err *e)
{
    cmark_consolidate_text_nodes(root);
    size_t n;
    cmark_node **nodes = text_nodes(root, &n);
    if (!nodes) {
        report_fail(e, 0, "out of memory");
        return -1;
    }
    struct expander x = {in, labels, NULL, {0}, 0, e};
    report_buf_init(&x.plain);
    int rc = 0;
    for (size_t i = 0; i < n && rc == 0; i++) {
        const char *lit = cmark_node_get_literal(nodes[i]);
        if (!lit || (!strstr(lit, "{{") && !strstr(lit, "@fig-") && !strstr(lit, "@tab-")))
            continue;
        x.text = nodes[i];
        x.line = line_of(nodes[i], line_ctx);
        x.plain.len = 0;
        int changed = expand_text(&x, lit);
        if (changed < 0)
            rc = -1;
        else if (changed > 0)
            cmark_node_free(nodes[i]);
    }
    report_buf_free(&x.plain);
    free(nodes);
    return rc;
}

/* labels.c — numbering of figures and tables. */
#include "report/labels.h"

#include <ctype.h>
#include <stdio.h>
#include <string.h>

int report_label_char(int c)
{
    return isalnum(c) || c == '-' || c == '_' || c == '.';
}

static int valid_name(const char *name)
{
    if (!*name || strlen(name) >= REPORT_LABEL_NAME)
        return 0;
    for (const char *p = name; *p; p++)
        if (!report_label_char((unsigned char)*p))
            return 0;
    return name[strlen(name) - 1] != '.';
}

int report_labels_add(struct report_labels *l, enum report_label_kind kind, const char *name,
                      int line, struct report_err *e)
{
    if (name[0] && !valid_name(name)) {
        report_fail(e, line, "bad %s name '%s': use letters, digits, '-', '_' and '.'",
                    kind == LABEL_FIGURE ? "figure" : "table", name);
        return -1;
    }
    const struct report_label *old = name[0] ? report_labels_find(l, kind, name) : NULL;
    if (old) {
        report_fail(e, line, "%s '%s' is defined twice (first on line %d)",
                    report_label_word(kind), name, old->line);
        return -1;
    }
    if (l->n == REPORT_LABELS_MAX) {
        report_fail(e, line, "more than %d figures and tables", REPORT_LABELS_MAX);
        return -1;
    }
    struct report_label *it = &l->items[l->n++];
    it->kind = kind;
    snprintf(it->name, sizeof it->name, "%s", name);
    it->number = ++l->count[kind];
    it->line = line;
    return it->number;
}

const struct report_label *report_labels_find(const struct report_labels *l,
                                              enum report_label_kind kind, const char *name)
{
    for (int i = 0; i < l->n; i++)
        if (l->items[i].kind == kind && l->items[i].name[0] && !strcmp(l->items[i].name, name))
            return &l->items[i];
    return NULL;
}

const char *report_label_prefix(enum report_label_kind kind)
{
    return kind == LABEL_FIGURE ? "fig" : "tab";
}

const char *report_label_word(enum report_label_kind kind)
{
    return kind == LABEL_FIGURE ? "Figure" : "Table";
}

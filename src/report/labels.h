/* labels.h — numbered figures and tables, and the cross-references to them.
 *
 * The first pass over the report registers every figure and every named
 * table in document order; each kind is numbered 1, 2, ... An anchor is
 * "fig-NAME" or "tab-NAME"; a reference "@fig-NAME" becomes a link
 * "Figure N" (tables: "Table N"). */
#ifndef PRV_REPORT_LABELS_H
#define PRV_REPORT_LABELS_H

#include "report/block.h"

#define REPORT_LABELS_MAX 256
#define REPORT_LABEL_NAME 128

enum report_label_kind { LABEL_FIGURE, LABEL_TABLE };

struct report_label {
    enum report_label_kind kind;
    char name[REPORT_LABEL_NAME];
    int number;
    int line;   /* where it was defined */
};

struct report_labels {
    struct report_label items[REPORT_LABELS_MAX];
    int n;
    int count[2];   /* per kind */
};

/* Registers NAME (may be empty for an unnamed table: numbered, not
 * referable). Returns its number, or -1 on a duplicate or a bad name. */
int report_labels_add(struct report_labels *l, enum report_label_kind kind, const char *name,
                      int line, struct report_err *e);

/* The label called NAME of KIND, or NULL. */
const struct report_label *report_labels_find(const struct report_labels *l,
                                              enum report_label_kind kind, const char *name);

/* "fig" or "tab"; "Figure" or "Table". */
const char *report_label_prefix(enum report_label_kind kind);
const char *report_label_word(enum report_label_kind kind);

/* 1 when C may appear in a figure or table name (letters, digits, - _ .). */
int report_label_char(int c);

#endif

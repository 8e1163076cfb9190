/* html.h — the page around the report: head, style sheets, contents.
 *
 * One self-contained HTML5 file: the style sheet for the screen and one for
 * print (A4, no navigation, figures and table rows kept whole) are inline,
 * and so is a small script that marks <body data-images-ok="yes: N"> once
 * every image has loaded ("no: ..." otherwise), for the browser check
 * tests/report_browser.sh. Nothing refers to the network. */
#ifndef PRV_REPORT_HTML_H
#define PRV_REPORT_HTML_H

#include "report/buf.h"

#define REPORT_TOC_MAX 256

struct report_toc_entry {
    int level;          /* 2 or 3 */
    char number[16];    /* "3", "3.2" */
    char id[128];
    char *html;         /* the heading's inline HTML (owned) */
};

/* Appends <nav class="toc"> for the entries. */
void report_html_toc(struct report_buf *out, const struct report_toc_entry *t, int n);

/* Appends the whole page: TITLE (plain text) and the BODY's HTML. */
void report_html_page(struct report_buf *out, const char *title, const char *body);

#endif

/* figure.c — an SVG figure as a data URI. */
#include "report/figure.h"

#include <stdlib.h>

int report_figure_html(struct report_inputs *in, const char *name, const char *alt, int line,
                       struct report_buf *out, struct report_err *e)
{
    size_t len;
    char msg[sizeof e->msg - 64];
    char *svg = report_inputs_figure(in, name, &len, msg, sizeof msg);
    if (!svg) {
        report_fail(e, line, "%s", msg);
        return -1;
    }
    report_buf_add(out, "<img class=\"figure\" alt=\"");
    report_buf_html(out, alt);
    report_buf_add(out, "\" src=\"data:image/svg+xml;base64,");
    report_buf_base64(out, (const unsigned char *)svg, len);
    report_buf_add(out, "\">");
    free(svg);
    return 0;
}

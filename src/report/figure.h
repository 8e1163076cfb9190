/* figure.h — the image of a ```prv figure block.
 *
 * The figure FIGURES/NAME.svg is embedded as an <img> with a base64 data
 * URI (not inlined: cairo's glyph ids would collide between figures). */
#ifndef PRV_REPORT_FIGURE_H
#define PRV_REPORT_FIGURE_H

#include "report/block.h"
#include "report/buf.h"
#include "report/inputs.h"

/* Appends the <img> of figure NAME with ALT text to OUT. Returns 0, or -1
 * with the error on LINE when the figure does not exist. */
int report_figure_html(struct report_inputs *in, const char *name, const char *alt, int line,
                       struct report_buf *out, struct report_err *e);

#endif

/* plot_marks.h — marker lines and annotations on a laid-out panel: where
 * their text goes (an arrow's text keeps off the curves when it can), what
 * they cover, and how they are drawn. */
#ifndef PRV_PLOT_MARKS_H
#define PRV_PLOT_MARKS_H

#include "plot/plot.h"

struct plot_canvas;
struct plot_geom;
struct plot_mark;
struct plot_panel;

/* Does mark m of panel p (pn), or its text, touch the rectangle (pt)? */
int plot_mark_hits(struct plot_canvas *cv, const struct plot_geom *g, int p,
                   const struct plot_panel *pn, const struct plot_mark *m,
                   const struct plot_rect *rc);

/* Draws mark m of panel p (pn) with its text. */
void plot_mark_draw(struct plot_canvas *cv, const struct plot_geom *g, int p,
                    const struct plot_panel *pn, const struct plot_mark *m);

#endif

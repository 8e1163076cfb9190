/* plot_paint.h — a laid-out figure drawn on a canvas: white background,
 * then per panel the grid, bands, lines and markers, marks, frame and
 * ticks, labels and legend; last the x label and the title. */
#ifndef PRV_PLOT_PAINT_H
#define PRV_PLOT_PAINT_H

struct plot_canvas;
struct plot_figure;
struct plot_geom;

void plot_paint_figure(struct plot_canvas *cv, const struct plot_figure *fig,
                       const struct plot_geom *g);

#endif

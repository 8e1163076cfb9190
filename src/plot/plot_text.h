/* plot_text.h — text of the plot modules: pango markup measured and drawn
 * on a canvas, every drawn box reported to the canvas's text callback.
 *
 * Pango runs at a fixed 72 dpi with hint metrics off, so a text size in pt
 * is that many user units at every output resolution. */
#ifndef PRV_PLOT_TEXT_H
#define PRV_PLOT_TEXT_H

#include <cairo.h>
#include <pango/pangocairo.h>

#include "plot/plot.h"

/* Where the plot modules draw: a cairo context with its pango context. */
struct plot_canvas {
    cairo_t *cr;
    PangoFontMap *fonts;
    PangoContext *pango;
    plot_text_fn on_text; /* may be NULL */
    void *user;
};

/* Makes the pango context for cr, with the fixed font options. */
void plot_canvas_open(struct plot_canvas *cv, cairo_t *cr, plot_text_fn on_text,
                      void *user);
/* Releases the pango side; cr stays the caller's. */
void plot_canvas_close(struct plot_canvas *cv);

/* What to set: markup at a size, optionally bold, limited in width. */
struct plot_text_req {
    const char *markup;
    double size;      /* pt */
    int bold;
    double max_width; /* pt; <= 0: unlimited */
    int max_lines;    /* 1: ellipsize on one line; > 1: wrap, then ellipsize */
    int centred;      /* centre wrapped lines */
};

/* Where to set it: the anchor point and its place within the text's box. */
struct plot_text_place {
    double x, y;     /* anchor point, pt */
    double ax, ay;   /* anchor within the box: 0 left/top .. 1 right/bottom */
    int vertical;    /* 1: rotated to read bottom to top */
    enum plot_text_role role;
    int panel;
};

/* A tick label; an axis label at most max_width wide (<= 0:
 * unlimited); a title of up to two centred lines across a canvas. */
struct plot_text_req plot_text_tick(const char *label);
struct plot_text_req plot_text_label(const char *markup, double max_width);
struct plot_text_req plot_text_title(const char *markup, double canvas_width);

/* The logical width and height in pt (line height included). */
void plot_text_size(struct plot_canvas *cv, const struct plot_text_req *q,
                    double *w, double *h);
/* Draws the text in black and reports its device box (the rotated one for
 * vertical text) to the text callback. */
void plot_text_draw(struct plot_canvas *cv, const struct plot_text_req *q,
                    const struct plot_text_place *at);

#endif

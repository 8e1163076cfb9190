/* datasheet_doc.h — the datasheet of a valve as charts and a multi-page A4
 * vector PDF (model: a manufacturer's datasheet of pilot-operated relief
 * valves, e.g. Bosch Rexroth RE 25802).
 *
 * Charts, each also written as DIR/datasheet-<name>.png, .svg and .csv:
 *   pq         inlet pressure against flow at every setting;
 *   cracking   pilot and main cracking pressures and the pressure override
 *              against the setting;
 *   minimum    minimum settable pressure (x0 = 0) against flow;
 *   step       p1 of the step to the rated flow, every setting overlaid;
 *   stability  ζ of the least-damped mode against flow, one line per
 *              setting, the ζ ≤ 0 (chatter) region shaded.
 * The PDF (DIR/datasheet.pdf): a front page with the valve's parameters
 * (the one parameter table) and the conditions (oil, assumptions a–g of
 * the paper as read in model.md), then the charts one or two a page with
 * their tables; every page has a header with the valve name and
 * "page N of M". Dates come from SOURCE_DATE_EPOCH, so the bytes repeat. */
#ifndef PRV_DATASHEET_DOC_H
#define PRV_DATASHEET_DOC_H

#include <stddef.h>

#include "analysis/datasheet.h"
#include "render/plot.h"

enum dsdoc_chart { DSDOC_PQ, DSDOC_CRACKING, DSDOC_MINIMUM, DSDOC_STEP, DSDOC_STABILITY,
                   DSDOC_N_CHARTS };

/* "pq", "cracking", ... as in the file names. */
const char *dsdoc_chart_name(enum dsdoc_chart chart);

/* A new figure of one chart (free with plot_figure_free), or NULL and err. */
struct plot_figure *dsdoc_chart(const struct datasheet *ds, enum dsdoc_chart chart,
                                char *err, size_t errlen);

/* Writes the PDF to path, whole or not at all; *n_pages (may be NULL) gets
 * the page count. Returns 0 or -1. */
int dsdoc_write_pdf(const char *path, const struct case_def *cd, const struct datasheet *ds,
                    int *n_pages, char *err, size_t errlen);

/* Writes every chart as DIR/STEM-CHART.png, .svg and .csv. */
int dsdoc_write_charts(const char *dir, const char *stem, const struct datasheet *ds,
                       char *err, size_t errlen);

/* Creates dir, writes every chart (PNG, SVG, CSV) and datasheet.pdf. */
int dsdoc_write(const char *dir, const struct case_def *cd, const struct datasheet *ds,
                char *err, size_t errlen);

#endif

/* figdiff_index.h — index.html of the failures of a comparison: a list of
 * the failing names, then for each its line of numbers and, for a PNG,
 * reference | result | difference side by side, for a CSV the largest
 * difference of every column. Internal to the figdiff modules. */
#ifndef PRV_FIGDIFF_INDEX_H
#define PRV_FIGDIFF_INDEX_H

#include <stddef.h>

#include "figdiff/figdiff_entry.h"

/* Writes DIFF_DIR/index.html (the folder created) atomically; ref_label and
 * new_label name what was compared, ncompared how many files. Returns 0, or
 * -1 with errno set. */
int figdiff_write_index(const char *diff_dir, const char *ref_label, const char *new_label,
                        const struct figdiff_entries *es, size_t ncompared);

#endif

/* parallel.h — independent runs side by side on the machine's cores.
 *
 * parallel_for() calls job(i, ctx) for i = 0 .. n-1 from up to as many
 * threads as there are cores. Jobs must not share mutable state: the model
 * has none, so whole transients can run this way. */
#ifndef PRV_PARALLEL_H
#define PRV_PARALLEL_H

#include <stddef.h>

void parallel_for(size_t n, void (*job)(size_t i, void *ctx), void *ctx);

#endif

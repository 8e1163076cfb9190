/* path.h — the rules for the file names that input files give.
 *
 * A file names another relative to its own folder: `valve = valves/paper.ini`
 * in cases/x.ini is cases/valves/paper.ini (path_beside). A case or a study
 * is named after its file: cases/x.ini is x (path_stem). */
#ifndef PRV_PATH_H
#define PRV_PATH_H

#include <stddef.h>

/* NAME as named by the file FROM: after FROM's folder when NAME is relative
 * and FROM has one, else NAME itself. Written as snprintf writes (cut to
 * outlen); returns 0, or -1 when it was cut. */
int path_beside(const char *from, const char *name, char *out, size_t outlen);

/* PATH's last part without a final ".ini" (a bare ".ini" stays), cut to
 * outlen - 1 bytes. */
void path_stem(const char *path, char *out, size_t outlen);

#endif

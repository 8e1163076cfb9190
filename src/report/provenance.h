/* provenance.h — what the report was built from (```prv provenance).
 *
 * The section lists: the command that built the report; the git commit of
 * the source tree and whether it had uncommitted changes (git rev-parse HEAD,
 * git status --porcelain; "git unavailable" otherwise); the versions of
 * SUNDIALS, GSL, cairo, pango, cmark-gfm and jansson read from the libraries
 * at run time, and inih's at build time (util/version.h); the SHA-256 of every *.ini under the cases directory (recursively,
 * sorted by path); the SHA-256 of every other file the build read (source,
 * metrics, figures, included documents); and SOURCE_DATE_EPOCH. Nothing
 * depends on the clock, so equal inputs give byte-identical reports. */
#ifndef PRV_REPORT_PROVENANCE_H
#define PRV_REPORT_PROVENANCE_H

#include <stddef.h>

#include "report/block.h"
#include "report/buf.h"
#include "report/inputs.h"

struct report_git {
    int available;      /* 0: no git, or not a work tree */
    char commit[64];
    int changed;        /* lines of git status --porcelain */
};

struct report_provenance {
    const char *command;     /* the build command as run */
    const char *prv_version;
    const char *cases_dir;
    const char *epoch;       /* SOURCE_DATE_EPOCH, or NULL */
    const char *date;        /* its UTC date, or "unset" */
    struct report_git git;
};

/* Asks git about the work tree that holds DIR (util/git.h). */
void report_git_query(const char *dir, struct report_git *g);

/* The UTC date "YYYY-MM-DD" of EPOCH (seconds), "unset" for NULL or "".
 * Returns 0, or -1 with util/epoch.h's message when EPOCH is not a number
 * of seconds. */
int report_epoch_date(const char *epoch, char *out, size_t outlen, char *err, size_t errlen);

int report_provenance_html(const struct report_provenance *p, struct report_inputs *in,
                           struct report_buf *out, struct report_err *e);

#endif

/* test_figcheck.c — the figure regression itself, end to end through
 * bin/prv: unchanged inputs pass; a parameter moved by 2 % in one case fails
 * naming that case's figures and no others; missing and extra references
 * are reported. */
#include <stdlib.h>
#include <string.h>
#include <sys/wait.h>

#include "harness.h"
#include "shell.h"

/* Renders the two cases' figures into DIR/SUB, with extra options for the first. */
static int render(const char *dir, const char *sub, const char *first_opts)
{
    char cmd[2048];
    struct run_out out;
    snprintf(cmd, sizeof cmd,
             "%s run cases/transient-100bar.ini -o %s/data --figures %s/%s %s && "
             "%s run cases/static-100bar.ini -o %s/data --figures %s/%s",
             prv_bin(), dir, dir, sub, first_opts, prv_bin(), dir, dir, sub);
    run_sh(cmd, &out);
    if (out.exit_code != 0)
        fprintf(stderr, "render failed: %s\n", out.text);
    return out.exit_code;
}

static int count_lines_with(const char *text, const char *needle)
{
    int n = 0;
    for (const char *line = text; line && *line;) {
        const char *end = strchr(line, '\n');
        size_t len = end ? (size_t)(end - line) : strlen(line);
        char buf[1024];
        snprintf(buf, sizeof buf, "%.*s", (int)(len < sizeof buf ? len : sizeof buf - 1), line);
        n += strstr(buf, needle) != NULL;
        line = end ? end + 1 : NULL;
    }
    return n;
}

int main(void)
{
    struct tally t = {0};
    char dir[] = "/tmp/prv-figcheck-XXXXXX", cmd[2048], path[1024];
    struct run_out out;
    if (!mkdtemp(dir))
        return fprintf(stderr, "mkdtemp failed\n"), 1;
    CHECK(&t, render(dir, "ref", "") == 0, "reference render");
    CHECK(&t, render(dir, "same", "") == 0, "second render");
    snprintf(cmd, sizeof cmd, "%s figdiff %s/ref %s/same --diff-dir %s/diff0", prv_bin(), dir, dir, dir);
    run_sh(cmd, &out);
    CHECK(&t, out.exit_code == 0, "unchanged inputs pass: exit %d: %s", out.exit_code, out.text);

    /* k_m 6.7 N/mm -> 6.834 N/mm, +2 %, in the transient case only */
    CHECK(&t, render(dir, "moved", "--set k_m=6.834N/mm") == 0, "perturbed render");
    snprintf(cmd, sizeof cmd, "%s figdiff %s/ref %s/moved --diff-dir %s/diff1", prv_bin(), dir, dir, dir);
    run_sh(cmd, &out);
    CHECK(&t, out.exit_code == 3, "a 2 %% change fails: exit %d", out.exit_code);
    int failing = count_lines_with(out.text, "FAIL");
    int of_case = count_lines_with(out.text, "FAIL transient-100bar-");
    CHECK(&t, failing > 0 && failing == of_case,
          "only transient-100bar figures fail (%d of %d): %s", of_case, failing, out.text);
    CHECK(&t, count_lines_with(out.text, "static-100bar") == 0, "static case untouched: %s",
          out.text);
    CHECK(&t, strstr(out.text, "transient-100bar-pressures.png") != NULL, "pressures named");
    snprintf(path, sizeof path, "%s/diff1/index.html", dir);
    CHECK(&t, file_exists(path), "index.html written");
    snprintf(path, sizeof path, "%s/diff1/transient-100bar-pressures-diff.png", dir);
    CHECK(&t, file_exists(path), "diff image written");

    /* A reference missing from the new render, and a new figure not in figures/ */
    snprintf(cmd, sizeof cmd, "rm %s/same/static-100bar-pq.png && cp %s/same/transient-100bar-pq.png "
             "%s/same/extra-figure.png", dir, dir, dir);
    run_sh(cmd, &out);
    snprintf(cmd, sizeof cmd, "%s figdiff %s/ref %s/same", prv_bin(), dir, dir);
    run_sh(cmd, &out);
    CHECK(&t, out.exit_code == 3, "missing/extra fail: exit %d", out.exit_code);
    CHECK(&t, strstr(out.text, "static-100bar-pq.png") && strstr(out.text, "missing"),
          "missing reported: %s", out.text);
    CHECK(&t, strstr(out.text, "extra-figure.png") && strstr(out.text, "added"),
          "extra reported: %s", out.text);

    snprintf(cmd, sizeof cmd, "rm -rf %s", dir);
    run_sh(cmd, &out);
    return tally_report(&t, "figcheck");
}

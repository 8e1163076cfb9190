/* shell.h — bin/prv from a test: a shell command's output and exit code,
 * "prv ARGS" the same way, a test's input file written, whether a path
 * exists, and the removal of a test's scratch folder. PRV_BIN (set by
 * tests/run.sh) names the binary. */
#ifndef PRV_TEST_SHELL_H
#define PRV_TEST_SHELL_H

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/wait.h>

struct run_out {
    int exit_code;      /* a crash is 128 + the signal, as the shell says; -1 not run */
    char text[65536];   /* stdout and stderr */
};

static inline const char *prv_bin(void)
{
    const char *bin = getenv("PRV_BIN");
    return bin ? bin : "bin/prv";
}

/* Runs the shell command CMD with stderr folded into the captured text. */
static inline void run_sh(const char *cmd, struct run_out *out)
{
    char full[8192];
    snprintf(full, sizeof full, "%s 2>&1", cmd);
    FILE *p = popen(full, "r");
    size_t n = p ? fread(out->text, 1, sizeof out->text - 1, p) : 0;
    out->text[n] = '\0';
    int status = p ? pclose(p) : -1;
    out->exit_code = status != -1 && WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

/* Runs "prv ARGS" (PRV_BIN) with stderr folded into the captured text. */
static inline void run_prv(const char *args, struct run_out *out)
{
    char cmd[4096];
    snprintf(cmd, sizeof cmd, "%s %s", prv_bin(), args);
    run_sh(cmd, out);
}

/* The whole of the file at PATH, NUL ended (its length in *len when len is
 * not NULL), or NULL. */
static inline char *slurp_file(const char *path, size_t *len)
{
    FILE *fp = fopen(path, "rb");
    if (!fp)
        return NULL;
    fseek(fp, 0, SEEK_END);
    long n = ftell(fp);
    fseek(fp, 0, SEEK_SET);
    char *buf = n >= 0 ? malloc((size_t)n + 1) : NULL;
    size_t got = buf ? fread(buf, 1, (size_t)n, fp) : 0;
    fclose(fp);
    if (buf && got != (size_t)n) {
        free(buf);
        return NULL;
    }
    if (buf)
        buf[got] = '\0';
    if (len)
        *len = got;
    return buf;
}

/* Writes TEXT to PATH (a test's input file). */
static inline void write_file(const char *path, const char *text)
{
    FILE *fp = fopen(path, "w");
    if (fp) {
        fputs(text, fp);
        fclose(fp);
    }
}

/* Whether PATH names anything (a link is followed). */
static inline int file_exists(const char *path)
{
    struct stat st;
    return stat(path, &st) == 0;
}

/* rm -rf DIR, when DIR starts with PREFIX (a guard against a bad path). */
static inline void remove_scratch(const char *dir, const char *prefix)
{
    char cmd[1200];
    if (strncmp(dir, prefix, strlen(prefix)) != 0 || strlen(dir) > 1000)
        return;
    snprintf(cmd, sizeof cmd, "rm -rf '%s'", dir);
    if (system(cmd) != 0)
        fprintf(stderr, "could not remove %s\n", dir);
}

#endif

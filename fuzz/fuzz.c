/* fuzz.c — the temporary folder of a fuzz target and its inputs as files
 * (fuzz.h). */
#define _XOPEN_SOURCE 700
#include "fuzz.h"

#include <errno.h>
#include <stdarg.h>
#include <fcntl.h>
#include <ftw.h>
#include <limits.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "analysis/measures.h"
#include "model/params.h"

/* The one piece of state of a target: libFuzzer's entry point takes no
 * context, so the folders are found once and kept here. */
static struct {
    char root[PATH_MAX];
    char tmp[PATH_MAX];
    int ready;
} where;

static void die(const char *what, const char *path)
{
    fprintf(stderr, "fuzz: %s %s: %s\n", what, path, strerror(errno));
    abort();
}

static int remove_entry(const char *path, const struct stat *st, int flag, struct FTW *ftw)
{
    (void)st;
    (void)flag;
    (void)ftw;
    return remove(path);
}

static void remove_tmp(void)
{
    nftw(where.tmp, remove_entry, 16, FTW_DEPTH | FTW_PHYS);
}

static void make_dir(const char *path)
{
    if (mkdir(path, 0700) != 0 && errno != EEXIST)
        die("cannot make", path);
}

/* cases/ under TMP: its folders made, its files linked (absolute links). */
static int mirror_entry(const char *path, const struct stat *st, int flag, struct FTW *ftw)
{
    (void)st;
    (void)ftw;
    char copy[PATH_MAX + 16];
    snprintf(copy, sizeof copy, "%s/%s", where.tmp, path + strlen(where.root) + 1);
    if (flag == FTW_D)
        make_dir(copy);
    else if (flag == FTW_F && symlink(path, copy) != 0)
        die("cannot link", copy);
    return 0;
}

static void setup(void)
{
    const char *root = getenv("PRV_FUZZ_ROOT");
    if (!realpath(root && root[0] ? root : ".", where.root))
        die("cannot find the repository", root ? root : ".");
    char cases[PATH_MAX + 8];
    struct stat st;
    snprintf(cases, sizeof cases, "%s/cases", where.root);
    if (stat(cases, &st) != 0 || !S_ISDIR(st.st_mode))
        die("no cases/ folder: run from the repository or set PRV_FUZZ_ROOT:", cases);
    const char *tmpdir = getenv("TMPDIR");
    snprintf(where.tmp, sizeof where.tmp, "%s/prv-fuzz.XXXXXX",
             tmpdir && tmpdir[0] ? tmpdir : "/tmp");
    if (!mkdtemp(where.tmp))
        die("cannot make", where.tmp);
    atexit(remove_tmp);
    if (nftw(cases, mirror_entry, 16, FTW_PHYS) != 0)
        die("cannot mirror", cases);
    static const char *const dirs[] = {"cases/studies", "data", "figures", "out", "report"};
    for (size_t i = 0; i < sizeof dirs / sizeof dirs[0]; i++) {
        char dir[PATH_MAX + 16];
        snprintf(dir, sizeof dir, "%s/%s", where.tmp, dirs[i]);
        make_dir(dir);
    }
    where.ready = 1;
}

void fuzz_root_path(char *out, const char *rel)
{
    if (!where.ready)
        setup();
    snprintf(out, FUZZ_PATH_MAX, "%s/%s", where.root, rel);
}

void fuzz_tmp_path(char *out, const char *rel)
{
    if (!where.ready)
        setup();
    snprintf(out, FUZZ_PATH_MAX, "%s/%s", where.tmp, rel);
}

/* O_NOFOLLOW: a name that is a link into the repository is never written
 * through. */
void fuzz_write(const char *path, const uint8_t *data, size_t size)
{
    int fd = open(path, O_WRONLY | O_CREAT | O_TRUNC | O_NOFOLLOW, 0600);
    if (fd < 0)
        die("cannot write", path);
    for (size_t done = 0; done < size;) {
        ssize_t n = write(fd, data + done, size - done);
        if (n < 0)
            die("cannot write", path);
        done += (size_t)n;
    }
    if (close(fd) != 0)
        die("cannot write", path);
}

void fuzz_write_changed(const char *path, const uint8_t *data, size_t size,
                        void (*change)(uint8_t *bytes, size_t size))
{
    uint8_t *copy = malloc(size ? size : 1);
    if (!copy)
        die("out of memory for a copy of", path);
    memcpy(copy, data, size);
    change(copy, size);
    fuzz_write(path, copy, size);
    free(copy);
}

char *fuzz_text(const uint8_t *data, size_t size)
{
    char *text = malloc(size + 1);
    if (!text)
        die("out of memory for an input of", "fuzz_text");
    memcpy(text, data, size);
    text[size] = '\0';
    return text;
}

int fuzz_lines(char *text, char **words, int max)
{
    int n = 0;
    for (char *p = text; n < max;) {
        words[n++] = p;
        char *nl = strchr(p, '\n');
        if (!nl)
            break;
        *nl = '\0';
        p = nl + 1;
    }
    return n;
}

void fuzz_metrics(struct metrics *m, double scale)
{
    metrics_clear(m);
    size_t n;
    const struct measure_def *defs = measure_table(&n);
    for (size_t i = 0; i < n; i++) {
        double v = i % 5 == 4 ? NAN : 1e-3 * (double)(i + 1) * scale;
        memcpy((char *)m + defs[i].offset, &v, sizeof v);
    }
}

void fuzz_finding(const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    vfprintf(stderr, fmt, ap);
    va_end(ap);
    fputc('\n', stderr);
    abort();
}

void fuzz_check_params(const char *file, const struct case_params *cp)
{
    size_t n;
    const struct param_def *t = param_table(&n);
    for (size_t i = 0; i < n; i++)
        if (t[i].kind != UK_CHOICE && t[i].kind != UK_TABLE && t[i].kind != UK_PRESSURE_LIST &&
            !param_in_range(&t[i], param_get(cp, &t[i])))
            fuzz_finding("fuzz: %s loaded with a value out of range: %s", file, t[i].name);
    const struct valve_params *v = &cp->valve;
    if (v->variant == VARIANT_TWO_STAGE && !(v->h < v->d_s / 2 && v->d_s < v->d_p))
        fuzz_finding("fuzz: %s loaded with a spool that does not fit: h, d_s, d_p", file);
    const struct solver_params *s = &cp->solver;
    if (!(s->dt_out <= s->t_end && s->dt_out >= s->t_end / 1e7))
        fuzz_finding("fuzz: %s loaded with an output step out of its rule: dt_out", file);
    const struct input_params *in = &cp->input;
    const struct param_def *q1 = param_find("Q1");
    for (int i = 0; in->profile == INPUT_TABLE && i < in->n_table; i++)
        if (!(in->table_t[i] >= 0 && in->table_t[i] <= s->t_end) ||
            (i > 0 && !(in->table_t[i] > in->table_t[i - 1])) ||
            !param_in_range(q1, in->table_Q[i]))
            fuzz_finding("fuzz: %s loaded with a bad point in its table: table", file);
}

void fuzz_check_case(const struct case_def *cd)
{
    fuzz_check_params(cd->path, &cd->params);
    for (int i = 0; cd->sweep.def && i < cd->sweep.n; i++) {
        struct case_params cp = cd->params;
        param_set(&cp, cd->sweep.def, cd->sweep.values[i]);
        fuzz_check_params(cd->path, &cp);
    }
}

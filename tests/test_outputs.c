/* test_outputs.c — results appear whole or not at all (util/outset.h,
 * util/atomic.h): a set where one target is a directory, a write error in
 * the middle of a set, a device as target, stale temporaries of a dead
 * process; and through bin/prv: `prv report -o` an existing folder or
 * /dev/full, a full disk, figdiff's, datasheet's and run's folders with a
 * directory in the way, Ctrl-C during `prv calibrate`. */
#define _XOPEN_SOURCE 700 /* mknod, S_IFCHR */
#include <dirent.h>
#include <errno.h>
#include <signal.h>
#include <stdlib.h>
#include <string.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/sysmacros.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include "harness.h"
#include "shell.h"
#include "util/atomic.h"
#include "util/exitcode.h"
#include "util/interrupt.h"
#include "util/outset.h"

static char root[64];

/* ---- Helpers ------------------------------------------------------------------ */

static void path_in(char *out, size_t outlen, const char *rel)
{
    snprintf(out, outlen, "%s/%s", root, rel);
}

static int is_file(const char *path)
{
    struct stat st;
    return lstat(path, &st) == 0 && S_ISREG(st.st_mode);
}

static int exists(const char *path)
{
    struct stat st;
    return lstat(path, &st) == 0;
}

/* The text of a small file, "" when it cannot be read. */
static void read_text(const char *path, char *buf, size_t len)
{
    FILE *fp = fopen(path, "r");
    size_t n = fp ? fread(buf, 1, len - 1, fp) : 0;
    buf[n] = '\0';
    if (fp)
        fclose(fp);
}

/* How many entries of DIR start with PREFIX ("" every entry but . and ..). */
static int count_entries(const char *dir, const char *prefix)
{
    DIR *d = opendir(dir);
    int n = 0;
    struct dirent *de;
    while (d && (de = readdir(d)) != NULL)
        if (strcmp(de->d_name, ".") && strcmp(de->d_name, "..") &&
            !strncmp(de->d_name, prefix, strlen(prefix)))
            n++;
    if (d)
        closedir(d);
    return n;
}

static int temporaries(const char *dir)
{
    return count_entries(dir, PRV_TMP_PREFIX);
}

/* A fresh folder ROOT/NAME. */
static void fresh_dir(char *out, size_t outlen, const char *name)
{
    path_in(out, outlen, name);
    mkdir(out, 0777);
}

/* ---- The output set ---------------------------------------------------------- */

static void test_commit(struct tally *t)
{
    char dir[256], path[512], text[256], err[1024] = "";
    fresh_dir(dir, sizeof dir, "set-ok");
    struct outset os;
    CHECK(t, outset_open(&os, dir, err, sizeof err) == 0, "open: %s", err);
    FILE *a = outset_fopen(&os, "a.csv", err, sizeof err);
    FILE *b = outset_fopen(&os, "members/b.csv", err, sizeof err);
    const char *c = outset_tmp_path(&os, "c.svg", err, sizeof err);
    CHECK(t, a && b && c, "adding: %s", err);
    if (a && b && c) {
        fputs("t,p\n0,1\n", a);
        fputs("b\n", b);
        write_file(c, "<svg/>\n");
        path_in(path, sizeof path, "set-ok/a.csv");
        CHECK(t, !exists(path), "nothing in place before the commit");
        CHECK(t, temporaries(dir) == 1, "one temporary folder while the set is open: %d",
              temporaries(dir));
    }
    CHECK(t, outset_commit(&os, err, sizeof err) == 0, "commit: %s", err);
    path_in(path, sizeof path, "set-ok/a.csv");
    read_text(path, text, sizeof text);
    CHECK(t, !strcmp(text, "t,p\n0,1\n"), "a.csv: '%s'", text);
    path_in(path, sizeof path, "set-ok/members/b.csv");
    read_text(path, text, sizeof text);
    CHECK(t, !strcmp(text, "b\n"), "a sub-name: members/b.csv: '%s'", text);
    path_in(path, sizeof path, "set-ok/c.svg");
    CHECK(t, is_file(path), "a file written by path");
    CHECK(t, temporaries(dir) == 0, "no temporary left");
    CHECK(t, count_entries(dir, "") == 3, "a.csv, members, c.svg: %d entries",
          count_entries(dir, ""));
}

/* One target is a directory: refused when added, and nothing of the set
 * appears, also what was added before it. */
static void test_directory_target(struct tally *t)
{
    char dir[256], path[512], err[1024] = "";
    fresh_dir(dir, sizeof dir, "set-dir");
    path_in(path, sizeof path, "set-dir/b.csv");
    mkdir(path, 0777);
    struct outset os;
    outset_open(&os, dir, err, sizeof err);
    FILE *a = outset_fopen(&os, "a.csv", err, sizeof err);
    if (a)
        fputs("a\n", a);
    FILE *b = outset_fopen(&os, "b.csv", err, sizeof err);
    CHECK(t, a && !b, "the directory is refused when added");
    CHECK(t, strstr(err, "set-dir/b.csv: not a regular file (a directory)"), "message: %s", err);
    err[0] = '\0';
    CHECK(t, outset_commit(&os, err, sizeof err) != 0 && strstr(err, "b.csv: not a regular file"),
          "the commit reports it: %s", err);
    path_in(path, sizeof path, "set-dir/a.csv");
    CHECK(t, !exists(path), "a.csv did not appear without b.csv");
    CHECK(t, temporaries(dir) == 0, "temporaries removed");

    /* The directory appears after the name was added: found by the check of
     * every target before the first rename. */
    outset_open(&os, dir, err, sizeof err);
    a = outset_fopen(&os, "a.csv", err, sizeof err);
    FILE *c = outset_fopen(&os, "c.csv", err, sizeof err);
    if (a && c) {
        fputs("a\n", a);
        fputs("c\n", c);
    }
    path_in(path, sizeof path, "set-dir/c.csv");
    mkdir(path, 0777);
    CHECK(t, outset_commit(&os, err, sizeof err) != 0 && strstr(err, "c.csv: not a regular file"),
          "late directory: %s", err);
    path_in(path, sizeof path, "set-dir/a.csv");
    CHECK(t, !exists(path), "a.csv (renamed first) did not appear");
    CHECK(t, temporaries(dir) == 0, "temporaries removed");

    /* A sub-name whose folder is a file. */
    outset_open(&os, dir, err, sizeof err);
    path_in(path, sizeof path, "set-dir/plain");
    write_file(path, "x");
    CHECK(t, !outset_fopen(&os, "plain/x.csv", err, sizeof err) && strstr(err, "plain: not a folder"),
          "sub-name under a file: %s", err);
    outset_abort(&os);
    CHECK(t, !outset_open(&os, dir, err, sizeof err) &&
             !outset_fopen(&os, "../x.csv", err, sizeof err) && strstr(err, "not a file name"),
          "names leaving the folder are refused: %s", err);
    outset_abort(&os);
}

/* Two folders committed together: a directory in the way in the second
 * keeps the first one's files out too. */
static void test_two_folders(struct tally *t)
{
    char d1[256], d2[256], path[512], err[1024] = "";
    fresh_dir(d1, sizeof d1, "pair-data");
    fresh_dir(d2, sizeof d2, "pair-figures");
    path_in(path, sizeof path, "pair-figures/x.png");
    mkdir(path, 0777);
    struct outset data, figs;
    outset_open(&data, d1, err, sizeof err);
    outset_open(&figs, d2, err, sizeof err);
    FILE *csv = outset_fopen(&data, "x.csv", err, sizeof err);
    if (csv)
        fputs("1\n", csv);
    const char *png = outset_tmp_path(&figs, "y.png", err, sizeof err);
    if (png)
        write_file(png, "png");
    /* x.png was refused when added, so it is the second set's failure. */
    CHECK(t, !outset_tmp_path(&figs, "x.png", err, sizeof err), "x.png refused");
    struct outset *both[2] = {&data, &figs};
    CHECK(t, outset_commit_all(both, 2, err, sizeof err) != 0 && strstr(err, "x.png"),
          "commit of both: %s", err);
    path_in(path, sizeof path, "pair-data/x.csv");
    CHECK(t, !exists(path), "the data did not appear");
    path_in(path, sizeof path, "pair-figures/y.png");
    CHECK(t, !exists(path), "nor the other figure");
    CHECK(t, temporaries(d1) == 0 && temporaries(d2) == 0, "temporaries removed");
}

/* A folder the set creates goes again when nothing is written into it. */
static void test_made_folder(struct tally *t)
{
    char dir[256], top[256], err[1024] = "";
    path_in(top, sizeof top, "made");
    path_in(dir, sizeof dir, "made/deeper/");
    struct outset os;
    CHECK(t, outset_open(&os, dir, err, sizeof err) == 0, "open: %s", err);
    CHECK(t, exists(top), "created");
    FILE *fp = outset_fopen(&os, "x.csv", err, sizeof err);
    if (fp)
        fputs("x\n", fp);
    outset_abort(&os);
    CHECK(t, !exists(top), "removed again by the abort");
}

/* In a child process, RLIMIT_FSIZE makes the second of three files fail
 * with EFBIG: the commit reports "File too large" naming it, nothing
 * appears. The child sends its message through a pipe. */
static void test_write_error(struct tally *t)
{
    char dir[256], path[512];
    fresh_dir(dir, sizeof dir, "set-full");
    int fds[2];
    if (pipe(fds) != 0)
        return;
    pid_t pid = fork();
    if (pid == 0) {
        close(fds[0]);
        signal(SIGXFSZ, SIG_IGN);
        struct rlimit rl = {65536, 65536};
        setrlimit(RLIMIT_FSIZE, &rl);
        char err[1024] = "";
        struct outset os;
        int rc = outset_open(&os, dir, err, sizeof err);
        FILE *a = outset_fopen(&os, "a.csv", err, sizeof err);
        FILE *b = outset_fopen(&os, "b.csv", err, sizeof err);
        FILE *c = outset_fopen(&os, "c.csv", err, sizeof err);
        if (rc == 0 && a && b && c) {
            fputs("small\n", a);
            for (int i = 0; i < 20000; i++)
                fputs("0.123456789,1.23456789\n", b);
            fputs("small\n", c);
            rc = outset_commit(&os, err, sizeof err);
        }
        if (write(fds[1], err, strlen(err)) < 0)
            _exit(3);
        _exit(rc == 0 ? 0 : 1);
    }
    close(fds[1]);
    char msg[1024];
    ssize_t n = read(fds[0], msg, sizeof msg - 1);
    msg[n > 0 ? n : 0] = '\0';
    close(fds[0]);
    int status;
    waitpid(pid, &status, 0);
    CHECK(t, WIFEXITED(status) && WEXITSTATUS(status) == 1, "the commit failed");
    CHECK(t, strstr(msg, "set-full/b.csv: cannot write: File too large"), "message: %s", msg);
    path_in(path, sizeof path, "set-full/a.csv");
    CHECK(t, !exists(path), "a.csv did not appear");
    path_in(path, sizeof path, "set-full/c.csv");
    CHECK(t, !exists(path), "c.csv did not appear");
    CHECK(t, temporaries(dir) == 0, "temporaries removed");
}

/* A PID that surely is dead: a child's, waited for. */
static long dead_pid(void)
{
    pid_t pid = fork();
    if (pid == 0)
        _exit(0);
    waitpid(pid, NULL, 0);
    return (long)pid;
}

static void test_stale(struct tally *t)
{
    char dir[256], path[512], err[1024];
    fresh_dir(dir, sizeof dir, "stale");
    long dead = dead_pid(), alive = (long)getppid();
    snprintf(path, sizeof path, "%s/" PRV_TMP_PREFIX "%ld.abc123", dir, dead);
    mkdir(path, 0777);
    snprintf(path, sizeof path, "%s/" PRV_TMP_PREFIX "%ld.abc123/x.csv", dir, dead);
    write_file(path, "half a file");
    snprintf(path, sizeof path, "%s/" PRV_TMP_PREFIX "%ld.y.png", dir, dead);
    write_file(path, "half a png");
    snprintf(path, sizeof path, "%s/" PRV_TMP_PREFIX "%ld.def456", dir, alive);
    mkdir(path, 0777);
    path_in(path, sizeof path, "stale/.prv-tmp-not-ours");
    write_file(path, "keep");
    struct outset os;
    CHECK(t, outset_open(&os, dir, err, sizeof err) == 0, "open: %s", err);
    outset_abort(&os);
    CHECK(t, temporaries(dir) == 1, "only the living process's temporary is left: %d",
          temporaries(dir));
    snprintf(path, sizeof path, "%s/" PRV_TMP_PREFIX "%ld.def456", dir, alive);
    CHECK(t, exists(path), "a living process's temporary is kept");
    path_in(path, sizeof path, "stale/.prv-tmp-not-ours");
    CHECK(t, exists(path), "a file of another name is kept");
}

/* The single-file layer: a directory, a symbolic link, a device refused. */
static void test_atomic(struct tally *t)
{
    char dir[256], path[512], link[512];
    fresh_dir(dir, sizeof dir, "atomic");
    struct atomic_file af;
    CHECK(t, atomic_open(&af, dir) != 0 && strstr(af.error, "not a regular file (a directory)"),
          "a directory: %s", af.error);
    path_in(path, sizeof path, "atomic/target");
    write_file(path, "old");
    path_in(link, sizeof link, "atomic/link");
    if (symlink(path, link) == 0)
        CHECK(t, atomic_open(&af, link) != 0 && strstr(af.error, "(a symbolic link)"),
              "a symbolic link: %s", af.error);
    CHECK(t, atomic_open(&af, path) == 0, "a regular file: %s", af.error);
    fputs("new", af.fp);
    CHECK(t, atomic_commit(&af) == 0, "commit: %s", af.error);
    char text[64];
    read_text(path, text, sizeof text);
    CHECK(t, !strcmp(text, "new"), "replaced: '%s'", text);
    CHECK(t, temporaries(dir) == 0, "no temporary left");
    struct stat before, after;
    if (geteuid() == 0 && stat("/dev/full", &before) == 0) {
        CHECK(t, atomic_open(&af, "/dev/full") != 0 &&
                 strstr(af.error, "/dev/full: not a regular file (a character device)"),
              "/dev/full: %s", af.error);
        CHECK(t, stat("/dev/full", &after) == 0 && S_ISCHR(after.st_mode) &&
                 after.st_rdev == before.st_rdev, "/dev/full is still the device");
    }
}

/* SIGINT sets the flag; the commit then fails and moves nothing. */
static void test_interrupted_commit(struct tally *t)
{
    char dir[256], path[512];
    fresh_dir(dir, sizeof dir, "set-int");
    pid_t pid = fork();
    if (pid == 0) {
        char err[1024] = "";
        struct outset os;
        prv_interrupt_install();
        outset_open(&os, dir, err, sizeof err);
        FILE *fp = outset_fopen(&os, "a.csv", err, sizeof err);
        if (fp)
            fputs("a\n", fp);
        raise(SIGINT);
        int rc = outset_commit(&os, err, sizeof err);
        _exit(rc != 0 && !strcmp(err, "interrupted") ? prv_interrupt_exit_code() : 0);
    }
    int status;
    waitpid(pid, &status, 0);
    CHECK(t, WIFEXITED(status) && WEXITSTATUS(status) == PRV_EXIT_INTERRUPTED,
          "the signal is caught and the commit fails 'interrupted'");
    path_in(path, sizeof path, "set-int/a.csv");
    CHECK(t, !exists(path) && temporaries(dir) == 0, "nothing written, nothing left");
}

/* ---- Through bin/prv ------------------------------------------------------------ */

/* A report source without directives, and the folders it names. */
static void report_fixture(const char *big)
{
    char path[512];
    fresh_dir(path, sizeof path, "rep");
    fresh_dir(path, sizeof path, "rep/data");
    fresh_dir(path, sizeof path, "rep/figures");
    fresh_dir(path, sizeof path, "rep/cases");
    fresh_dir(path, sizeof path, "rep/out");
    path_in(path, sizeof path, "rep/report.md");
    FILE *fp = fopen(path, "w");
    if (!fp)
        return;
    fputs("# A report\n\nSome text.\n", fp);
    for (int i = 0; big && i < 2000; i++)
        fprintf(fp, "%s\n", big);
    fclose(fp);
}

static void report_command(char *cmd, size_t len, const char *pre, const char *out)
{
    snprintf(cmd, len, "%s %s report %s/rep/report.md --data %s/rep/data --figures %s/rep/figures"
             " --cases %s/rep/cases -o %s", pre, prv_bin(), root, root, root, root, out);
}

/* -o DEVICE exits 1 naming it, and leaves the device node as it was. */
static int report_to_device(struct tally *t, const char *device)
{
    char cmd[4096], dir[512];
    struct run_out r;
    struct stat before, after;
    if (stat(device, &before) != 0 || !S_ISCHR(before.st_mode))
        return 0;
    int failed = t->failed;
    report_command(cmd, sizeof cmd, "", device);
    run_sh(cmd, &r);
    CHECK(t, r.exit_code == PRV_EXIT_IO, "-o %s exits 4, got %d: %s", device, r.exit_code,
          r.text);
    CHECK(t, strstr(r.text, ": not a regular file (a character device)") && strstr(r.text, device),
          "message: %s", r.text);
    CHECK(t, stat(device, &after) == 0 && S_ISCHR(after.st_mode) &&
             after.st_rdev == before.st_rdev, "%s is still the device", device);
    snprintf(dir, sizeof dir, "%.*s", (int)(strrchr(device, '/') - device), device);
    CHECK(t, temporaries(dir) == 0, "no temporary left in %s", dir);
    return t->failed == failed;
}

static void test_report_targets(struct tally *t)
{
    char cmd[4096], out[512], dir[512];
    struct run_out r;
    report_fixture(NULL);
    path_in(out, sizeof out, "rep/out");
    report_command(cmd, sizeof cmd, "", out);
    run_sh(cmd, &r);
    CHECK(t, r.exit_code == PRV_EXIT_IO, "-o an existing folder exits 4, got %d: %s",
          r.exit_code, r.text);
    CHECK(t, strstr(r.text, "rep/out: not a regular file (a directory)"), "message: %s", r.text);
    path_in(dir, sizeof dir, "rep");
    CHECK(t, temporaries(dir) == 0, "no temporary left in the folder");

    path_in(out, sizeof out, "rep/out/report.html");
    report_command(cmd, sizeof cmd, "", out);
    run_sh(cmd, &r);
    CHECK(t, r.exit_code == 0 && is_file(out), "a file: exit %d: %s", r.exit_code, r.text);

    /* A device: first a node of our own, the same device as /dev/full
     * (1, 7); /dev/full itself only once that one was left alone, so that a
     * regression cannot take the machine's /dev/full. */
    char node[512];
    path_in(node, sizeof node, "rep/full");
    if (mknod(node, S_IFCHR | 0666, makedev(1, 7)) != 0) {
        printf("outputs: skipped -o DEVICE (mknod: %s; needs root)\n", strerror(errno));
        return;
    }
    int ok = report_to_device(t, node);
    if (ok)
        report_to_device(t, "/dev/full");
}

/* A full disk, as a file size limit: the reason is said, nothing is left. */
static void test_report_full(struct tally *t)
{
    char cmd[4096], out[512], dir[512];
    struct run_out r;
    report_fixture("A line of text that makes the report larger than the limit of the test.");
    path_in(out, sizeof out, "rep/out/big.html");
    report_command(cmd, sizeof cmd, "trap '' XFSZ; ulimit -f 64;", out);
    run_sh(cmd, &r);
    CHECK(t, r.exit_code == PRV_EXIT_IO, "exit 4, got %d: %s", r.exit_code, r.text);
    CHECK(t, strstr(r.text, "big.html: cannot write: File too large"), "the reason: %s", r.text);
    path_in(dir, sizeof dir, "rep/out");
    CHECK(t, !exists(out) && temporaries(dir) == 0, "nothing written, nothing left");
}

/* figdiff with a directory where index.html goes: none of the difference
 * files appear. */
static void test_figdiff_dir(struct tally *t)
{
    char cmd[4096], ref[512], new[512], diff[512], path[600];
    struct run_out r;
    fresh_dir(ref, sizeof ref, "fd-ref");
    fresh_dir(new, sizeof new, "fd-new");
    fresh_dir(diff, sizeof diff, "fd-diff");
    snprintf(path, sizeof path, "%s/index.html", diff);
    mkdir(path, 0777);
    snprintf(path, sizeof path, "%s/a.csv", ref);
    write_file(path, "x [bar]\n1\n");
    snprintf(path, sizeof path, "%s/a.csv", new);
    write_file(path, "x [bar]\n2\n");
    snprintf(cmd, sizeof cmd, "%s figdiff %s %s --diff-dir %s", prv_bin(), ref, new, diff);
    run_sh(cmd, &r);
    CHECK(t, r.exit_code == PRV_EXIT_IO, "exit 4 (cannot write), got %d: %s", r.exit_code, r.text);
    CHECK(t, strstr(r.text, "fd-diff/index.html: not a regular file (a directory)"), "message: %s",
          r.text);
    CHECK(t, count_entries(diff, "") == 1, "nothing but the directory in the way: %d",
          count_entries(diff, ""));
}

/* `prv ARGS -o OUT --figures FIGS` with a directory at OUT_OR_FIGS/BLOCKED:
 * exit 1 naming it, and nothing else in FIGS (nor in OUT when its files
 * are ours to check). */
static void check_blocked(struct tally *t, const char *args, const char *name, int in_figs,
                          const char *blocked, int check_out)
{
    char cmd[4096], out[512], figs[512], path[1200];
    struct run_out r;
    snprintf(path, sizeof path, "%s-out", name);
    fresh_dir(out, sizeof out, path);
    snprintf(path, sizeof path, "%s-figs", name);
    fresh_dir(figs, sizeof figs, path);
    snprintf(path, sizeof path, "%s/%s", in_figs ? figs : out, blocked);
    mkdir(path, 0777);
    snprintf(cmd, sizeof cmd, "%s %s -o %s --figures %s", prv_bin(), args, out, figs);
    run_sh(cmd, &r);
    CHECK(t, r.exit_code == PRV_EXIT_IO, "%s: exit 4, got %d: %s", name, r.exit_code, r.text);
    snprintf(path, sizeof path, "%s: not a regular file (a directory)", blocked);
    CHECK(t, strstr(r.text, path), "%s: message: %s", name, r.text);
    CHECK(t, count_entries(figs, "") == in_figs, "%s: %d entries in --figures", name,
          count_entries(figs, ""));
    CHECK(t, !check_out || count_entries(out, "") == !in_figs, "%s: %d entries in -o", name,
          count_entries(out, ""));
}

/* datasheet: a directory named like the PDF keeps its charts out of both
 * folders; run: one figure's name taken, no figure appears (the results
 * in -o are written by results.c on their own for now). */
static void test_blocked_commands(struct tally *t)
{
    check_blocked(t, "datasheet cases/valves/paper.ini", "ds", 0, "datasheet.pdf", 1);
    check_blocked(t, "datasheet cases/valves/paper.ini", "ds2", 1, "datasheet-paper-pq.csv", 1);
    check_blocked(t, "run cases/transient-100bar.ini --set t_end=50ms", "run", 1,
                  "transient-100bar-step.svg", 0);
}

/* Ctrl-C during a long `prv calibrate`: exit 130, no record, nothing left.
 * The record's set is open from the start, so the signal finds it. */
static void test_calibrate_sigint(struct tally *t)
{
    char dir[256], path[512], cwd[1024];
    fresh_dir(dir, sizeof dir, "cal");
    if (!getcwd(cwd, sizeof cwd))
        return;
    snprintf(path, sizeof path, "%s/fit.ini", dir);
    FILE *fp = fopen(path, "w");
    if (!fp)
        return;
    fprintf(fp, "[calibration]\nbase = %s/cases/transient-100bar.ini\nrecord = fit.md\n"
                "sobol_points = 100000\nmax_evals = 100000\n"
                "[parameters]\ny0 = 5 mm .. 20 mm @ 10 mm\n"
                "[runs]\nshort = t_end=20ms\n"
                "[targets]\nopening = short.main_opening_bar ~ 5 +- 0.01\n"
                "[reasons]\ny0 = the test's\n", cwd);
    fclose(fp);
    char log[512];
    path_in(log, sizeof log, "cal.stderr");
    pid_t pid = fork();
    if (pid == 0) {
        if (!freopen("/dev/null", "w", stdout) || !freopen(log, "w", stderr))
            _exit(127);
        execl(prv_bin(), prv_bin(), "calibrate", path, (char *)NULL);
        _exit(127);
    }
    int seen = 0;
    for (int i = 0; i < 200 && !seen; i++) {
        struct timespec ts = {0, 20000000};
        nanosleep(&ts, NULL);
        seen = temporaries(dir) > 0;
    }
    CHECK(t, seen, "the record's temporary exists while calibrate runs");
    kill(pid, SIGINT);
    int status = 0, waited = 0;
    for (int i = 0; i < 1000 && !waited; i++) {
        struct timespec ts = {0, 20000000};
        nanosleep(&ts, NULL);
        waited = waitpid(pid, &status, WNOHANG) == pid;
    }
    if (!waited) {
        kill(pid, SIGKILL);
        waitpid(pid, &status, 0);
    }
    CHECK(t, waited, "calibrate stopped within 20 s of Ctrl-C");
    CHECK(t, WIFEXITED(status) && WEXITSTATUS(status) == PRV_EXIT_INTERRUPTED,
          "exit %d (signal %d), want %d", WIFEXITED(status) ? WEXITSTATUS(status) : -1,
          WIFSIGNALED(status) ? WTERMSIG(status) : 0, PRV_EXIT_INTERRUPTED);
    char text[1024];
    read_text(log, text, sizeof text);
    CHECK(t, !strncmp(text, "prv: interrupted after ", 23), "says so: %s", text);
    snprintf(path, sizeof path, "%s/fit.md", dir);
    CHECK(t, !exists(path), "no record written");
    CHECK(t, temporaries(dir) == 0, "no temporary left: %d", temporaries(dir));
}

int main(void)
{
    struct tally t = {0, 0};
    snprintf(root, sizeof root, "/tmp/prv-outputs-XXXXXX");
    if (!mkdtemp(root)) {
        fprintf(stderr, "outputs: %s\n", strerror(errno));
        t.failed++;
        return tally_report(&t, "outputs");
    }
    test_commit(&t);
    test_directory_target(&t);
    test_two_folders(&t);
    test_made_folder(&t);
    test_write_error(&t);
    test_stale(&t);
    test_atomic(&t);
    test_interrupted_commit(&t);
    test_report_targets(&t);
    test_report_full(&t);
    test_figdiff_dir(&t);
    test_blocked_commands(&t);
    test_calibrate_sigint(&t);
    if (!getenv("PRV_KEEP_FIXTURES"))
        remove_scratch(root, "/tmp/prv-outputs-");
    else
        printf("fixtures kept in %s\n", root);
    return tally_report(&t, "outputs");
}

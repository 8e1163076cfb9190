/* test_figdiff.c — PNG, CSV and folder comparison on images made here with cairo.
 *
 * Everything happens in a mkdtemp folder under /tmp, removed at the end unless
 * FIGDIFF_KEEP is set in the environment (then its path is printed). */
#include "harness.h"
#include "shell.h"
#include "figdiff/figdiff.h"

#include <cairo.h>
#include <dirent.h>
#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

static char root[64];

static const char *path_in(char *buf, size_t size, const char *rel)
{
    snprintf(buf, size, "%s/%s", root, rel);
    return buf;
}

/* ---- images ---------------------------------------------------------------- */

static cairo_surface_t *surface_filled(cairo_format_t fmt, int w, int h, uint32_t argb)
{
    cairo_surface_t *s = cairo_image_surface_create(fmt, w, h);
    cairo_surface_flush(s);
    unsigned char *d = cairo_image_surface_get_data(s);
    int stride = cairo_image_surface_get_stride(s);
    for (int y = 0; y < h; y++)
        for (int x = 0; x < w; x++)
            memcpy(d + (size_t)y * stride + 4 * (size_t)x, &argb, 4);
    cairo_surface_mark_dirty(s);
    return s;
}

/* Premultiplied ARGB32 value (or RGB24 with a = 255). */
static void set_px(cairo_surface_t *s, int x, int y, uint32_t argb)
{
    cairo_surface_flush(s);
    unsigned char *d = cairo_image_surface_get_data(s);
    int stride = cairo_image_surface_get_stride(s);
    memcpy(d + (size_t)y * stride + 4 * (size_t)x, &argb, 4);
    cairo_surface_mark_dirty(s);
}

static uint32_t get_px(cairo_surface_t *s, int x, int y)
{
    uint32_t v;
    cairo_surface_flush(s);
    memcpy(&v, cairo_image_surface_get_data(s) + (size_t)y * cairo_image_surface_get_stride(s)
                   + 4 * (size_t)x, 4);
    return v;
}

static int save(cairo_surface_t *s, const char *rel)
{
    char p[512];
    int ok = cairo_surface_write_to_png(s, path_in(p, sizeof p, rel)) == CAIRO_STATUS_SUCCESS;
    cairo_surface_destroy(s);
    return ok;
}

/* A w x h white RGB24 image with an optional black block [bx, bx+bw) x [by, by+bh). */
static int save_white(const char *rel, int w, int h, int bx, int by, int bw, int bh)
{
    cairo_surface_t *s = surface_filled(CAIRO_FORMAT_RGB24, w, h, 0xffffffffu);
    for (int y = by; y < by + bh; y++)
        for (int x = bx; x < bx + bw; x++)
            set_px(s, x, y, 0xff000000u);
    return save(s, rel);
}

static int write_text(const char *rel, const char *text)
{
    char p[512];
    FILE *f = fopen(path_in(p, sizeof p, rel), "wb");
    if (!f)
        return 0;
    fputs(text, f);
    return fclose(f) == 0;
}

static int exists(const char *rel)
{
    char p[512];
    return file_exists(path_in(p, sizeof p, rel));
}

static char *slurp_stream(FILE *f)
{
    fflush(f);
    long n = ftell(f);
    rewind(f);
    char *b = malloc((size_t)n + 1);
    size_t got = fread(b, 1, (size_t)n, f);
    b[got] = '\0';
    return b;
}

static int rm_rf(const char *path)
{
    struct stat st;
    if (lstat(path, &st) != 0)
        return -1;
    if (S_ISDIR(st.st_mode)) {
        DIR *d = opendir(path);
        struct dirent *de;
        while (d && (de = readdir(d))) {
            char p[1024];
            if (!strcmp(de->d_name, ".") || !strcmp(de->d_name, ".."))
                continue;
            snprintf(p, sizeof p, "%s/%s", path, de->d_name);
            rm_rf(p);
        }
        if (d)
            closedir(d);
        return rmdir(path);
    }
    return unlink(path);
}

/* No PATH.tmp.PID left behind by the atomic writes. */
static int no_temporaries(const char *dir)
{
    DIR *d = opendir(dir);
    struct dirent *de;
    int clean = 1;
    if (!d)
        return 0;
    while ((de = readdir(d)))
        if (strstr(de->d_name, ".tmp."))
            clean = 0;
    closedir(d);
    return clean;
}

/* Runs figdiff_main with stdout and stderr sent to /dev/null. */
static int run_cli(int argc, char **argv)
{
    fflush(stdout);
    fflush(stderr);
    int saved_out = dup(1), saved_err = dup(2);
    FILE *null = fopen("/dev/null", "w");
    if (null) {
        dup2(fileno(null), 1);
        dup2(fileno(null), 2);
        fclose(null);
    }
    int rc = figdiff_main(argc, argv);
    fflush(stdout);
    fflush(stderr);
    if (saved_out >= 0) {
        dup2(saved_out, 1);
        close(saved_out);
    }
    if (saved_err >= 0) {
        dup2(saved_err, 2);
        close(saved_err);
    }
    return rc;
}

/* ---- PNG ------------------------------------------------------------------- */

static void test_identical(struct tally *t)
{
    char a[512], b[512], c[512];
    struct figdiff_png_result r;
    CHECK(t, save_white("id_a.png", 40, 30, 5, 5, 10, 10), "write id_a.png");
    CHECK(t, save_white("id_b.png", 40, 30, 5, 5, 10, 10), "write id_b.png");
    figdiff_png(path_in(a, sizeof a, "id_a.png"), path_in(b, sizeof b, "id_b.png"), NULL, NULL,
                &r);
    CHECK(t, r.status == FIGDIFF_PASS, "identical: status %d: %s", r.status, r.message);
    CHECK(t, r.identical_bytes == 1, "identical bytes");
    CHECK(t, r.changed == 0, "changed %ld", r.changed);
    CHECK(t, r.max_diff == 0, "max diff %d", r.max_diff);
    CHECK_NEAR(t, r.rms, 0.0, 0.0, "identical RMS");
    CHECK(t, r.ref_w == 40 && r.ref_h == 30 && r.new_w == 40 && r.new_h == 30, "sizes");
    CHECK(t, r.channels == 3, "opaque images compare RGB, got %d", r.channels);

    /* Same pixels, other bytes: bytes after IEND are ignored by the decoder. */
    char *png = slurp_file(a, NULL);
    FILE *f = fopen(path_in(c, sizeof c, "id_c.png"), "wb");
    CHECK(t, png && f, "copy id_a.png");
    if (png && f) {
        struct stat st;
        stat(a, &st);
        fwrite(png, 1, (size_t)st.st_size, f);
        fputs("trailing bytes", f);
    }
    if (f)
        fclose(f);
    free(png);
    figdiff_png(a, c, NULL, NULL, &r);
    CHECK(t, r.status == FIGDIFF_PASS && r.identical_bytes == 0 && r.changed == 0,
          "same pixels, other bytes: status %d bytes %d changed %ld: %s", r.status,
          r.identical_bytes, r.changed, r.message);
}

static void test_one_pixel(struct tally *t)
{
    char a[512], b[512], d[512];
    struct figdiff_png_result r;
    CHECK(t, save_white("px_a.png", 10, 10, 0, 0, 0, 0), "write px_a.png");
    cairo_surface_t *s = surface_filled(CAIRO_FORMAT_RGB24, 10, 10, 0xffffffffu);
    set_px(s, 3, 4, 0xffd7fff5u); /* R -40, G 0, B -10 */
    CHECK(t, save(s, "px_b.png"), "write px_b.png");
    path_in(d, sizeof d, "diffs/px-diff.png");
    figdiff_png(path_in(a, sizeof a, "px_a.png"), path_in(b, sizeof b, "px_b.png"), d, NULL,
                &r);
    CHECK(t, r.changed == 1, "changed %ld, want 1", r.changed);
    CHECK(t, r.npixels == 100, "npixels %ld", r.npixels);
    CHECK(t, r.max_diff == 40, "max diff %d, want 40", r.max_diff);
    /* (40^2 + 0^2 + 10^2) / (100 pixels * 3 channels) */
    CHECK_NEAR(t, r.rms, sqrt(1700.0 / 300.0), 1e-12, "one-pixel RMS");
    CHECK(t, r.status == FIGDIFF_FAIL, "RMS 2.38 > 1 fails: %s", r.message);
    CHECK(t, r.diff_written == 1, "diff written: %d", r.diff_written);

    cairo_surface_t *ds = cairo_image_surface_create_from_png(d);
    CHECK(t, cairo_surface_status(ds) == CAIRO_STATUS_SUCCESS, "decode diff image");
    if (cairo_surface_status(ds) == CAIRO_STATUS_SUCCESS) {
        CHECK(t, cairo_image_surface_get_width(ds) == 10 && cairo_image_surface_get_height(ds) == 10,
              "diff image size");
        uint32_t hot = get_px(ds, 3, 4), cold = get_px(ds, 9, 0);
        CHECK(t, ((hot >> 16) & 255) == 255 && ((hot >> 8) & 255) == 0,
              "changed pixel is red/magenta: %08x", (unsigned)hot);
        int cr = (cold >> 16) & 255, cg = (cold >> 8) & 255, cb = cold & 255;
        CHECK(t, cr == cg && cg == cb && cr >= 190, "unchanged pixel is light grey: %08x",
              (unsigned)cold);
        uint32_t halo = get_px(ds, 7, 8), out = get_px(ds, 8, 4);
        CHECK(t, halo == 0xffffbee1u, "pixel 4 away is in the pink halo: %08x", (unsigned)halo);
        CHECK(t, out != 0xffffbee1u && (out & 0xff) == ((out >> 8) & 0xff),
              "pixel 5 away is not: %08x", (unsigned)out);
    }
    cairo_surface_destroy(ds);

    /* a tolerance above the RMS lets it pass, and writes nothing */
    struct figdiff_options o;
    figdiff_options_init(&o);
    o.rms_tol = 2.5;
    path_in(d, sizeof d, "diffs/px2-diff.png");
    figdiff_png(a, b, d, &o, &r);
    CHECK(t, r.status == FIGDIFF_PASS && r.changed == 1, "rms_tol 2.5 passes: %s", r.message);
    CHECK(t, !exists("diffs/px2-diff.png"), "no diff image for a pass");
}

static void test_tolerance(struct tally *t)
{
    char a[512], b[512], d[512];
    struct figdiff_png_result r;
    CHECK(t, save_white("tol_ref.png", 100, 100, 0, 0, 0, 0), "write tol_ref.png");
    cairo_surface_t *s = surface_filled(CAIRO_FORMAT_RGB24, 100, 100, 0xffffffffu);
    set_px(s, 50, 50, 0xffffe1ffu); /* G -30 */
    CHECK(t, save(s, "tol_small.png"), "write tol_small.png");
    CHECK(t, save_white("tol_big.png", 100, 100, 10, 20, 20, 20), "write tol_big.png");

    path_in(d, sizeof d, "diffs/small-diff.png");
    figdiff_png(path_in(a, sizeof a, "tol_ref.png"), path_in(b, sizeof b, "tol_small.png"), d,
                NULL, &r);
    CHECK(t, r.status == FIGDIFF_PASS, "small change passes: %s", r.message);
    CHECK(t, r.changed == 1 && r.max_diff == 30, "small: changed %ld max %d", r.changed,
          r.max_diff);
    CHECK_NEAR(t, r.rms, sqrt(900.0 / 30000.0), 1e-12, "small RMS");
    CHECK(t, !exists("diffs/small-diff.png"), "no diff image for a pass");

    path_in(d, sizeof d, "diffs/big-diff.png");
    figdiff_png(a, path_in(b, sizeof b, "tol_big.png"), d, NULL, &r);
    CHECK(t, r.status == FIGDIFF_FAIL, "large change fails: %s", r.message);
    CHECK(t, r.changed == 400 && r.max_diff == 255, "large: changed %ld max %d", r.changed,
          r.max_diff);
    /* 400 pixels x 3 channels of 255 over 30000 values */
    CHECK_NEAR(t, r.rms, 255.0 * sqrt(1200.0 / 30000.0), 1e-9, "large RMS");
    CHECK(t, strstr(r.message, "400") && strstr(r.message, "255"), "numbers in message: %s",
          r.message);
    cairo_surface_t *ds = cairo_image_surface_create_from_png(d);
    CHECK(t, cairo_surface_status(ds) == CAIRO_STATUS_SUCCESS, "decode big-diff.png");
    if (cairo_surface_status(ds) == CAIRO_STATUS_SUCCESS) {
        CHECK(t, cairo_image_surface_get_width(ds) == 100 &&
                     cairo_image_surface_get_height(ds) == 100,
              "big-diff.png is 100x100");
        CHECK(t, get_px(ds, 15, 25) == 0xffff0000u, "largest difference is pure red: %08x",
              (unsigned)get_px(ds, 15, 25));
    }
    cairo_surface_destroy(ds);
    char dd[512];
    CHECK(t, no_temporaries(path_in(dd, sizeof dd, "diffs")), "no temporaries left");
}

static void test_alpha(struct tally *t)
{
    char a[512], b[512];
    struct figdiff_png_result r;
    cairo_surface_t *s = surface_filled(CAIRO_FORMAT_ARGB32, 4, 4, 0x00000000u);
    CHECK(t, save(s, "al_a.png"), "write al_a.png");
    s = surface_filled(CAIRO_FORMAT_ARGB32, 4, 4, 0x00000000u);
    set_px(s, 1, 2, 0xffff0000u);
    CHECK(t, save(s, "al_b.png"), "write al_b.png");
    figdiff_png(path_in(a, sizeof a, "al_a.png"), path_in(b, sizeof b, "al_b.png"), NULL, NULL,
                &r);
    CHECK(t, r.channels == 4, "transparent images compare RGBA: %d", r.channels);
    CHECK(t, r.changed == 1 && r.max_diff == 255, "alpha: changed %ld max %d", r.changed,
          r.max_diff);
    /* R and A differ by 255 in one pixel: 2 x 255^2 over 16 x 4 values */
    CHECK_NEAR(t, r.rms, 255.0 * sqrt(2.0 / 64.0), 1e-9, "RGBA RMS");
}

static void test_size_and_errors(struct tally *t)
{
    char a[512], b[512], d[512];
    struct figdiff_png_result r;
    CHECK(t, save_white("sz_a.png", 10, 10, 0, 0, 0, 0), "write sz_a.png");
    CHECK(t, save_white("sz_b.png", 12, 8, 0, 0, 0, 0), "write sz_b.png");
    path_in(d, sizeof d, "diffs/sz-diff.png");
    figdiff_png(path_in(a, sizeof a, "sz_a.png"), path_in(b, sizeof b, "sz_b.png"), d, NULL, &r);
    CHECK(t, r.status == FIGDIFF_FAIL, "other size fails");
    CHECK(t, strstr(r.message, "10x10") && strstr(r.message, "12x8"),
          "message names both sizes: %s", r.message);
    CHECK(t, r.ref_w == 10 && r.ref_h == 10 && r.new_w == 12 && r.new_h == 8, "sizes reported");

    figdiff_png(a, path_in(b, sizeof b, "nope.png"), NULL, NULL, &r);
    CHECK(t, r.status == FIGDIFF_ERROR && strstr(r.message, "nope.png"),
          "missing file: status %d: %s", r.status, r.message);
    CHECK(t, write_text("garbage.png", "this is not a PNG\n"), "write garbage.png");
    figdiff_png(a, path_in(b, sizeof b, "garbage.png"), NULL, NULL, &r);
    CHECK(t, r.status == FIGDIFF_FAIL && strstr(r.message, "decode"),
          "undecodable file: status %d: %s", r.status, r.message);
}

/* ---- CSV ------------------------------------------------------------------- */

static double atol_p1(const char *column, void *ctx)
{
    (void)ctx;
    return strcmp(column, "p1 [bar]") == 0 ? 1e-3 : 0.0;
}

static void test_csv(struct tally *t)
{
    char a[512], b[512];
    struct figdiff_csv_result r;
    struct figdiff_options o;
    const char *ref = "t [s],p1 [bar],state\n0,1.0,open\n0.5,2.0,open\n1,3.0,closed\n";
    CHECK(t, write_text("ref.csv", ref), "write ref.csv");
    path_in(a, sizeof a, "ref.csv");
    path_in(b, sizeof b, "new.csv");
    figdiff_options_init(&o);
    o.atol_for = atol_p1;

    /* same numbers written differently, CRLF line ends */
    write_text("new.csv", "t [s],p1 [bar],state\r\n0.0,1,open\r\n5e-1,2.00,open\r\n1,3,closed\r\n");
    CHECK(t, figdiff_csv(a, b, NULL, &r) == FIGDIFF_PASS, "same numbers pass: %s", r.message);
    CHECK(t, r.ref_rows == 3 && r.new_rows == 3 && r.ncols == 3, "rows %zu/%zu cols %zu",
          r.ref_rows, r.new_rows, r.ncols);
    figdiff_csv_result_free(&r);

    write_text("new.csv", "t [s],p1 [bar],state\n0,1.0,open\n0.5,2.0005,open\n1,3.0,closed\n");
    CHECK(t, figdiff_csv(a, b, &o, &r) == FIGDIFF_PASS, "within atol passes: %s", r.message);
    CHECK_NEAR(t, r.max_diff[1], 0.0005, 1e-12, "max diff of p1");
    CHECK(t, r.max_diff[0] == 0.0, "max diff of t");
    figdiff_csv_result_free(&r);
    CHECK(t, figdiff_csv(a, b, NULL, &r) == FIGDIFF_FAIL, "atol 0 fails: %s", r.message);
    figdiff_csv_result_free(&r);

    write_text("new.csv", "t [s],p1 [bar],state\n0,1.0,open\n0.5,2.01,open\n1,3.0,closed\n");
    CHECK(t, figdiff_csv(a, b, &o, &r) == FIGDIFF_FAIL, "beyond atol fails");
    CHECK(t, strstr(r.message, "p1 [bar]") != NULL, "message names the column: %s", r.message);
    CHECK(t, r.first_row == 2 && r.first_col == 1 && r.first_line == 3,
          "first offending row %zu col %zu line %zu", r.first_row, r.first_col, r.first_line);
    CHECK_NEAR(t, r.first_diff, 0.01, 1e-12, "first diff");
    CHECK_NEAR(t, r.first_tol, 1e-3, 0, "first tol");
    CHECK(t, r.bad_cells == 1, "bad cells %zu", r.bad_cells);
    figdiff_csv_result_free(&r);

    /* rtol: |2.01 - 2| = 0.01 <= 0 + 0.01 * 2 */
    figdiff_options_init(&o);
    o.rtol = 0.01;
    CHECK(t, figdiff_csv(a, b, &o, &r) == FIGDIFF_PASS, "within rtol passes: %s", r.message);
    figdiff_csv_result_free(&r);

    /* the table helper */
    struct figdiff_atol_entry tab[] = {{"t [s]", 0.0}, {"*", 0.02}, {NULL, 0}};
    figdiff_options_init(&o);
    o.atol_for = figdiff_atol_table;
    o.atol_ctx = tab;
    CHECK(t, figdiff_csv(a, b, &o, &r) == FIGDIFF_PASS, "atol table '*': %s", r.message);
    figdiff_csv_result_free(&r);

    write_text("new.csv", "t [s],p1 [bar],state\n0,1.0,open\n0.5,2.0,shut\n1,3.0,closed\n");
    CHECK(t, figdiff_csv(a, b, NULL, &r) == FIGDIFF_FAIL && strstr(r.message, "state"),
          "string cell differs: %s", r.message);
    figdiff_csv_result_free(&r);

    write_text("new.csv", "t [s],p2 [bar],state\n0,1.0,open\n0.5,2.0,open\n1,3.0,closed\n");
    CHECK(t, figdiff_csv(a, b, NULL, &r) == FIGDIFF_FAIL && strstr(r.message, "header"),
          "other header fails: %s", r.message);
    figdiff_csv_result_free(&r);

    write_text("new.csv", "t [s],p1 [bar]\n0,1.0\n0.5,2.0\n1,3.0\n");
    CHECK(t, figdiff_csv(a, b, NULL, &r) == FIGDIFF_FAIL && strstr(r.message, "header"),
          "fewer columns fails: %s", r.message);
    figdiff_csv_result_free(&r);

    write_text("new.csv", "t [s],p1 [bar],state\n0,1.0,open\n0.5,2.0,open\n");
    CHECK(t, figdiff_csv(a, b, NULL, &r) == FIGDIFF_FAIL && r.new_rows == 2,
          "fewer rows fails: %s", r.message);
    figdiff_csv_result_free(&r);

    write_text("new.csv", "t [s],p1 [bar],state\n0,1.0,open\n0.5,2.0\n1,3.0,closed\n");
    CHECK(t, figdiff_csv(a, b, NULL, &r) == FIGDIFF_FAIL && r.first_row == 2,
          "short row fails: %s", r.message);
    figdiff_csv_result_free(&r);

    /* quoting: a comma and a quote inside fields */
    write_text("q_ref.csv", "\"a,b\",c\n\"say \"\"hi\"\"\",1\n");
    write_text("q_new.csv", "\"a,b\",c\n\"say \"\"hi\"\"\",1.0\n");
    CHECK(t, figdiff_csv(path_in(a, sizeof a, "q_ref.csv"), path_in(b, sizeof b, "q_new.csv"),
                         NULL, &r) == FIGDIFF_PASS && r.ncols == 2
                 && strcmp(r.columns[0], "a,b") == 0,
          "quoted fields: %s", r.message);
    figdiff_csv_result_free(&r);

    CHECK(t, figdiff_csv(a, path_in(b, sizeof b, "none.csv"), NULL, &r) == FIGDIFF_ERROR,
          "missing CSV is an error: %s", r.message);
    figdiff_csv_result_free(&r);
}

/* ---- folders and command line ---------------------------------------------- */

static void test_dirs(struct tally *t)
{
    char ref[512], res[512], diff[512], p[512];
    path_in(ref, sizeof ref, "ref");
    path_in(res, sizeof res, "res");
    path_in(diff, sizeof diff, "out/diff");
    mkdir(ref, 0777);
    mkdir(res, 0777);
    const char *csv = "t [s],p1 [bar]\n0,1\n1,2\n";
    /* a: changed;  b: only in reference;  c: only in result;  same: equal;
     * d.svg: only in reference;  notes.txt: ignored */
    save_white("ref/a.png", 60, 40, 10, 10, 10, 10);
    save_white("res/a.png", 60, 40, 30, 10, 10, 10);
    write_text("ref/a.csv", csv);
    write_text("res/a.csv", csv);
    write_text("ref/a.svg", "<svg/>");
    write_text("res/a.svg", "<svg></svg>");
    save_white("ref/b.png", 20, 20, 0, 0, 0, 0);
    save_white("res/c.png", 20, 20, 0, 0, 0, 0);
    save_white("ref/same.png", 20, 20, 2, 2, 3, 3);
    save_white("res/same.png", 20, 20, 2, 2, 3, 3);
    write_text("ref/d.svg", "<svg/>");
    write_text("ref/notes.txt", "x");

    FILE *out = tmpfile();
    int n = figdiff_dirs(ref, res, diff, NULL, out);
    char *text = slurp_stream(out);
    fclose(out);
    CHECK(t, n == 4, "4 failures (a.png, b.png, c.png, d.svg), got %d:\n%s", n, text);
    char *la = strstr(text, "FAIL a.png:");
    char *lb = strstr(text, "FAIL b.png: missing");
    char *lc = strstr(text, "FAIL c.png: added");
    char *ld = strstr(text, "FAIL d.svg: missing");
    CHECK(t, la && lb && lc && ld, "lines for a, b (missing), c (added), d (missing):\n%s", text);
    CHECK(t, la && lb && lc && ld && la < lb && lb < lc && lc < ld, "sorted order");
    CHECK(t, strstr(text, "same.png") == NULL && strstr(text, "a.csv") == NULL
                 && strstr(text, "a.svg") == NULL && strstr(text, "notes") == NULL,
          "passing and ignored files are not printed:\n%s", text);
    CHECK(t, la && strstr(la, "60x40") && strstr(la, "200 of 2400 pixels changed")
                 && strstr(la, "max channel diff 255") && strstr(la, "RMS"),
          "a.png line has the numbers:\n%s", text);
    int lines = 0;
    for (char *c = text; *c; c++)
        lines += *c == '\n';
    CHECK(t, lines == 4, "one line per failure, got %d", lines);
    free(text);

    CHECK(t, exists("out/diff/a-diff.png") && exists("out/diff/a-ref.png")
                 && exists("out/diff/a-new.png"),
          "diff, reference and result PNGs in the diff folder");
    CHECK(t, exists("out/diff/b-ref.png") && exists("out/diff/c-new.png"),
          "copies of the missing and added PNGs");
    CHECK(t, !exists("out/diff/same-diff.png"), "no diff for a passing figure");
    char *html = slurp_file(path_in(p, sizeof p, "out/diff/index.html"), NULL);
    CHECK(t, html != NULL, "index.html written");
    if (html) {
        CHECK(t, strstr(html, "a.png") && strstr(html, "b.png") && strstr(html, "c.png")
                     && strstr(html, "d.svg"),
              "index.html names the failing figures");
        CHECK(t, strstr(html, "<img src=\"a-ref.png\"") && strstr(html, "<img src=\"a-new.png\"")
                     && strstr(html, "<img src=\"a-diff.png\""),
              "index.html shows reference | result | diff");
        CHECK(t, strstr(html, "same.png") == NULL, "index.html leaves out passing figures");
        CHECK(t, strstr(html, "4 of 7 files fail") != NULL, "index.html counts");
    }
    free(html);
    CHECK(t, no_temporaries(diff), "no temporaries left in the diff folder");

    /* all equal: 0, and no index.html */
    char diff2[512];
    n = figdiff_dirs(ref, ref, path_in(diff2, sizeof diff2, "out/diff2"), NULL, NULL);
    CHECK(t, n == 0, "a folder against itself: %d", n);
    CHECK(t, !exists("out/diff2/index.html"), "no index.html when all pass");

    /* a CSV that differs counts, and shows in the index */
    write_text("res/a.csv", "t [s],p1 [bar]\n0,1\n1,2.5\n");
    out = tmpfile();
    n = figdiff_dirs(ref, res, diff, NULL, out);
    text = slurp_stream(out);
    fclose(out);
    CHECK(t, n == 5 && strstr(text, "FAIL a.csv") && strstr(text, "p1 [bar]"),
          "changed CSV fails, naming the column (%d):\n%s", n, text);
    free(text);

    CHECK(t, figdiff_dirs(path_in(p, sizeof p, "no-such-dir"), res, NULL, NULL, NULL) == -1,
          "unreadable reference folder is -1");
    CHECK(t, figdiff_dirs(ref, p, NULL, NULL, NULL) == -1, "unreadable result folder is -1");
}

static void test_cli(struct tally *t)
{
    char a[512], b[512], c[512], d[512], x[512], r[512], n[512];
    path_in(a, sizeof a, "tol_ref.png");
    path_in(b, sizeof b, "tol_big.png");
    path_in(c, sizeof c, "tol_small.png");
    path_in(d, sizeof d, "out/cli");
    path_in(x, sizeof x, "missing.png");
    path_in(r, sizeof r, "ref");
    path_in(n, sizeof n, "res");

    char *same[] = {"figdiff", a, a};
    CHECK(t, run_cli(3, same) == 0, "same file: 0");
    char *small[] = {"figdiff", a, c};
    CHECK(t, run_cli(3, small) == 0, "change under tolerance: 0");
    char *big[] = {"figdiff", a, b, "--diff-dir", d};
    CHECK(t, run_cli(5, big) == 3, "differences: 3");
    CHECK(t, exists("out/cli/tol_ref-diff.png") && exists("out/cli/index.html"),
          "CLI writes NAME-diff.png and index.html");
    char *loose[] = {"figdiff", "--rms=60", a, b};
    CHECK(t, run_cli(4, loose) == 0, "--rms 60: 0");
    char *missing[] = {"figdiff", a, x};
    CHECK(t, run_cli(3, missing) == 1, "missing file: 1");
    char *one[] = {"figdiff", a};
    CHECK(t, run_cli(2, one) == 1, "one argument: 1");
    char *badrms[] = {"figdiff", a, b, "--rms", "x"};
    CHECK(t, run_cli(5, badrms) == 1, "bad --rms: 1");
    char *mixed[] = {"figdiff", a, r};
    CHECK(t, run_cli(3, mixed) == 1, "file and folder: 1");
    char *dirs[] = {"figdiff", r, n};
    CHECK(t, run_cli(3, dirs) == 3, "folders that differ: 3");
    char *dirs_same[] = {"figdiff", r, r};
    CHECK(t, run_cli(3, dirs_same) == 0, "folder against itself: 0");
    char *nodir[] = {"figdiff", x, r};
    CHECK(t, run_cli(3, nodir) == 1, "missing folder: 1");

    char ca[512], cb[512];
    path_in(ca, sizeof ca, "ref.csv");
    path_in(cb, sizeof cb, "cli.csv");
    write_text("cli.csv", "t [s],p1 [bar],state\n0,1.0,open\n0.5,2.01,open\n1,3.0,closed\n");
    char *csv0[] = {"figdiff", ca, cb};
    CHECK(t, run_cli(3, csv0) == 3, "CSV differs: 3");
    char *csv1[] = {"figdiff", ca, cb, "--atol", "p1 [bar]=0.02"};
    CHECK(t, run_cli(5, csv1) == 0, "CSV --atol COLUMN=A: 0");
    char *csv2[] = {"figdiff", ca, cb, "--rtol", "0.01"};
    CHECK(t, run_cli(5, csv2) == 0, "CSV --rtol: 0");
}

int main(void)
{
    struct tally t = {0, 0};
    snprintf(root, sizeof root, "/tmp/figdiff-test-XXXXXX");
    if (!mkdtemp(root)) {
        perror("mkdtemp");
        return 1;
    }
    test_identical(&t);
    test_one_pixel(&t);
    test_tolerance(&t);
    test_alpha(&t);
    test_size_and_errors(&t);
    test_csv(&t);
    test_dirs(&t);
    test_cli(&t);
    if (getenv("FIGDIFF_KEEP"))
        fprintf(stderr, "figdiff test files kept in %s\n", root);
    else
        rm_rf(root);
    return tally_report(&t, "figdiff");
}

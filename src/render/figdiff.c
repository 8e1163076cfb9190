/* figdiff.c — PNG, CSV and folder comparison of figures, diff images, index.html. */
#include "render/figdiff.h"

#include <cairo.h>
#include <ctype.h>
#include <dirent.h>
#include <errno.h>
#include <math.h>
#include <stdarg.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "io/atomic.h"

#define PATH_BUF 4096

void figdiff_options_init(struct figdiff_options *opt)
{
    memset(opt, 0, sizeof *opt);
    opt->rms_tol = 1.0;
    opt->rtol = 0.0;
    opt->atol_for = NULL;
    opt->atol_ctx = NULL;
}

/* 1 when column ends with the unit "[bar]" of entry name. */
static int unit_matches(const char *entry, const char *column)
{
    size_t ne = strlen(entry), nc = strlen(column);
    return entry[0] == '[' && nc >= ne && strcmp(column + nc - ne, entry) == 0;
}

double figdiff_atol_table(const char *column, void *ctx)
{
    const struct figdiff_atol_entry *e = ctx;
    double fallback = 0.0, by_unit = NAN;
    if (!e)
        return 0.0;
    for (; e->column; e++) {
        if (strcmp(e->column, column) == 0)
            return e->atol;
        if (unit_matches(e->column, column))
            by_unit = e->atol;
        if (strcmp(e->column, "*") == 0)
            fallback = e->atol;
    }
    return isnan(by_unit) ? fallback : by_unit;
}

/* ---- small helpers --------------------------------------------------------- */

static int join_path(char *buf, size_t size, const char *dir, const char *name)
{
    size_t n = strlen(dir);
    int r;
    if (n > 0 && dir[n - 1] == '/')
        r = snprintf(buf, size, "%s%s", dir, name);
    else
        r = snprintf(buf, size, "%s/%s", dir, name);
    return (r < 0 || (size_t)r >= size) ? -1 : 0;
}

static int ends_with_ci(const char *s, const char *suffix)
{
    size_t n = strlen(s), m = strlen(suffix);
    if (n <= m)
        return 0;
    for (size_t i = 0; i < m; i++)
        if (tolower((unsigned char)s[n - m + i]) != tolower((unsigned char)suffix[i]))
            return 0;
    return 1;
}

static const char *base_name(const char *path)
{
    const char *s = strrchr(path, '/');
    return s ? s + 1 : path;
}

/* NAME without its extension. */
static void stem_of(char *buf, size_t size, const char *name)
{
    const char *dot = strrchr(name, '.');
    size_t n = dot && dot != name ? (size_t)(dot - name) : strlen(name);
    if (n >= size)
        n = size - 1;
    memcpy(buf, name, n);
    buf[n] = '\0';
}

/* Creates the folder that will hold PATH. */
static int mkdirs_for(const char *path)
{
    char dir[PATH_BUF];
    const char *slash = strrchr(path, '/');
    if (!slash || slash == path)
        return 0;
    size_t n = (size_t)(slash - path);
    if (n >= sizeof dir)
        return -1;
    memcpy(dir, path, n);
    dir[n] = '\0';
    return atomic_mkdirs(dir);
}

static int read_all(const char *path, char **buf, size_t *len)
{
    FILE *f = fopen(path, "rb");
    size_t cap = 1 << 16, n = 0;
    char *b;
    *buf = NULL;
    *len = 0;
    if (!f)
        return -1;
    b = malloc(cap + 1);
    if (!b) {
        fclose(f);
        errno = ENOMEM;
        return -1;
    }
    for (;;) {
        size_t got = fread(b + n, 1, cap - n, f);
        n += got;
        if (n < cap) {
            if (ferror(f)) {
                int e = errno ? errno : EIO;
                free(b);
                fclose(f);
                errno = e;
                return -1;
            }
            break;
        }
        char *nb = realloc(b, 2 * cap + 1);
        if (!nb) {
            free(b);
            fclose(f);
            errno = ENOMEM;
            return -1;
        }
        b = nb;
        cap *= 2;
    }
    fclose(f);
    b[n] = '\0';
    *buf = b;
    *len = n;
    return 0;
}

/* 1 when the two open files have the same bytes, 0 when not, -1 on a read error. */
static int same_bytes(FILE *a, FILE *b)
{
    unsigned char ba[8192], bb[8192];
    for (;;) {
        size_t na = fread(ba, 1, sizeof ba, a);
        size_t nb = fread(bb, 1, sizeof bb, b);
        if (ferror(a) || ferror(b))
            return -1;
        if (na != nb || memcmp(ba, bb, na) != 0)
            return 0;
        if (na == 0)
            return 1;
    }
}

/* Copies SRC to DST atomically: 0, -1 when SRC cannot be read, -2 when DST
 * cannot be written. */
static int copy_file(const char *src, const char *dst)
{
    char *buf;
    size_t len;
    struct atomic_file af;
    if (read_all(src, &buf, &len) != 0)
        return -1;
    if (mkdirs_for(dst) != 0 || atomic_open(&af, dst) != 0) {
        free(buf);
        return -2;
    }
    if (fwrite(buf, 1, len, af.fp) != len) {
        atomic_abort(&af);
        free(buf);
        return -2;
    }
    free(buf);
    return atomic_commit(&af) == 0 ? 0 : -2;
}

/* ---- PNG ------------------------------------------------------------------- */

struct image {
    cairo_surface_t *surface;
    const unsigned char *data;
    int w, h, stride;
    int has_alpha;      /* ARGB32 (otherwise RGB24) */
    int opaque;         /* every alpha is 255 */
};

static void image_release(struct image *im)
{
    if (im->surface)
        cairo_surface_destroy(im->surface);
    memset(im, 0, sizeof *im);
}

/* Decodes PATH into an ARGB32 or RGB24 surface. */
static cairo_status_t image_load(struct image *im, const char *path)
{
    cairo_surface_t *s = cairo_image_surface_create_from_png(path);
    cairo_status_t st = cairo_surface_status(s);
    memset(im, 0, sizeof *im);
    if (st != CAIRO_STATUS_SUCCESS) {
        cairo_surface_destroy(s);
        return st;
    }
    cairo_format_t fmt = cairo_image_surface_get_format(s);
    if (fmt != CAIRO_FORMAT_ARGB32 && fmt != CAIRO_FORMAT_RGB24) {
        /* Newer cairo gives float formats for 16-bit PNGs: bring them to 8 bits. */
        int w = cairo_image_surface_get_width(s), h = cairo_image_surface_get_height(s);
        cairo_surface_t *c = cairo_image_surface_create(CAIRO_FORMAT_ARGB32, w, h);
        cairo_t *cr = cairo_create(c);
        cairo_set_operator(cr, CAIRO_OPERATOR_SOURCE);
        cairo_set_source_surface(cr, s, 0, 0);
        cairo_paint(cr);
        st = cairo_status(cr);
        cairo_destroy(cr);
        cairo_surface_destroy(s);
        if (st == CAIRO_STATUS_SUCCESS)
            st = cairo_surface_status(c);
        if (st != CAIRO_STATUS_SUCCESS) {
            cairo_surface_destroy(c);
            return st;
        }
        s = c;
        fmt = CAIRO_FORMAT_ARGB32;
    }
    cairo_surface_flush(s);
    im->surface = s;
    im->data = cairo_image_surface_get_data(s);
    im->w = cairo_image_surface_get_width(s);
    im->h = cairo_image_surface_get_height(s);
    im->stride = cairo_image_surface_get_stride(s);
    im->has_alpha = fmt == CAIRO_FORMAT_ARGB32;
    im->opaque = 1;
    if (im->has_alpha) {
        for (int y = 0; y < im->h && im->opaque; y++) {
            const unsigned char *row = im->data + (size_t)y * (size_t)im->stride;
            for (int x = 0; x < im->w; x++) {
                uint32_t v;
                memcpy(&v, row + 4 * (size_t)x, 4);
                if ((v >> 24) != 255) {
                    im->opaque = 0;
                    break;
                }
            }
        }
    }
    return CAIRO_STATUS_SUCCESS;
}

/* Pixel (x, y) as un-premultiplied R, G, B, A. */
static void image_pixel(const struct image *im, int x, int y, int px[4])
{
    uint32_t v;
    memcpy(&v, im->data + (size_t)y * (size_t)im->stride + 4 * (size_t)x, 4);
    int a = im->has_alpha ? (int)(v >> 24) : 255;
    int r = (int)((v >> 16) & 255), g = (int)((v >> 8) & 255), b = (int)(v & 255);
    if (a == 0) {
        r = g = b = 0;
    } else if (a < 255) {
        r = (r * 255 + a / 2) / a;
        g = (g * 255 + a / 2) / a;
        b = (b * 255 + a / 2) / a;
        r = r > 255 ? 255 : r;
        g = g > 255 ? 255 : g;
        b = b > 255 ? 255 : b;
    }
    px[0] = r;
    px[1] = g;
    px[2] = b;
    px[3] = a;
}

static int pixel_diff(const struct image *a, const struct image *b, int x, int y, int channels)
{
    int pa[4], pb[4], m = 0;
    image_pixel(a, x, y, pa);
    image_pixel(b, x, y, pb);
    for (int c = 0; c < channels; c++) {
        int d = abs(pa[c] - pb[c]);
        if (d > m)
            m = d;
    }
    return m;
}

static cairo_status_t png_write_cb(void *closure, const unsigned char *data, unsigned int length)
{
    FILE *fp = closure;
    return fwrite(data, 1, length, fp) == length ? CAIRO_STATUS_SUCCESS : CAIRO_STATUS_WRITE_ERROR;
}

/* Writes SURFACE to PATH whole or not at all. */
static int write_png_atomic(cairo_surface_t *surface, const char *path)
{
    struct atomic_file af;
    if (mkdirs_for(path) != 0 || atomic_open(&af, path) != 0)
        return -1;
    if (cairo_surface_write_to_png_stream(surface, png_write_cb, af.fp) != CAIRO_STATUS_SUCCESS) {
        atomic_abort(&af);
        return -1;
    }
    return atomic_commit(&af);
}

/* The reference faded to light grey, changed pixels from magenta (smallest
 * difference) to red (largest), a light pink halo of HALO pixels around them
 * so that a lone changed pixel is still seen. */
#define HALO 4
/* NEAR[i] = 1 where a changed pixel is within HALO (square window): two
 * running-count passes, rows then columns. */
static void halo_mask(const unsigned char *diff, unsigned char *near, unsigned char *tmp, int w,
                      int h)
{
    for (int y = 0; y < h; y++) {
        const unsigned char *row = diff + (size_t)y * w;
        int count = 0;
        for (int x = 0; x < HALO && x < w; x++)
            count += row[x] != 0;
        for (int x = 0; x < w; x++) {
            if (x + HALO < w)
                count += row[x + HALO] != 0;
            if (x - HALO - 1 >= 0)
                count -= row[x - HALO - 1] != 0;
            tmp[(size_t)y * w + x] = count > 0;
        }
    }
    for (int x = 0; x < w; x++) {
        int count = 0;
        for (int y = 0; y < HALO && y < h; y++)
            count += tmp[(size_t)y * w + x];
        for (int y = 0; y < h; y++) {
            if (y + HALO < h)
                count += tmp[(size_t)(y + HALO) * w + x];
            if (y - HALO - 1 >= 0)
                count -= tmp[(size_t)(y - HALO - 1) * w + x];
            near[(size_t)y * w + x] = count > 0;
        }
    }
}

static int write_diff_png(const char *path, const struct image *ref, const struct image *res,
                          int channels, int max_diff)
{
    int w = ref->w, h = ref->h;
    size_t n = (size_t)w * (size_t)h;
    unsigned char *diff = malloc(3 * n + 1);
    if (!diff) {
        errno = ENOMEM;
        return -1;
    }
    unsigned char *nearby = diff + n, *tmp = diff + 2 * n;
    for (int y = 0; y < h; y++)
        for (int x = 0; x < w; x++)
            diff[(size_t)y * w + x] = (unsigned char)pixel_diff(ref, res, x, y, channels);
    halo_mask(diff, nearby, tmp, w, h);
    cairo_surface_t *ds = cairo_image_surface_create(CAIRO_FORMAT_RGB24, w, h);
    if (cairo_surface_status(ds) != CAIRO_STATUS_SUCCESS) {
        cairo_surface_destroy(ds);
        free(diff);
        errno = ENOMEM;
        return -1;
    }
    cairo_surface_flush(ds);
    unsigned char *dd = cairo_image_surface_get_data(ds);
    int stride = cairo_image_surface_get_stride(ds);
    for (int y = 0; y < h; y++) {
        for (int x = 0; x < w; x++) {
            int d = diff[(size_t)y * w + x], near = nearby[(size_t)y * w + x];
            uint32_t r, g, b;
            if (d > 0) {
                double s = max_diff > 0 ? (double)d / max_diff : 1.0;
                r = 255;
                g = 0;
                b = (uint32_t)lround(255.0 * (1.0 - s));
            } else if (near) {
                r = 255;
                g = 190;
                b = 225;
            } else {
                int p[4];
                image_pixel(ref, x, y, p);
                /* over white, then luminance, then most of the way to white */
                double a = p[3] / 255.0;
                double lum = a * (0.299 * p[0] + 0.587 * p[1] + 0.114 * p[2]) + (1 - a) * 255.0;
                r = g = b = (uint32_t)lround(255.0 - (255.0 - lum) * 0.25);
            }
            uint32_t v = 0xff000000u | (r << 16) | (g << 8) | b;
            memcpy(dd + (size_t)y * (size_t)stride + 4 * (size_t)x, &v, 4);
        }
    }
    free(diff);
    cairo_surface_mark_dirty(ds);
    int rc = write_png_atomic(ds, path);
    cairo_surface_destroy(ds);
    return rc;
}

enum figdiff_status figdiff_png(const char *ref_png, const char *new_png, const char *diff_png,
                                const struct figdiff_options *opt,
                                struct figdiff_png_result *res)
{
    struct figdiff_options defaults;
    struct image a, b;
    FILE *fa, *fb;
    cairo_status_t st;

    if (!opt) {
        figdiff_options_init(&defaults);
        opt = &defaults;
    }
    memset(res, 0, sizeof *res);
    res->ref_w = res->ref_h = res->new_w = res->new_h = -1;
    res->status = FIGDIFF_ERROR;

    fa = fopen(ref_png, "rb");
    if (!fa) {
        snprintf(res->message, sizeof res->message, "cannot open reference %s: %s",
                 ref_png, strerror(errno));
        return res->status;
    }
    fb = fopen(new_png, "rb");
    if (!fb) {
        snprintf(res->message, sizeof res->message, "cannot open result %s: %s",
                 new_png, strerror(errno));
        fclose(fa);
        return res->status;
    }
    int same = same_bytes(fa, fb);
    fclose(fa);
    fclose(fb);
    if (same < 0) {
        snprintf(res->message, sizeof res->message, "cannot read %s or %s", ref_png, new_png);
        return res->status;
    }
    res->identical_bytes = same;

    res->status = FIGDIFF_FAIL;
    st = image_load(&a, ref_png);
    if (st != CAIRO_STATUS_SUCCESS) {
        snprintf(res->message, sizeof res->message, "cannot decode reference %s as PNG: %s",
                 ref_png, cairo_status_to_string(st));
        return res->status;
    }
    st = image_load(&b, new_png);
    if (st != CAIRO_STATUS_SUCCESS) {
        snprintf(res->message, sizeof res->message, "cannot decode result %s as PNG: %s",
                 new_png, cairo_status_to_string(st));
        image_release(&a);
        return res->status;
    }
    res->ref_w = a.w;
    res->ref_h = a.h;
    res->new_w = b.w;
    res->new_h = b.h;
    if (a.w != b.w || a.h != b.h) {
        snprintf(res->message, sizeof res->message,
                 "size differs: reference %dx%d, result %dx%d", a.w, a.h, b.w, b.h);
        image_release(&a);
        image_release(&b);
        return res->status;
    }

    int channels = (a.opaque && b.opaque) ? 3 : 4;
    uint64_t sum_sq = 0;
    long changed = 0;
    int max_diff = 0;
    for (int y = 0; y < a.h; y++) {
        for (int x = 0; x < a.w; x++) {
            int pa[4], pb[4], any = 0;
            image_pixel(&a, x, y, pa);
            image_pixel(&b, x, y, pb);
            for (int c = 0; c < channels; c++) {
                int d = abs(pa[c] - pb[c]);
                sum_sq += (uint64_t)(d * d);
                if (d > max_diff)
                    max_diff = d;
                any |= d != 0;
            }
            changed += any;
        }
    }
    res->channels = channels;
    res->npixels = (long)a.w * a.h;
    res->changed = changed;
    res->max_diff = max_diff;
    double nvals = (double)res->npixels * channels;
    res->rms = nvals > 0 ? sqrt((double)sum_sq / nvals) : 0.0;

    if (same || changed == 0 || res->rms <= opt->rms_tol)
        res->status = FIGDIFF_PASS;
    snprintf(res->message, sizeof res->message,
             "size %dx%d, %ld of %ld pixels changed, max channel diff %d, RMS %.4g %s %g",
             a.w, a.h, changed, res->npixels, max_diff, res->rms,
             res->status == FIGDIFF_PASS ? "<=" : ">", opt->rms_tol);

    if (res->status == FIGDIFF_FAIL && diff_png) {
        if (write_diff_png(diff_png, &a, &b, channels, max_diff) == 0) {
            res->diff_written = 1;
        } else {
            res->diff_written = -1;
            size_t n = strlen(res->message);
            snprintf(res->message + n, sizeof res->message - n,
                     "; cannot write diff image %s: %s", diff_png, strerror(errno));
        }
    }
    image_release(&a);
    image_release(&b);
    return res->status;
}

/* ---- CSV ------------------------------------------------------------------- */

struct csv {
    char *buf;
    char **cell;
    size_t ncell, capcell;
    size_t *start;  /* nrow + 1 entries: row r is cell[start[r] .. start[r+1]) */
    size_t *line;   /* first line of row r */
    size_t nrow, caprow;
};

static void csv_free(struct csv *c)
{
    free(c->buf);
    free(c->cell);
    free(c->start);
    free(c->line);
    memset(c, 0, sizeof *c);
}

static int grow(void **p, size_t *cap, size_t need, size_t elem)
{
    if (need <= *cap)
        return 0;
    size_t n = *cap ? *cap : 16;
    while (n < need)
        n *= 2;
    void *q = realloc(*p, n * elem);
    if (!q)
        return -1;
    *p = q;
    *cap = n;
    return 0;
}

static int csv_push_row(struct csv *c, size_t line)
{
    size_t cap = c->caprow;
    void *s = c->start, *l = c->line;
    if (grow(&s, &cap, c->nrow + 2, sizeof(size_t)) != 0)
        return -1;
    c->start = s;
    cap = c->caprow;
    if (grow(&l, &cap, c->nrow + 2, sizeof(size_t)) != 0)
        return -1;
    c->line = l;
    c->caprow = cap;
    c->start[c->nrow] = c->ncell;
    c->line[c->nrow] = line;
    c->nrow++;
    return 0;
}

static int csv_push_cell(struct csv *c, char *s)
{
    void *p = c->cell;
    if (grow(&p, &c->capcell, c->ncell + 1, sizeof(char *)) != 0)
        return -1;
    c->cell = p;
    c->cell[c->ncell++] = s;
    return 0;
}

/* One field at *pp, unquoted in place. *delim is ',' or '\n' (also at the end). */
static int csv_field(char **pp, char *end, char **field, char *delim, size_t *newlines)
{
    char *p = *pp, *w = p, *f = p;
    if (p < end && *p == '"') {
        p++;
        for (;;) {
            if (p >= end)
                return -1;
            if (*p == '"') {
                if (p + 1 < end && p[1] == '"') {
                    *w++ = '"';
                    p += 2;
                    continue;
                }
                p++;
                break;
            }
            if (*p == '\n')
                (*newlines)++;
            *w++ = *p++;
        }
        while (p < end && *p != ',' && *p != '\n') {
            if (*p != '\r')
                *w++ = *p;
            p++;
        }
    } else {
        while (p < end && *p != ',' && *p != '\n')
            p++;
        w = p;
        if (w > f && w[-1] == '\r')
            w--;
    }
    *delim = p < end ? *p : '\n';
    *w = '\0'; /* w <= p, and buf has a byte past end */
    *field = f;
    *pp = p < end ? p + 1 : p;
    return 0;
}

/* Parses c->buf (len bytes, NUL after). Returns 0, -1 out of memory, or the
 * line (> 0) of an unterminated quote. */
static long csv_parse(struct csv *c, size_t len)
{
    char *p = c->buf, *end = c->buf + len;
    size_t line = 1;
    while (p < end) {
        if (*p == '\n') {
            p++;
            line++;
            continue;
        }
        if (*p == '\r' && (p + 1 == end || p[1] == '\n')) {
            p++;
            continue;
        }
        if (csv_push_row(c, line) != 0)
            return -1;
        for (;;) {
            char *f;
            char delim;
            size_t nl = 0;
            if (csv_field(&p, end, &f, &delim, &nl) != 0)
                return (long)line;
            if (csv_push_cell(c, f) != 0)
                return -1;
            line += nl;
            if (delim == '\n') {
                line++;
                break;
            }
        }
    }
    c->start[c->nrow] = c->ncell; /* csv_push_row left room */
    return 0;
}

static size_t csv_width(const struct csv *c, size_t r)
{
    return c->start[r + 1] - c->start[r];
}

static const char *csv_at(const struct csv *c, size_t r, size_t j)
{
    return c->cell[c->start[r] + j];
}

static int parse_number(const char *s, double *v)
{
    char *e;
    while (isspace((unsigned char)*s))
        s++;
    if (!*s)
        return 0;
    *v = strtod(s, &e);
    if (e == s)
        return 0;
    while (isspace((unsigned char)*e))
        e++;
    return *e == '\0';
}

/* Loads PATH into C; on failure fills msg and returns the status. */
static enum figdiff_status csv_load(struct csv *c, const char *path, const char *what,
                                    char *msg, size_t msgsize)
{
    size_t len;
    memset(c, 0, sizeof *c);
    if (read_all(path, &c->buf, &len) != 0) {
        snprintf(msg, msgsize, "cannot read %s %s: %s", what, path, strerror(errno));
        return FIGDIFF_ERROR;
    }
    /* room for the row sentinel even when the file is empty */
    if (csv_push_row(c, 0) != 0) {
        snprintf(msg, msgsize, "out of memory reading %s", path);
        return FIGDIFF_ERROR;
    }
    c->nrow = 0;
    long r = csv_parse(c, len);
    if (r < 0) {
        snprintf(msg, msgsize, "out of memory reading %s", path);
        return FIGDIFF_ERROR;
    }
    if (r > 0) {
        snprintf(msg, msgsize, "cannot parse %s %s: unterminated quote from line %ld",
                 what, path, r);
        return FIGDIFF_FAIL;
    }
    if (c->nrow == 0) {
        snprintf(msg, msgsize, "%s %s has no header line", what, path);
        return FIGDIFF_FAIL;
    }
    return FIGDIFF_PASS;
}

#if defined(__GNUC__)
static void appendf(char *buf, size_t size, const char *fmt, ...)
    __attribute__((format(printf, 3, 4)));
#endif
static void appendf(char *buf, size_t size, const char *fmt, ...)
{
    size_t n = strlen(buf);
    if (n + 1 >= size)
        return;
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(buf + n, size - n, fmt, ap);
    va_end(ap);
}

/* A cell for a message: at most 40 characters. */
static void cell_text(char *buf, size_t size, const char *s)
{
    size_t n = strlen(s);
    if (n > 40)
        snprintf(buf, size, "\"%.37s...\"", s);
    else
        snprintf(buf, size, "\"%s\"", s);
}

void figdiff_csv_result_free(struct figdiff_csv_result *res)
{
    if (res->columns)
        for (size_t j = 0; j < res->ncols; j++)
            free(res->columns[j]);
    free(res->columns);
    free(res->max_diff);
    res->columns = NULL;
    res->max_diff = NULL;
    res->ncols = 0;
}

enum figdiff_status figdiff_csv(const char *ref_csv, const char *new_csv,
                                const struct figdiff_options *opt,
                                struct figdiff_csv_result *res)
{
    struct figdiff_options defaults;
    struct csv a, b;
    double *atol = NULL;
    char first[512] = "";

    if (!opt) {
        figdiff_options_init(&defaults);
        opt = &defaults;
    }
    memset(res, 0, sizeof *res);
    res->first_diff = res->first_tol = NAN;
    memset(&b, 0, sizeof b);

    res->status = csv_load(&a, ref_csv, "reference", res->message, sizeof res->message);
    if (res->status != FIGDIFF_PASS)
        goto done;
    res->status = csv_load(&b, new_csv, "result", res->message, sizeof res->message);
    if (res->status != FIGDIFF_PASS)
        goto done;

    res->ref_rows = a.nrow - 1;
    res->new_rows = b.nrow - 1;
    res->ncols = csv_width(&a, 0);
    res->columns = calloc(res->ncols ? res->ncols : 1, sizeof *res->columns);
    res->max_diff = calloc(res->ncols ? res->ncols : 1, sizeof *res->max_diff);
    atol = calloc(res->ncols ? res->ncols : 1, sizeof *atol);
    if (!res->columns || !res->max_diff || !atol) {
        res->status = FIGDIFF_ERROR;
        snprintf(res->message, sizeof res->message, "out of memory");
        goto done;
    }
    for (size_t j = 0; j < res->ncols; j++) {
        res->columns[j] = strdup(csv_at(&a, 0, j));
        if (!res->columns[j]) {
            res->status = FIGDIFF_ERROR;
            snprintf(res->message, sizeof res->message, "out of memory");
            goto done;
        }
        atol[j] = opt->atol_for ? opt->atol_for(res->columns[j], opt->atol_ctx) : 0.0;
    }

    /* header */
    if (csv_width(&b, 0) != res->ncols) {
        res->status = FIGDIFF_FAIL;
        snprintf(res->message, sizeof res->message,
                 "header differs: %zu columns in the reference, %zu in the result",
                 res->ncols, csv_width(&b, 0));
        goto done;
    }
    for (size_t j = 0; j < res->ncols; j++) {
        if (strcmp(csv_at(&a, 0, j), csv_at(&b, 0, j)) != 0) {
            char ta[64], tb[64];
            cell_text(ta, sizeof ta, csv_at(&a, 0, j));
            cell_text(tb, sizeof tb, csv_at(&b, 0, j));
            res->status = FIGDIFF_FAIL;
            snprintf(res->message, sizeof res->message,
                     "header differs: column %zu is %s in the reference, %s in the result",
                     j + 1, ta, tb);
            goto done;
        }
    }

    /* cells */
    size_t nrows = a.nrow < b.nrow ? a.nrow : b.nrow;
    for (size_t r = 1; r < nrows; r++) {
        size_t wa = csv_width(&a, r), wb = csv_width(&b, r);
        if (wa != res->ncols || wb != res->ncols) {
            res->bad_cells++;
            if (!res->first_row) {
                res->first_row = r;
                res->first_line = a.line[r];
                res->first_col = 0;
                snprintf(first, sizeof first,
                         "row %zu (line %zu) has %zu fields in the reference, %zu in the result, "
                         "the header %zu", r, a.line[r], wa, wb, res->ncols);
            }
        }
        size_t w = wa < wb ? wa : wb;
        if (w > res->ncols)
            w = res->ncols;
        for (size_t j = 0; j < w; j++) {
            const char *sa = csv_at(&a, r, j), *sb = csv_at(&b, r, j);
            double va, vb, d = NAN, tol = NAN;
            int bad;
            if (parse_number(sa, &va) && parse_number(sb, &vb)) {
                if (va == vb || (isnan(va) && isnan(vb)))
                    d = 0.0;
                else
                    d = fabs(va - vb);
                if (isnan(d))
                    d = INFINITY;
                tol = atol[j] + opt->rtol * fabs(va); /* va: the reference */
                bad = !(d <= tol);
                if (d > res->max_diff[j])
                    res->max_diff[j] = d;
            } else {
                bad = strcmp(sa, sb) != 0;
            }
            if (!bad)
                continue;
            res->bad_cells++;
            if (!res->first_row) {
                char ta[64], tb[64];
                res->first_row = r;
                res->first_line = a.line[r];
                res->first_col = j;
                res->first_diff = d;
                res->first_tol = tol;
                cell_text(ta, sizeof ta, sa);
                cell_text(tb, sizeof tb, sb);
                snprintf(first, sizeof first, "row %zu (line %zu), column \"%s\": reference %s, "
                         "result %s", r, a.line[r], res->columns[j], ta, tb);
                if (!isnan(d))
                    appendf(first, sizeof first, ", |diff| %.6g > tolerance %.6g", d, tol);
            }
        }
    }

    res->status = (res->bad_cells || res->ref_rows != res->new_rows) ? FIGDIFF_FAIL
                                                                     : FIGDIFF_PASS;
    res->message[0] = '\0';
    if (res->ref_rows != res->new_rows)
        appendf(res->message, sizeof res->message,
                "%zu data rows in the reference, %zu in the result; ",
                res->ref_rows, res->new_rows);
    if (res->first_row)
        appendf(res->message, sizeof res->message, "%zu cell%s differ%s, first at %s; ",
                res->bad_cells, res->bad_cells == 1 ? "" : "s",
                res->bad_cells == 1 ? "s" : "", first);
    else
        appendf(res->message, sizeof res->message, "%zu rows, %zu columns, ",
                nrows - 1, res->ncols);
    int any = 0;
    for (size_t j = 0; j < res->ncols; j++) {
        if (res->max_diff[j] > 0) {
            appendf(res->message, sizeof res->message, "%s\"%s\" %.3g", any ? ", " : "max |diff|: ",
                    res->columns[j], res->max_diff[j]);
            any = 1;
        }
    }
    if (!any)
        appendf(res->message, sizeof res->message, "numbers equal");
done:
    free(atol);
    csv_free(&a);
    csv_free(&b);
    return res->status;
}

/* ---- folders --------------------------------------------------------------- */

enum kind { KIND_PNG, KIND_CSV, KIND_SVG, KIND_OTHER };
enum what { WHAT_DIFF, WHAT_MISSING, WHAT_ADDED };

struct entry {
    char *name;
    enum kind kind;
    enum what what;
    int has_png, has_csv;
    struct figdiff_png_result png;
    struct figdiff_csv_result csv;
    char line[2048];            /* "FAIL name: ..." */
    char ref_copy[320], new_copy[320], diff_img[320]; /* names in diff_dir, "" if none */
};

struct entries {
    struct entry *e;
    size_t n, cap;
};

static void entries_free(struct entries *es)
{
    for (size_t i = 0; i < es->n; i++) {
        free(es->e[i].name);
        if (es->e[i].has_csv)
            figdiff_csv_result_free(&es->e[i].csv);
    }
    free(es->e);
    memset(es, 0, sizeof *es);
}

static struct entry *entries_add(struct entries *es, const char *name)
{
    void *p = es->e;
    if (grow(&p, &es->cap, es->n + 1, sizeof *es->e) != 0)
        return NULL;
    es->e = p;
    struct entry *e = &es->e[es->n];
    memset(e, 0, sizeof *e);
    e->name = strdup(name);
    if (!e->name)
        return NULL;
    es->n++;
    return e;
}

static enum kind kind_of(const char *name)
{
    if (ends_with_ci(name, ".png"))
        return KIND_PNG;
    if (ends_with_ci(name, ".csv"))
        return KIND_CSV;
    if (ends_with_ci(name, ".svg"))
        return KIND_SVG;
    return KIND_OTHER;
}

static int cmp_names(const void *a, const void *b)
{
    return strcmp(*(char *const *)a, *(char *const *)b);
}

static void names_free(char **names, size_t n)
{
    for (size_t i = 0; i < n; i++)
        free(names[i]);
    free(names);
}

/* Sorted names of the regular *.png, *.csv, *.svg files in DIR. */
static int list_figures(const char *dir, char ***out, size_t *nout)
{
    DIR *d = opendir(dir);
    char **names = NULL;
    size_t n = 0, cap = 0;
    struct dirent *de;
    *out = NULL;
    *nout = 0;
    if (!d)
        return -1;
    for (;;) {
        errno = 0;
        de = readdir(d);
        if (!de)
            break;
        const char *nm = de->d_name;
        char path[PATH_BUF];
        struct stat st;
        if (nm[0] == '.' || kind_of(nm) == KIND_OTHER)
            continue;
        if (join_path(path, sizeof path, dir, nm) != 0 || stat(path, &st) != 0
            || !S_ISREG(st.st_mode))
            continue;
        void *p = names;
        if (grow(&p, &cap, n + 1, sizeof *names) != 0)
            goto oom;
        names = p;
        names[n] = strdup(nm);
        if (!names[n])
            goto oom;
        n++;
    }
    if (errno != 0) {
        int e = errno;
        closedir(d);
        names_free(names, n);
        errno = e;
        return -1;
    }
    closedir(d);
    if (n > 1)
        qsort(names, n, sizeof *names, cmp_names);
    *out = names;
    *nout = n;
    return 0;
oom:
    closedir(d);
    names_free(names, n);
    errno = ENOMEM;
    return -1;
}

/* Compares REF_PATH with NEW_PATH (either may be NULL: missing / added) as
 * NAME. Returns 1 when it fails (E filled, added to ES), 0 when it passes,
 * -1 out of memory. *io_err is set when a diff image could not be written.
 * PASS_MSG (may be NULL) gets the numbers of a pair that passes. */
static int compare_one(struct entries *es, const char *name, const char *ref_path,
                       const char *new_path, const char *diff_dir,
                       const struct figdiff_options *opt, int *io_err,
                       char *pass_msg, size_t pass_size)
{
    struct entry tmp;
    enum kind kind = kind_of(name);
    char stem[256];
    char diff_path[PATH_BUF];
    int failed = 0;

    memset(&tmp, 0, sizeof tmp);
    stem_of(stem, sizeof stem, name);
    tmp.kind = kind;
    if (!new_path) {
        tmp.what = WHAT_MISSING;
        snprintf(tmp.line, sizeof tmp.line,
                 "FAIL %s: missing from the result (only in the reference)", name);
        failed = 1;
    } else if (!ref_path) {
        tmp.what = WHAT_ADDED;
        snprintf(tmp.line, sizeof tmp.line,
                 "FAIL %s: added (only in the result, no reference)", name);
        failed = 1;
    } else if (kind == KIND_PNG) {
        const char *dp = NULL;
        if (diff_dir) {
            char fname[300];
            snprintf(fname, sizeof fname, "%s-diff.png", stem);
            if (join_path(diff_path, sizeof diff_path, diff_dir, fname) == 0)
                dp = diff_path;
        }
        tmp.has_png = 1;
        if (figdiff_png(ref_path, new_path, dp, opt, &tmp.png) != FIGDIFF_PASS) {
            failed = 1;
            snprintf(tmp.line, sizeof tmp.line, "FAIL %s: %s", name, tmp.png.message);
            if (tmp.png.diff_written == 1)
                snprintf(tmp.diff_img, sizeof tmp.diff_img, "%s-diff.png", stem);
            if (tmp.png.diff_written < 0)
                *io_err = 1;
        }
    } else if (kind == KIND_CSV) {
        tmp.has_csv = 1;
        if (figdiff_csv(ref_path, new_path, opt, &tmp.csv) != FIGDIFF_PASS) {
            failed = 1;
            snprintf(tmp.line, sizeof tmp.line, "FAIL %s: %s", name, tmp.csv.message);
        }
    }
    if (!failed) {
        if (pass_msg)
            snprintf(pass_msg, pass_size, "%s", tmp.has_png ? tmp.png.message
                                              : tmp.has_csv ? tmp.csv.message : "present");
        if (tmp.has_csv)
            figdiff_csv_result_free(&tmp.csv);
        return 0;
    }
    struct entry *e = entries_add(es, name);
    if (!e) {
        if (tmp.has_csv)
            figdiff_csv_result_free(&tmp.csv);
        return -1;
    }
    char *nm = e->name;
    *e = tmp;
    e->name = nm;
    if (kind == KIND_PNG && diff_dir) {
        char dst[PATH_BUF], fname[300];
        const char *src[2] = {ref_path, new_path}, *suffix[2] = {"ref", "new"};
        char *copy[2] = {e->ref_copy, e->new_copy};
        for (int k = 0; k < 2; k++) {
            if (!src[k])
                continue;
            snprintf(fname, sizeof fname, "%s-%s.png", stem, suffix[k]);
            int cr = join_path(dst, sizeof dst, diff_dir, fname) == 0 ? copy_file(src[k], dst) : -2;
            if (cr == 0)
                snprintf(copy[k], sizeof e->ref_copy, "%s", fname);
            else if (cr == -2)
                *io_err = 1;  /* a source that cannot be read is already a failure */
        }
    }
    return 1;
}

/* ---- index.html ------------------------------------------------------------ */

static void html_text(FILE *f, const char *s)
{
    for (; *s; s++) {
        switch (*s) {
        case '&': fputs("&amp;", f); break;
        case '<': fputs("&lt;", f); break;
        case '>': fputs("&gt;", f); break;
        case '"': fputs("&quot;", f); break;
        case '\'': fputs("&#39;", f); break;
        default: fputc(*s, f);
        }
    }
}

/* A file name as a relative URL. */
static void html_url(FILE *f, const char *s)
{
    for (; *s; s++) {
        unsigned char c = (unsigned char)*s;
        if (isalnum(c) || c == '.' || c == '-' || c == '_' || c == '~')
            fputc(c, f);
        else
            fprintf(f, "%%%02X", c);
    }
}

static void html_img(FILE *f, const char *file, const char *alt)
{
    fputs("<td>", f);
    if (file[0]) {
        fputs("<a href=\"", f);
        html_url(f, file);
        fputs("\"><img src=\"", f);
        html_url(f, file);
        fputs("\" alt=\"", f);
        html_text(f, alt);
        fputs("\"></a>", f);
    } else {
        fputs("<span class=\"none\">(none)</span>", f);
    }
    fputs("</td>", f);
}

static int write_index(const char *diff_dir, const char *ref_label, const char *new_label,
                       const struct entries *es, size_t ncompared)
{
    char path[PATH_BUF];
    struct atomic_file af;
    if (atomic_mkdirs(diff_dir) != 0 || join_path(path, sizeof path, diff_dir, "index.html") != 0
        || atomic_open(&af, path) != 0)
        return -1;
    FILE *f = af.fp;
    fprintf(f, "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
               "<title>figdiff: %zu failing</title>\n<style>\n"
               "body{font-family:sans-serif;margin:1em 2em;background:#f6f6f6;color:#222}\n"
               "section{border-top:1px solid #bbb;padding:.4em 0 1em}\n"
               "h2{font-size:1.1em;margin:.4em 0}\n"
               ".num{font-family:monospace;white-space:pre-wrap}\n"
               "table.img td,table.img th{vertical-align:top;padding:4px;text-align:left}\n"
               "table.img img{max-width:31vw;border:1px solid #999;background:#fff}\n"
               "table.cols td,table.cols th{padding:1px 8px;font-family:monospace}\n"
               ".none{color:#888}\n</style>\n</head>\n<body>\n",
            es->n);
    fprintf(f, "<h1>figdiff: %zu of %zu files fail</h1>\n<p>reference: <code>", es->n, ncompared);
    html_text(f, ref_label);
    fputs("</code><br>result: <code>", f);
    html_text(f, new_label);
    fputs("</code></p>\n<ul>\n", f);
    for (size_t i = 0; i < es->n; i++) {
        fprintf(f, "<li><a href=\"#f%zu\">", i);
        html_text(f, es->e[i].name);
        fputs("</a></li>\n", f);
    }
    fputs("</ul>\n", f);
    for (size_t i = 0; i < es->n; i++) {
        const struct entry *e = &es->e[i];
        const char *what = e->what == WHAT_MISSING ? " (missing)"
                         : e->what == WHAT_ADDED   ? " (added)"
                                                   : "";
        fprintf(f, "<section id=\"f%zu\">\n<h2>", i);
        html_text(f, e->name);
        fprintf(f, "%s</h2>\n<p class=\"num\">", what);
        html_text(f, e->line);
        fputs("</p>\n", f);
        if (e->kind == KIND_PNG) {
            if (e->has_png && e->png.ref_w >= 0 && e->png.new_w >= 0) {
                fprintf(f, "<p class=\"num\">reference %dx%d, result %dx%d", e->png.ref_w,
                        e->png.ref_h, e->png.new_w, e->png.new_h);
                if (e->png.ref_w == e->png.new_w && e->png.ref_h == e->png.new_h)
                    fprintf(f, "; changed pixels %ld of %ld; max channel diff %d; RMS %.4g",
                            e->png.changed, e->png.npixels, e->png.max_diff, e->png.rms);
                fputs("</p>\n", f);
            }
            fputs("<table class=\"img\">\n<tr><th>reference</th><th>result</th>"
                  "<th>difference</th></tr>\n<tr>", f);
            html_img(f, e->ref_copy, "reference");
            html_img(f, e->new_copy, "result");
            html_img(f, e->diff_img, "difference");
            fputs("</tr>\n</table>\n", f);
        } else if (e->kind == KIND_CSV && e->has_csv && e->csv.max_diff) {
            fputs("<table class=\"cols\">\n<tr><th>column</th><th>max |diff|</th></tr>\n", f);
            for (size_t j = 0; j < e->csv.ncols; j++) {
                fputs("<tr><td>", f);
                html_text(f, e->csv.columns[j]);
                fprintf(f, "</td><td>%.6g</td></tr>\n", e->csv.max_diff[j]);
            }
            fputs("</table>\n", f);
        }
        fputs("</section>\n", f);
    }
    fputs("</body>\n</html>\n", f);
    return atomic_commit(&af);
}

int figdiff_dirs(const char *ref_dir, const char *new_dir, const char *diff_dir,
                 const struct figdiff_options *opt, FILE *out)
{
    struct figdiff_options defaults;
    char **rn = NULL, **nn = NULL;
    size_t nr = 0, nnew = 0, i = 0, j = 0, ncompared = 0;
    struct entries es = {0};
    int io_err = 0, rc;

    if (!opt) {
        figdiff_options_init(&defaults);
        opt = &defaults;
    }
    if (list_figures(ref_dir, &rn, &nr) != 0) {
        fprintf(stderr, "figdiff: cannot read folder %s: %s\n", ref_dir, strerror(errno));
        return -1;
    }
    if (list_figures(new_dir, &nn, &nnew) != 0) {
        fprintf(stderr, "figdiff: cannot read folder %s: %s\n", new_dir, strerror(errno));
        names_free(rn, nr);
        return -1;
    }
    while (i < nr || j < nnew) {
        int c = i >= nr ? 1 : j >= nnew ? -1 : strcmp(rn[i], nn[j]);
        const char *name = c <= 0 ? rn[i] : nn[j];
        char rp[PATH_BUF], np[PATH_BUF];
        const char *rpath = NULL, *npath = NULL;
        if (c <= 0) {
            if (join_path(rp, sizeof rp, ref_dir, name) != 0)
                goto toolong;
            rpath = rp;
        }
        if (c >= 0) {
            if (join_path(np, sizeof np, new_dir, name) != 0)
                goto toolong;
            npath = np;
        }
        ncompared++;
        rc = compare_one(&es, name, rpath, npath, diff_dir, opt, &io_err, NULL, 0);
        if (rc < 0) {
            fprintf(stderr, "figdiff: out of memory\n");
            io_err = 1;
            break;
        }
        if (rc > 0 && out)
            fprintf(out, "%s\n", es.e[es.n - 1].line);
        if (c <= 0)
            i++;
        if (c >= 0)
            j++;
        continue;
toolong:
        fprintf(stderr, "figdiff: path too long for %s\n", name);
        io_err = 1;
        break;
    }
    if (es.n > 0 && diff_dir && !io_err) {
        if (write_index(diff_dir, ref_dir, new_dir, &es, ncompared) != 0) {
            fprintf(stderr, "figdiff: cannot write %s/index.html: %s\n", diff_dir,
                    strerror(errno));
            io_err = 1;
        }
    } else if (io_err && diff_dir) {
        fprintf(stderr, "figdiff: cannot write the difference files in %s\n", diff_dir);
    }
    rc = io_err ? -1 : (int)es.n;
    entries_free(&es);
    names_free(rn, nr);
    names_free(nn, nnew);
    return rc;
}

/* ---- command line ---------------------------------------------------------- */

#define MAX_ATOL 64

static void usage(FILE *f)
{
    fputs("usage: prv figdiff REF NEW [--diff-dir DIR] [--rms TOL] [--rtol R] "
          "[--atol [COLUMN=]A]...\n"
          "  REF and NEW: two PNG files, two CSV files, or two folders of figures\n"
          "  (*.png and *.csv compared, *.svg checked for presence).\n"
          "  --diff-dir DIR  write NAME-diff.png and index.html there when something fails\n"
          "  --rms TOL       PNG passes when RMS <= TOL on the 0-255 scale (default 1)\n"
          "  --rtol R        CSV relative tolerance (default 0)\n"
          "  --atol [COL=]A  CSV absolute tolerance, of column COL or of all (default 0)\n"
          "exit status: 0 all pass, 1 differences or bad usage, 2 I/O error\n",
          f);
}

static int parse_tol(const char *s, double *v)
{
    return parse_number(s, v) && isfinite(*v) && *v >= 0;
}

static const char *option_value(int argc, char **argv, int *i, const char *opt)
{
    size_t n = strlen(opt);
    const char *a = argv[*i];
    if (strncmp(a, opt, n) == 0 && a[n] == '=')
        return a + n + 1;
    if (strcmp(a, opt) == 0 && *i + 1 < argc)
        return argv[++*i];
    return NULL;
}

static int is_option(const char *a, const char *opt)
{
    size_t n = strlen(opt);
    return strncmp(a, opt, n) == 0 && (a[n] == '\0' || a[n] == '=');
}

int figdiff_main(int argc, char **argv)
{
    struct figdiff_options opt;
    struct figdiff_atol_entry atol[MAX_ATOL + 1];
    char atol_names[MAX_ATOL][256];
    int natol = 0, npos = 0, only_pos = 0;
    const char *pos[2] = {NULL, NULL}, *diff_dir = NULL;
    struct stat sr, sn;

    figdiff_options_init(&opt);
    for (int i = 1; i < argc; i++) {
        const char *a = argv[i], *v;
        double x;
        if (!only_pos && (strcmp(a, "-h") == 0 || strcmp(a, "--help") == 0)) {
            usage(stdout);
            return 0;
        } else if (!only_pos && strcmp(a, "--") == 0) {
            only_pos = 1;
        } else if (!only_pos && is_option(a, "--diff-dir")) {
            if (!(v = option_value(argc, argv, &i, "--diff-dir")) || !*v) {
                fprintf(stderr, "figdiff: --diff-dir needs a folder\n");
                return 1;
            }
            diff_dir = v;
        } else if (!only_pos && (is_option(a, "--rms") || is_option(a, "--rtol"))) {
            const char *o = is_option(a, "--rms") ? "--rms" : "--rtol";
            if (!(v = option_value(argc, argv, &i, o)) || !parse_tol(v, &x)) {
                fprintf(stderr, "figdiff: %s needs a number >= 0\n", o);
                return 1;
            }
            if (o[3] == 'm')
                opt.rms_tol = x;
            else
                opt.rtol = x;
        } else if (!only_pos && is_option(a, "--atol")) {
            const char *eq;
            if (!(v = option_value(argc, argv, &i, "--atol"))) {
                fprintf(stderr, "figdiff: --atol needs [COLUMN=]A\n");
                return 1;
            }
            if (natol == MAX_ATOL) {
                fprintf(stderr, "figdiff: at most %d --atol options\n", MAX_ATOL);
                return 1;
            }
            if (parse_tol(v, &x)) {
                snprintf(atol_names[natol], sizeof atol_names[natol], "*");
            } else if ((eq = strrchr(v, '=')) && eq > v && parse_tol(eq + 1, &x)
                       && (size_t)(eq - v) < sizeof atol_names[natol]) {
                memcpy(atol_names[natol], v, (size_t)(eq - v));
                atol_names[natol][eq - v] = '\0';
            } else {
                fprintf(stderr, "figdiff: bad --atol '%s': want A or COLUMN=A, A >= 0\n", v);
                return 1;
            }
            atol[natol].column = atol_names[natol];
            atol[natol].atol = x;
            natol++;
        } else if (!only_pos && a[0] == '-' && a[1] != '\0') {
            fprintf(stderr, "figdiff: unknown option '%s'\n", a);
            usage(stderr);
            return 1;
        } else if (npos < 2) {
            pos[npos++] = a;
        } else {
            fprintf(stderr, "figdiff: too many arguments ('%s')\n", a);
            usage(stderr);
            return 1;
        }
    }
    if (npos != 2) {
        usage(stderr);
        return 1;
    }
    atol[natol].column = NULL;
    atol[natol].atol = 0;
    if (natol) {
        opt.atol_for = figdiff_atol_table;
        opt.atol_ctx = atol;
    }

    if (stat(pos[0], &sr) != 0) {
        fprintf(stderr, "figdiff: cannot access reference %s: %s\n", pos[0], strerror(errno));
        return 2;
    }
    if (stat(pos[1], &sn) != 0) {
        fprintf(stderr, "figdiff: cannot access result %s: %s\n", pos[1], strerror(errno));
        return 2;
    }

    if (S_ISDIR(sr.st_mode) && S_ISDIR(sn.st_mode)) {
        int n = figdiff_dirs(pos[0], pos[1], diff_dir, &opt, stdout);
        if (n < 0)
            return 2;
        if (n == 0) {
            printf("figdiff: %s matches %s\n", pos[1], pos[0]);
            return 0;
        }
        printf("figdiff: %d file%s differ%s", n, n == 1 ? "" : "s", n == 1 ? "s" : "");
        if (diff_dir)
            printf("; see %s/index.html\n", diff_dir);
        else
            printf(" (--diff-dir DIR writes difference images and an index.html)\n");
        return 1;
    }

    enum kind kr = kind_of(pos[0]), kn = kind_of(pos[1]);
    if (!S_ISREG(sr.st_mode) || !S_ISREG(sn.st_mode) || kr != kn
        || (kr != KIND_PNG && kr != KIND_CSV)) {
        fprintf(stderr, "figdiff: REF and NEW must be two PNG files, two CSV files or "
                        "two folders\n");
        usage(stderr);
        return 1;
    }

    /* two files: a one-entry comparison, same report as a folder's */
    struct entries es = {0};
    int io_err = 0, status = 0;
    const char *name = base_name(pos[0]);
    char pass_msg[1024];
    int rc = compare_one(&es, name, pos[0], pos[1], diff_dir, &opt, &io_err, pass_msg,
                         sizeof pass_msg);
    if (rc < 0) {
        fprintf(stderr, "figdiff: out of memory\n");
        return 2;
    }
    if (rc == 0) {
        printf("figdiff: %s matches (%s)\n", name, pass_msg);
        return 0;
    }
    const struct entry *e = &es.e[0];
    printf("%s\n", e->line);
    status = 1;
    if ((e->has_png && e->png.status == FIGDIFF_ERROR)
        || (e->has_csv && e->csv.status == FIGDIFF_ERROR))
        status = 2;
    if (diff_dir && !io_err && write_index(diff_dir, pos[0], pos[1], &es, 1) != 0) {
        fprintf(stderr, "figdiff: cannot write %s/index.html: %s\n", diff_dir, strerror(errno));
        io_err = 1;
    }
    if (io_err) {
        fprintf(stderr, "figdiff: cannot write the difference files in %s\n", diff_dir);
        status = 2;
    } else if (diff_dir) {
        printf("figdiff: see %s/index.html\n", diff_dir);
    }
    entries_free(&es);
    return status;
}

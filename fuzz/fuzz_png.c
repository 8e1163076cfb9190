/* fuzz_png.c — figdiff's PNG comparison (figdiff/figdiff.h).
 *
 * The input is a PNG. Its chunks' CRCs are set right first (a mutation
 * would otherwise stop at libpng's first check and never reach figdiff's
 * code), then it is written as TMP/out/fuzz.png and compared: with itself;
 * with a committed figure, figures/static-100bar-pq.png (a different size,
 * or the pixels and a difference image when the input is a figure of that
 * size); and, when it decodes and is small (at most 256 × 256 pixels), with
 * a copy that has a translucent square painted over it, so that pixels,
 * alpha and the difference image are compared for every kind of PNG. */
#include <cairo.h>
#include <stdlib.h>
#include <string.h>

#include "figdiff/figdiff.h"
#include "fuzz.h"

#define SMALL_PIXELS (256 * 256)

/* CRC-32 of PNG (ISO 3309), bit by bit: inputs are small. */
static uint32_t crc32_png(const uint8_t *p, size_t n)
{
    uint32_t c = 0xffffffffu;
    for (size_t i = 0; i < n; i++) {
        c ^= p[i];
        for (int k = 0; k < 8; k++)
            c = (c >> 1) ^ (0xedb88320u & (0u - (c & 1u)));
    }
    return c ^ 0xffffffffu;
}

static uint32_t be32(const uint8_t *p)
{
    return (uint32_t)p[0] << 24 | (uint32_t)p[1] << 16 | (uint32_t)p[2] << 8 | p[3];
}

/* Every whole chunk after the 8-byte signature gets its CRC (type and data). */
static void fix_crcs(uint8_t *png, size_t size)
{
    for (size_t at = 8; at + 12 <= size;) {
        uint32_t len = be32(png + at);
        if (len > size - at - 12)
            break;
        uint32_t crc = crc32_png(png + at + 4, (size_t)len + 4);
        uint8_t *out = png + at + 8 + len;
        for (int k = 0; k < 4; k++)
            out[k] = (uint8_t)(crc >> (24 - 8 * k));
        at += (size_t)len + 12;
    }
}

/* PATH painted over, into OUT; 0, or -1 when PATH is not a small PNG. */
static int changed_copy(const char *path, const char *out)
{
    cairo_surface_t *s = cairo_image_surface_create_from_png(path);
    int w = cairo_image_surface_get_width(s), h = cairo_image_surface_get_height(s);
    int rc = -1;
    if (cairo_surface_status(s) == CAIRO_STATUS_SUCCESS && (long)w * h <= SMALL_PIXELS) {
        cairo_t *cr = cairo_create(s);
        cairo_set_operator(cr, CAIRO_OPERATOR_SOURCE);
        cairo_set_source_rgba(cr, 0.9, 0.1, 0.3, 0.5);
        cairo_rectangle(cr, w / 4, h / 4, (w + 1) / 2, (h + 1) / 2);
        cairo_fill(cr);
        cairo_destroy(cr);
        rc = cairo_surface_write_to_png(s, out) == CAIRO_STATUS_SUCCESS ? 0 : -1;
    }
    cairo_surface_destroy(s);
    return rc;
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    char in[FUZZ_PATH_MAX], copy[FUZZ_PATH_MAX], diff[FUZZ_PATH_MAX], ref[FUZZ_PATH_MAX];
    fuzz_tmp_path(in, "out/fuzz.png");
    fuzz_tmp_path(copy, "out/fuzz-changed.png");
    fuzz_tmp_path(diff, "out/diff/fuzz-diff.png");
    fuzz_root_path(ref, "figures/static-100bar-pq.png");
    fuzz_write_changed(in, data, size, fix_crcs);
    struct figdiff_options opt;
    struct figdiff_png_result res;
    figdiff_options_init(&opt);
    figdiff_png(in, in, NULL, &opt, &res);
    figdiff_png(ref, in, NULL, &opt, &res);
    if (changed_copy(in, copy) == 0) {
        opt.rms_tol = 0;
        figdiff_png(in, copy, diff, &opt, &res);
    }
    return 0;
}

/* test_ini.c — io/ini_doc.h, the INI reader every file kind uses: lines of
 * any length (Debian's inih splits lines at 200 bytes), comments that stay
 * comments, continuation after a trailing ',' or ';', indentation that means
 * nothing, duplicates, the line of every entry and of every part of a value,
 * and files that are not text or not regular files. */
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "harness.h"
#include "io/ini_doc.h"
#include "io/textfile.h"

struct fixture {
    char dir[64];
    char path[128];
};

static void write_bytes(const char *path, const char *text, size_t n)
{
    FILE *fp = fopen(path, "wb");
    if (fp) {
        fwrite(text, 1, n, fp);
        fclose(fp);
    }
}

/* Reads TEXT as a file; returns ini_doc_read's code. */
static int read_text(struct fixture *fx, const char *text, struct ini_doc *doc, char *err,
                     size_t errlen)
{
    write_bytes(fx->path, text, strlen(text));
    return ini_doc_read(doc, fx->path, err, errlen);
}

static const struct ini_entry *entry(const struct ini_doc *doc, const char *section,
                                     const char *key)
{
    return ini_doc_find(doc, section, key);
}

/* A string of n copies of c. */
static char *repeat(char c, size_t n)
{
    char *s = malloc(n + 1);
    if (s) {
        memset(s, c, n);
        s[n] = '\0';
    }
    return s;
}

static void test_long_lines(struct tally *t, struct fixture *fx)
{
    char *zeros = repeat('0', 300), *words = repeat('x', 250);
    size_t size = 2000;
    char *text = malloc(size), err[1024];
    if (!zeros || !words || !text)
        return;
    /* A long comment whose tail reads like a key; a long valid value; the
     * key after them on its own line number. */
    snprintf(text, size, "[spool]\n; %s h = 0.09 mm\nh = 0.05%s1 mm\nd_s = 4 mm\n", words, zeros);
    struct ini_doc doc;
    CHECK(t, read_text(fx, text, &doc, err, sizeof err) == 0, "long lines: %s", err);
    CHECK(t, doc.n == 2, "two entries, not a key from the comment's tail: %zu", doc.n);
    const struct ini_entry *h = entry(&doc, "spool", "h");
    CHECK(t, h && h->line == 3 && strlen(h->value) == strlen("0.05") + 300 + strlen("1 mm"),
          "the long value whole, on line 3: %s", h ? h->value : "none");
    const struct ini_entry *ds = entry(&doc, "spool", "d_s");
    CHECK(t, ds && ds->line == 4 && !strcmp(ds->value, "4 mm"), "d_s on line 4");
    ini_doc_free(&doc);

    /* Long keys and section names travel by reference too. */
    snprintf(text, size, "[%s]\n%s = 1\n", words, words);
    CHECK(t, read_text(fx, text, &doc, err, sizeof err) == 0, "long names: %s", err);
    CHECK(t, doc.n == 1 && !strcmp(doc.entries[0].section, words) &&
                 !strcmp(doc.entries[0].key, words) && !strcmp(doc.entries[0].value, "1"),
          "a 250-character section and key");
    ini_doc_free(&doc);
    free(zeros);
    free(words);
    free(text);
}

static void test_comments(struct tally *t, struct fixture *fx)
{
    char err[1024];
    struct ini_doc doc;
    const char *text = "; top\n# also a comment\n[case]\n"
                       "  ; an indented comment is a comment\n"
                       "title = Run #3 ; a note\n"
                       "table = 0 ms 0 L/min;10 ms 5 L/min\n"
                       "empty = ;nothing\n";
    CHECK(t, read_text(fx, text, &doc, err, sizeof err) == 0, "comments: %s", err);
    const struct ini_entry *title = entry(&doc, "case", "title");
    CHECK(t, title && !strcmp(title->value, "Run #3") && title->line == 5,
          "'#' inside a value stays, ' ;' starts a comment: '%s'", title ? title->value : "");
    const struct ini_entry *table = entry(&doc, "case", "table");
    CHECK(t, table && !strcmp(table->value, "0 ms 0 L/min;10 ms 5 L/min"),
          "a ';' right after a character is the value's");
    const struct ini_entry *empty = entry(&doc, "case", "empty");
    CHECK(t, empty && !strcmp(empty->value, ""), "a value that is only a comment is empty");
    CHECK(t, doc.n == 3, "three entries: %zu", doc.n);
    ini_doc_free(&doc);

    /* A UTF-8 byte order mark and CR LF line ends. */
    const char bom[] = "\xEF\xBB\xBF[a]\r\nk = v\r\n";
    write_bytes(fx->path, bom, sizeof bom - 1);
    CHECK(t, ini_doc_read(&doc, fx->path, err, sizeof err) == 0, "BOM: %s", err);
    CHECK(t, doc.n == 1 && !strcmp(doc.entries[0].section, "a") &&
                 !strcmp(doc.entries[0].value, "v"), "BOM and CR LF dropped");
    ini_doc_free(&doc);

    /* The mark is dropped by the line reader every input file shares, and
     * on the first line only: elsewhere it is text. */
    const char marks[] = "\xEF\xBB\xBFone\n\xEF\xBB\xBFtwo\n";
    write_bytes(fx->path, marks, sizeof marks - 1);
    struct textfile tf;
    char *line = NULL;
    CHECK(t, textfile_open(&tf, fx->path, err, sizeof err) == 0, "%s", err);
    CHECK(t, textfile_next(&tf, &line, err, sizeof err) == 1 && !strcmp(line, "one"),
          "line 1 without its BOM: '%s'", line ? line : "");
    CHECK(t, textfile_next(&tf, &line, err, sizeof err) == 1 && !strcmp(line, "\xEF\xBB\xBFtwo"),
          "line 2 keeps the bytes: '%s'", line ? line : "");
    textfile_close(&tf);
}

static void test_continuation(struct tally *t, struct fixture *fx)
{
    char err[1024];
    struct ini_doc doc;
    const char *text = "[spool]\n"
                       "h = 0.04 mm,      ; first\n"
                       "\n"
                       "    ; between the values\n"
                       "    0.05 mm,\n"
                       "0.06 mm\n"
                       "  d_s = 4 mm\n";
    CHECK(t, read_text(fx, text, &doc, err, sizeof err) == 0, "continuation: %s", err);
    const struct ini_entry *h = entry(&doc, "spool", "h");
    CHECK(t, h && !strcmp(h->value, "0.04 mm, 0.05 mm, 0.06 mm") && h->line == 2,
          "joined with one blank: '%s'", h ? h->value : "");
    if (h) {
        CHECK(t, ini_entry_line(h, 0) == 2, "the first value on line 2");
        CHECK(t, ini_entry_line(h, (size_t)(strstr(h->value, "0.05") - h->value)) == 5,
              "the second on line 5");
        CHECK(t, ini_entry_line(h, (size_t)(strstr(h->value, "0.06") - h->value)) == 6,
              "the third on line 6");
    }
    const struct ini_entry *ds = entry(&doc, "spool", "d_s");
    CHECK(t, ds && ds->line == 7 && !strcmp(ds->value, "4 mm"),
          "an indented key is a key, on its own line");
    if (h)
        ini_entry_fail(&doc, h, (size_t)(strstr(h->value, "0.06") - h->value), err, sizeof err,
                       "bad %d", 3);
    CHECK(t, strstr(err, "test.ini:6: [spool] h: bad 3") != NULL, "fail names line 6: %s", err);
    ini_doc_free(&doc);
}

struct bad_text {
    const char *what;
    const char *text;
    const char *expect[3]; /* substrings of the message */
};

static const struct bad_text bad_texts[] = {
    /* A continuation with nothing to continue into. */
    {"into a section", "[a]\nk = 1,\n[b]\n",
     {"test.ini:3: [a] k: line 2 ends with ','", "starts a section"}},
    {"into a key", "[a]\nk = 1;\nj = 2\n", {"test.ini:3: [a] k:", "starts a key"}},
    {"to the end", "[a]\nk = 1,\n; only a comment\n", {"test.ini:2: [a] k:", "the file ends"}},
    /* Lines that are not INI. */
    {"an indented line is no continuation", "[a]\nk = 1\n  2\n",
     {"test.ini:3: syntax error", "an indented line does not continue"}},
    {"unclosed section", "[a\n", {"test.ini:1: syntax error"}},
    {"text after ']'", "[a] k = 1\n", {"test.ini:1: 'k = 1' after '[a]'"}},
    {"no key", "[a]\n = 1\n", {"test.ini:2: a key is missing"}},
    {"duplicate across sections", "[a]\nk = 1\n[b]\nk = 2\n[a]\n\nk = 3\n",
     {"test.ini:7: [a] k: duplicate key (first set on line 2)"}},
    {"control", "[a]\nk = \x1b[1m\n", {"test.ini:2: control character 0x1b"}},
};

static void test_errors(struct tally *t, struct fixture *fx)
{
    char err[1024];
    struct ini_doc doc;
    for (size_t i = 0; i < sizeof bad_texts / sizeof bad_texts[0]; i++) {
        const struct bad_text *bt = &bad_texts[i];
        int refused = read_text(fx, bt->text, &doc, err, sizeof err) == -1;
        for (int k = 0; refused && k < 3 && bt->expect[k]; k++)
            refused = strstr(err, bt->expect[k]) != NULL;
        CHECK(t, refused, "%s: %s", bt->what, err);
        ini_doc_free(&doc);
    }
    /* A syntax error that is not the indented line's. */
    CHECK(t, read_text(fx, "[a]\nk = 1\nno equals here\n", &doc, err, sizeof err) == -1 &&
                 strstr(err, "test.ini:3: syntax error") && !strstr(err, "indented"),
          "syntax error: %s", err);
    ini_doc_free(&doc);
    /* Written with its length: the NUL would end a string. */
    const char nul[] = "[a]\nk = 1\0 2\n";
    write_bytes(fx->path, nul, sizeof nul - 1);
    CHECK(t, ini_doc_read(&doc, fx->path, err, sizeof err) == -1 &&
                 strstr(err, "test.ini:2: a NUL byte"), "NUL: %s", err);
    ini_doc_free(&doc);
}

/* A folder, a device and a missing file are not read as empty files. */
static void test_not_files(struct tally *t, struct fixture *fx)
{
    char err[1024];
    struct ini_doc doc;
    CHECK(t, ini_doc_read(&doc, fx->dir, err, sizeof err) == INI_DOC_CANNOT_OPEN &&
                 strstr(err, "not a regular file (a directory)"), "folder: %s", err);
    ini_doc_free(&doc);
    CHECK(t, ini_doc_read(&doc, "/dev/null", err, sizeof err) == INI_DOC_CANNOT_OPEN &&
                 strstr(err, "/dev/null: not a regular file (a character device)"),
          "device: %s", err);
    ini_doc_free(&doc);
    char fifo[160];
    snprintf(fifo, sizeof fifo, "%s/fifo", fx->dir);
    if (mkfifo(fifo, 0600) == 0) {
        CHECK(t, ini_doc_read(&doc, fifo, err, sizeof err) == INI_DOC_CANNOT_OPEN &&
                     strstr(err, "(a FIFO)"), "FIFO, without waiting for a writer: %s", err);
        ini_doc_free(&doc);
        remove(fifo);
    }
    CHECK(t, ini_doc_read(&doc, "no/such.ini", err, sizeof err) == INI_DOC_CANNOT_OPEN &&
                 strstr(err, "no/such.ini: cannot open: No such file"), "missing: %s", err);
    ini_doc_free(&doc);
}

/* 10 000 entries and a 100 000-character value: no limit of ours. */
static void test_size(struct tally *t, struct fixture *fx)
{
    size_t size = 400000;
    char *text = malloc(size), err[256];
    if (!text)
        return;
    size_t used = (size_t)snprintf(text, size, "[a]\nlong = ");
    for (int i = 0; i < 10000; i++)
        used += (size_t)snprintf(text + used, size - used, "%d mm%s", i, i < 9999 ? ", " : "\n");
    for (int i = 0; i < 10000; i++)
        used += (size_t)snprintf(text + used, size - used, "k%d = %d\n", i, i);
    struct ini_doc doc;
    CHECK(t, read_text(fx, text, &doc, err, sizeof err) == 0, "large: %s", err);
    CHECK(t, doc.n == 10001, "every entry: %zu", doc.n);
    const struct ini_entry *k = entry(&doc, "a", "k9999");
    CHECK(t, k && k->line == 10002 && !strcmp(k->value, "9999"), "the last on line 10002");
    ini_doc_free(&doc);
    free(text);
}

int main(void)
{
    struct tally t = {0};
    struct fixture fx;
    snprintf(fx.dir, sizeof fx.dir, "/tmp/prv-test-ini-XXXXXX");
    if (!mkdtemp(fx.dir))
        return 1;
    snprintf(fx.path, sizeof fx.path, "%s/test.ini", fx.dir);
    test_long_lines(&t, &fx);
    test_comments(&t, &fx);
    test_continuation(&t, &fx);
    test_errors(&t, &fx);
    test_not_files(&t, &fx);
    test_size(&t, &fx);
    remove(fx.path);
    remove(fx.dir);
    return tally_report(&t, "ini");
}

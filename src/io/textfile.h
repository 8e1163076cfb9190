/* textfile.h — an input text file read line by line, lines of any length.
 *
 * Every file prvsim reads as input (case, valve, calibration files, flow
 * tables) is opened here. Only a regular file is opened: a directory, a
 * device, a FIFO or a socket is an error naming the path and what it is, so
 * that `valve = valves` (a directory) cannot read as an empty file. Lines
 * are read whole with getline(), without their line end ("\n" or "\r\n"),
 * and the first without a UTF-8 byte order mark.
 * A line holding a NUL byte or a control character other than tab is an
 * error naming the file and the line: such a file is not text.
 *
 *   struct textfile tf;
 *   if (textfile_open(&tf, path, err, errlen) != 0)
 *       return -1;
 *   char *line;
 *   int rc;
 *   while ((rc = textfile_next(&tf, &line, err, errlen)) > 0)
 *       ... tf.line is its number, from 1 ...
 *   textfile_close(&tf);
 *   return rc; (0 at the end of the file, -1 on an error) */
#ifndef PRV_TEXTFILE_H
#define PRV_TEXTFILE_H

#include <stddef.h>
#include <stdio.h>

struct textfile {
    const char *path; /* as given; the caller keeps it alive */
    FILE *fp;
    char *buf;        /* the line last read */
    size_t cap;
    int line;         /* its number, from 1 */
};

/* Opens PATH for reading. Returns 0, or -1 with "PATH: cannot open: REASON"
 * or "PATH: not a regular file (a directory)" in err. */
int textfile_open(struct textfile *tf, const char *path, char *err, size_t errlen);

/* Reads the next line into *line (valid until the next call). Returns 1,
 * 0 at the end of the file, or -1 with "PATH:LINE: ..." or "PATH: read
 * error: REASON" in err. */
int textfile_next(struct textfile *tf, char **line, char *err, size_t errlen);

void textfile_close(struct textfile *tf);

#endif

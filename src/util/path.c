/* path.c — file names relative to the file that gives them. */
#include "util/path.h"

#include <stdio.h>
#include <string.h>

int path_beside(const char *from, const char *name, char *out, size_t outlen)
{
    const char *slash = strrchr(from, '/');
    int dir = slash && name[0] != '/' ? (int)(slash - from + 1) : 0;
    int n = snprintf(out, outlen, "%.*s%s", dir, from, name);
    return n >= 0 && (size_t)n < outlen ? 0 : -1;
}

void path_stem(const char *path, char *out, size_t outlen)
{
    const char *slash = strrchr(path, '/');
    const char *base = slash ? slash + 1 : path;
    size_t n = strlen(base);
    if (n > 4 && strcmp(base + n - 4, ".ini") == 0)
        n -= 4;
    snprintf(out, outlen, "%.*s", (int)n, base);
}

/* git.h — a question to git about the work tree that holds a folder: what
 * the report's provenance and a datasheet's stamp say of the commit.
 *
 * git runs as `git -C DIR ARGS...` through posix_spawnp, without a shell (a
 * folder's name needs no quoting), with its standard error discarded. */
#ifndef PRV_GIT_H
#define PRV_GIT_H

#include <stddef.h>

/* Runs git with args (NULL-terminated, without "git", at most 12) in dir.
 * The first line of its output goes to out without its line break (""
 * when none; cut to outlen); returns the number of lines, or -1 when git
 * could not run or failed. */
int git_lines(const char *dir, const char *const *args, char *out, size_t outlen);

#endif

/* git.c — git run without a shell (git.h). */
#include "util/git.h"

#include <fcntl.h>
#include <spawn.h>
#include <stdio.h>
#include <string.h>
#include <sys/wait.h>
#include <unistd.h>

extern char **environ;

int git_lines(const char *dir, const char *const *args, char *out, size_t outlen)
{
    const char *argv[16] = {"git", "-C", dir};
    int argc = 3;
    for (int i = 0; args[i] && argc < 15; i++)
        argv[argc++] = args[i];
    argv[argc] = NULL;
    out[0] = '\0';
    int fds[2];
    if (pipe(fds) != 0)
        return -1;
    posix_spawn_file_actions_t fa;
    posix_spawn_file_actions_init(&fa);
    posix_spawn_file_actions_adddup2(&fa, fds[1], STDOUT_FILENO);
    posix_spawn_file_actions_addclose(&fa, fds[0]);
    posix_spawn_file_actions_addopen(&fa, STDERR_FILENO, "/dev/null", O_WRONLY, 0);
    pid_t pid;
    int rc = posix_spawnp(&pid, "git", &fa, NULL, (char *const *)argv, environ);
    posix_spawn_file_actions_destroy(&fa);
    close(fds[1]);
    FILE *fp = fdopen(fds[0], "r");
    if (!fp)
        close(fds[0]);
    int n = 0;
    char line[512];
    while (fp && fgets(line, sizeof line, fp))
        if (n++ == 0)
            snprintf(out, outlen, "%.*s", (int)strcspn(line, "\r\n"), line);
    if (fp)
        fclose(fp);
    int status = 0;
    if (rc != 0 || waitpid(pid, &status, 0) < 0 || !WIFEXITED(status) ||
        WEXITSTATUS(status) != 0)
        return -1;
    return n;
}

#include "tso_spawn.h"

#include <errno.h>
#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

extern char **environ;

pid_t tso_spawn(char *const argv[], int in_fd, int out_fd, int err_fd, char *err, size_t cap)
{
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  const int fds[3] = { in_fd, out_fd, err_fd };
  for (int i = 0; i < 3; i++) {
    if (fds[i] >= 0)
      posix_spawn_file_actions_adddup2(&fa, fds[i], i);
    else
      posix_spawn_file_actions_addopen(&fa, i, "/dev/null", i == 0 ? O_RDONLY : O_WRONLY, 0);
  }
  posix_spawn_file_actions_addclosefrom_np(&fa, 3); /* nothing else leaks into the child */
  posix_spawnattr_t at;
  posix_spawnattr_init(&at);
  sigset_t none, all;
  sigemptyset(&none);
  sigfillset(&all);
  posix_spawnattr_setsigmask(&at, &none);
  posix_spawnattr_setsigdefault(&at, &all);
  posix_spawnattr_setflags(&at, POSIX_SPAWN_SETSIGMASK | POSIX_SPAWN_SETSIGDEF);
  pid_t pid = -1;
  const int rc = posix_spawn(&pid, argv[0], &fa, &at, argv, environ);
  posix_spawn_file_actions_destroy(&fa);
  posix_spawnattr_destroy(&at);
  if (rc != 0) {
    snprintf(err, cap, "cannot start %s: %s", argv[0], strerror(rc));
    return -1;
  }
  return pid;
}

/* An executable regular file (access(X_OK) alone passes a directory, as root even without x bits). */
static int executable_file(const char *path)
{
  struct stat st;
  if (stat(path, &st) != 0)
    return 0;
  if (!S_ISREG(st.st_mode)) {
    errno = S_ISDIR(st.st_mode) ? EISDIR : EACCES;
    return 0;
  }
  return access(path, X_OK) == 0 && (st.st_mode & 0111);
}

int tso_spawn_find(const char *name, const char *env, char *out, size_t cap)
{
  const char *e = env ? getenv(env) : NULL;
  if (e && e[0]) {
    snprintf(out, cap, "%s", e);
    if (executable_file(out))
      return 0;
    if (errno == 0)
      errno = EACCES;
    return -1;
  }
  const char *path = getenv("PATH");
  if (!path || !path[0])
    path = "/usr/bin:/bin";
  for (const char *p = path; *p;) {
    const char *colon = strchr(p, ':');
    const size_t n = colon ? (size_t)(colon - p) : strlen(p);
    if (n > 0 && (size_t)snprintf(out, cap, "%.*s/%s", (int)n, p, name) < cap && executable_file(out))
      return 0;
    p += n + (colon ? 1 : 0);
  }
  return -1;
}

int tso_spawn_wait(pid_t pid)
{
  int status = 0;
  while (waitpid(pid, &status, 0) < 0 && errno == EINTR)
    ;
  return status;
}

#include "tso_file.h"

#include <errno.h>
#include <fcntl.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

int tso_file_open(tso_file *o, const char *path, char *err, size_t cap)
{
  memset(o, 0, sizeof *o);
  if (strcmp(path, "-") == 0) {
    o->f = stdout;
    o->is_stdout = 1;
    return 0;
  }
  if (strlen(path) + 16 >= sizeof o->path) {
    snprintf(err, cap, "%s: path too long", path);
    return -1;
  }
  strcpy(o->path, path);
  const char *slash = strrchr(path, '/');
  size_t dir = slash ? (size_t)(slash - path) + 1 : 0;
  snprintf(o->tmp, sizeof o->tmp, "%.*s.%s.tmp.XXXXXX", (int)dir, path, path + dir);
  int fd = mkostemp(o->tmp, O_CLOEXEC); /* never inherited by a child process (ffmpeg) */
  if (fd < 0) {
    snprintf(err, cap, "%s: cannot create: %s", path, strerror(errno));
    o->tmp[0] = '\0';
    return -1;
  }
  mode_t mask = umask(0);
  umask(mask);
  if (fchmod(fd, 0666 & ~mask) != 0 || !(o->f = fdopen(fd, "wb"))) {
    snprintf(err, cap, "%s: cannot open: %s", path, strerror(errno));
    close(fd);
    unlink(o->tmp);
    o->tmp[0] = '\0';
    return -1;
  }
  return 0;
}

int tso_file_commit(tso_file *o, char *err, size_t cap)
{
  if (o->is_stdout) {
    if (fflush(stdout) != 0 || ferror(stdout)) {
      snprintf(err, cap, "standard output: write failed: %s", strerror(errno));
      return -1;
    }
    return 0;
  }
  const char *step = "write";
  int ok = fflush(o->f) == 0 && !ferror(o->f);
  if (ok && fsync(fileno(o->f)) != 0 && errno != EINVAL) {
    step = "sync";
    ok = 0;
  }
  int saved = errno;
  if (fclose(o->f) != 0 && ok) {
    saved = errno;
    ok = 0;
  }
  o->f = NULL;
  if (ok && rename(o->tmp, o->path) != 0) {
    saved = errno;
    step = "rename";
    ok = 0;
  }
  if (!ok) {
    snprintf(err, cap, "%s: %s failed: %s", o->path, step, strerror(saved));
    unlink(o->tmp);
  }
  o->tmp[0] = '\0';
  return ok ? 0 : -1;
}

void tso_file_abort(tso_file *o)
{
  if (o->is_stdout || !o->tmp[0])
    return;
  if (o->f)
    fclose(o->f);
  o->f = NULL;
  unlink(o->tmp);
  o->tmp[0] = '\0';
}

#include "tso_file.h"

#include <errno.h>
#include <fcntl.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <time.h>
#include <unistd.h>

const char *tso_file_name(const tso_file *o) { return o->is_stdout ? "standard output" : o->path; }

/* The descriptor a name stands for: /dev/stdout, /dev/stderr, /dev/fd/N, /proc/self/fd/N; else -1. */
static int named_descriptor(const char *path)
{
  if (strcmp(path, "/dev/stdout") == 0)
    return STDOUT_FILENO;
  if (strcmp(path, "/dev/stderr") == 0)
    return STDERR_FILENO;
  const char *digits = NULL;
  if (strncmp(path, "/dev/fd/", 8) == 0)
    digits = path + 8;
  else if (strncmp(path, "/proc/self/fd/", 14) == 0)
    digits = path + 14;
  if (!digits || !*digits || strspn(digits, "0123456789") != strlen(digits) || strlen(digits) > 6)
    return -1;
  return atoi(digits);
}

/* Follows a chain of symbolic links to the name it ends at (which may not exist yet). Returns 0,
 * or -1 with errno set (ELOOP, ENAMETOOLONG, or an lstat failure other than ENOENT). */
static int resolve_links(const char *path, char *out, size_t cap, struct stat *st, int *exists)
{
  if (strlen(path) >= cap) {
    errno = ENAMETOOLONG;
    return -1;
  }
  strcpy(out, path);
  for (int hops = 0; hops < 40; hops++) {
    if (lstat(out, st) != 0) {
      if (errno != ENOENT)
        return -1;
      *exists = 0;
      return 0;
    }
    if (!S_ISLNK(st->st_mode)) {
      *exists = 1;
      return 0;
    }
    if (named_descriptor(out) >= 0 || strncmp(out, "/proc/", 6) == 0) {
      /* a /proc magic link ("pipe:[123]") is no path: write through it as it is */
      *exists = 1;
      if (stat(out, st) != 0)
        return -1;
      return 0;
    }
    char target[4096];
    const ssize_t n = readlink(out, target, sizeof target - 1);
    if (n < 0)
      return -1;
    target[n] = '\0';
    char next[4096];
    if (target[0] == '/') {
      if ((size_t)n >= sizeof next) {
        errno = ENAMETOOLONG;
        return -1;
      }
      strcpy(next, target);
    } else { /* relative to the link's own folder */
      const char *slash = strrchr(out, '/');
      const int dir = slash ? (int)(slash - out) + 1 : 0;
      if ((size_t)dir + (size_t)n >= sizeof next) {
        errno = ENAMETOOLONG;
        return -1;
      }
      memcpy(next, out, (size_t)dir);
      memcpy(next + dir, target, (size_t)n + 1);
    }
    if (strlen(next) >= cap) {
      errno = ENAMETOOLONG;
      return -1;
    }
    strcpy(out, next);
  }
  errno = ELOOP;
  return -1;
}

/* A new temporary next to `final`, created exclusively with `mode` (the umask applies). */
static int create_temporary(tso_file *o, mode_t mode)
{
  static unsigned counter; /* distinct names for threads of one process; O_EXCL settles the rest */
  const char *slash = strrchr(o->final, '/');
  const int dir = slash ? (int)(slash - o->final) + 1 : 0;
  for (int attempt = 0; attempt < 100; attempt++) {
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    const unsigned k = __atomic_fetch_add(&counter, 1u, __ATOMIC_RELAXED);
    const unsigned long tag = ((unsigned long)getpid() * 2654435761ul) ^ ((unsigned long)ts.tv_nsec << 8) ^ k;
    const int w = snprintf(o->tmp, sizeof o->tmp, "%.*s.%s.tmp.%06lx", dir, o->final, o->final + dir,
                           tag & 0xfffffful);
    if (w < 0 || (size_t)w >= sizeof o->tmp) {
      errno = ENAMETOOLONG;
      return -1;
    }
    const int fd = open(o->tmp, O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, mode);
    if (fd >= 0 || errno != EEXIST)
      return fd;
  }
  errno = EEXIST;
  return -1;
}

static int fail_open(tso_file *o, char *err, size_t cap, const char *what, int e)
{
  snprintf(err, cap, "%s: %s: %s", tso_file_name(o), what, strerror(e));
  o->tmp[0] = '\0';
  o->f = NULL;
  return -1;
}

int tso_file_open(tso_file *o, const char *path, char *err, size_t cap)
{
  memset(o, 0, sizeof *o);
  if (strcmp(path, "-") == 0) {
    o->f = stdout;
    o->is_stdout = 1;
    o->through = 1;
    return 0;
  }
  if (strlen(path) + 32 >= sizeof o->path) {
    snprintf(err, cap, "%.200s...: path too long", path);
    return -1;
  }
  strcpy(o->path, path);
  const int named = named_descriptor(path);
  if (named >= 0) {
    const int fd = fcntl(named, F_DUPFD_CLOEXEC, 3);
    if (fd < 0)
      return fail_open(o, err, cap, "cannot write", errno);
    if (!(o->f = fdopen(fd, "wb"))) {
      const int e = errno;
      close(fd);
      return fail_open(o, err, cap, "cannot write", e);
    }
    o->through = 1;
    return 0;
  }
  struct stat st;
  int exists = 0;
  if (resolve_links(path, o->final, sizeof o->final - 32, &st, &exists) != 0)
    return fail_open(o, err, cap, "cannot create", errno);
  if (exists && S_ISDIR(st.st_mode)) {
    snprintf(err, cap, "%s: is a folder; give the name of a file", path);
    return -1;
  }
  if (exists && !S_ISREG(st.st_mode)) {
    /* a FIFO, a device or a socket: written through; replacing it would destroy it */
    const int fd = open(o->final, O_WRONLY | O_NOCTTY | O_CLOEXEC);
    if (fd < 0)
      return fail_open(o, err, cap, "cannot open", errno);
    if (!(o->f = fdopen(fd, "wb"))) {
      const int e = errno;
      close(fd);
      return fail_open(o, err, cap, "cannot open", e);
    }
    o->through = 1;
    return 0;
  }
  const int fd = create_temporary(o, exists ? (st.st_mode & 0777) : 0666);
  if (fd < 0)
    return fail_open(o, err, cap, "cannot create", errno);
  /* a replaced file keeps its permission bits (open() applied the umask to them) */
  if (exists && fchmod(fd, st.st_mode & 0777) != 0 && errno != EPERM) {
    const int e = errno;
    close(fd);
    unlink(o->tmp);
    return fail_open(o, err, cap, "cannot create", e);
  }
  if (!(o->f = fdopen(fd, "wb"))) {
    const int e = errno;
    close(fd);
    unlink(o->tmp);
    return fail_open(o, err, cap, "cannot open", e);
  }
  return 0;
}

int tso_file_finish(tso_file *o, char *err, size_t cap)
{
  const char *step = "write";
  errno = 0;
  int ok = fflush(o->f) == 0 && !ferror(o->f);
  int saved = errno ? errno : EIO;
  if (o->is_stdout) {
    o->f = NULL;
  } else {
    if (ok && !o->through && fsync(fileno(o->f)) != 0 && errno != EINVAL) {
      step = "sync";
      saved = errno;
      ok = 0;
    }
    if (fclose(o->f) != 0 && ok) {
      saved = errno;
      ok = 0;
    }
    o->f = NULL;
  }
  if (!ok) {
    o->error = saved;
    snprintf(err, cap, "%s: %s failed: %s", tso_file_name(o), step, strerror(saved));
    if (o->tmp[0])
      unlink(o->tmp);
    o->tmp[0] = '\0';
  }
  return ok ? 0 : -1;
}

int tso_file_publish(tso_file *o, char *err, size_t cap)
{
  int rc = 0;
  if (o->tmp[0] && rename(o->tmp, o->final) != 0) {
    o->error = errno;
    snprintf(err, cap, "%s: rename failed: %s", tso_file_name(o), strerror(o->error));
    unlink(o->tmp);
    rc = -1;
  }
  o->tmp[0] = '\0';
  return rc;
}

int tso_file_commit(tso_file *o, char *err, size_t cap)
{
  if (tso_file_finish(o, err, cap) != 0)
    return -1;
  return tso_file_publish(o, err, cap);
}

int tso_file_commit_all(tso_file *const *files, int n, char *err, size_t cap)
{
  int rc = 0;
  for (int i = 0; i < n && rc == 0; i++)
    rc = tso_file_finish(files[i], err, cap);
  for (int i = 0; i < n && rc == 0; i++)
    rc = tso_file_publish(files[i], err, cap);
  for (int i = 0; i < n; i++)
    tso_file_abort(files[i]); /* after a failure: the temporaries not yet renamed; else nothing */
  return rc;
}

void tso_file_abort(tso_file *o)
{
  if (o->is_stdout) {
    o->f = NULL;
    return;
  }
  if (o->f)
    fclose(o->f);
  o->f = NULL;
  if (o->tmp[0])
    unlink(o->tmp);
  o->tmp[0] = '\0';
}

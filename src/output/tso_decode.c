#include "tso_decode.h"

#include <errno.h>
#include <fcntl.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/wait.h>
#include <unistd.h>

#include "ts_alloc.h"
#include "tso_spawn.h"

struct tso_decoder {
  pid_t pid;
  int fd;              /* ffmpeg's stdout */
  int errfd;           /* ffmpeg's stderr, kept in a temporary file */
  size_t frame_bytes;
  int ended;
};

/* Runs argv, returns its stdout (at most cap-1 bytes) and exit status. */
static int capture(char *const argv[], char *out, size_t cap, char *err, size_t ecap)
{
  int p[2];
  if (pipe(p) != 0) {
    snprintf(err, ecap, "cannot create a pipe: %s", strerror(errno));
    return -1;
  }
  fcntl(p[0], F_SETFD, FD_CLOEXEC);
  fcntl(p[1], F_SETFD, FD_CLOEXEC);
  const pid_t pid = tso_spawn(argv, -1, p[1], -1, err, ecap);
  close(p[1]);
  size_t n = 0;
  ssize_t k;
  while (pid > 0 && n + 1 < cap && (k = read(p[0], out + n, cap - 1 - n)) != 0) {
    if (k < 0) {
      if (errno == EINTR)
        continue;
      break;
    }
    n += (size_t)k;
  }
  out[n] = '\0';
  close(p[0]);
  if (pid < 0)
    return -1;
  const int st = tso_spawn_wait(pid);
  return WIFEXITED(st) ? WEXITSTATUS(st) : 128;
}

tso_decoder *tso_decode_open(const char *path, int *width, int *height, char *err, size_t cap)
{
  char ffprobe[4096], ffmpeg[4096], out[256];
  if (tso_spawn_find("ffprobe", "TAXISIM_FFPROBE", ffprobe, sizeof ffprobe) != 0
      || tso_spawn_find("ffmpeg", "TAXISIM_FFMPEG", ffmpeg, sizeof ffmpeg) != 0) {
    snprintf(err, cap, "%s: comparing videos needs ffmpeg and ffprobe; install them with 'apt-get install ffmpeg'", path);
    return NULL;
  }
  char *probe[] = { ffprobe, "-v", "error", "-select_streams", "v:0", "-show_entries", "stream=width,height",
                    "-of", "csv=p=0", (char *)path, NULL };
  int w = 0, h = 0;
  if (capture(probe, out, sizeof out, err, cap) != 0 || sscanf(out, "%d,%d", &w, &h) != 2 || w <= 0 || h <= 0) {
    snprintf(err, cap, "%s: not a video ffprobe can read", path);
    return NULL;
  }
  tso_decoder *d = ts_calloc(1, sizeof *d);
  if (!d) {
    snprintf(err, cap, "out of memory");
    return NULL;
  }
  d->frame_bytes = (size_t)w * h * 4;
  int p[2];
  char errname[] = "/tmp/taxisim-decode-XXXXXX";
  d->errfd = mkstemp(errname);
  if (d->errfd >= 0)
    unlink(errname);
  if (pipe(p) != 0) {
    snprintf(err, cap, "cannot create a pipe: %s", strerror(errno));
    ts_free(d);
    return NULL;
  }
  fcntl(p[0], F_SETFD, FD_CLOEXEC);
  fcntl(p[1], F_SETFD, FD_CLOEXEC);
  char *dec[] = { ffmpeg, "-hide_banner", "-nostdin", "-v", "error", "-i", (char *)path, "-f", "rawvideo",
                  "-pix_fmt", "rgba", "-", NULL };
  d->pid = tso_spawn(dec, -1, p[1], d->errfd, err, cap);
  close(p[1]);
  if (d->pid < 0) {
    close(p[0]);
    if (d->errfd >= 0)
      close(d->errfd);
    ts_free(d);
    return NULL;
  }
  d->fd = p[0];
  *width = w;
  *height = h;
  return d;
}

int tso_decode_next(tso_decoder *d, uint8_t *rgba)
{
  size_t n = 0;
  while (n < d->frame_bytes) {
    const ssize_t k = read(d->fd, rgba + n, d->frame_bytes - n);
    if (k < 0 && errno == EINTR)
      continue;
    if (k <= 0)
      break;
    n += (size_t)k;
  }
  if (n == 0) {
    d->ended = 1;
    return 0;
  }
  return n == d->frame_bytes ? 1 : -1;
}

int tso_decode_close(tso_decoder *d, char *err, size_t cap)
{
  close(d->fd);
  if (!d->ended)
    kill(d->pid, SIGTERM); /* stopped early: the rest of the video is not needed */
  const int st = tso_spawn_wait(d->pid);
  int rc = 0;
  if (d->ended && !(WIFEXITED(st) && WEXITSTATUS(st) == 0)) {
    char msg[400] = "";
    if (d->errfd >= 0) {
      const ssize_t k = pread(d->errfd, msg, sizeof msg - 1, 0);
      msg[k > 0 ? k : 0] = '\0';
      msg[strcspn(msg, "\n")] = '\0';
    }
    snprintf(err, cap, "ffmpeg could not decode the video: %s", msg[0] ? msg : "unknown error");
    rc = -1;
  }
  if (d->errfd >= 0)
    close(d->errfd);
  ts_free(d);
  return rc;
}

#include "tso_video.h"

#include "ts_alloc.h"
#include "tso_spawn.h"

#include <errno.h>
#include <fcntl.h>
#include <pthread.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

/* ffmpeg's stderr is read into memory by a thread of its own and written to the log file at the
 * end, only when there is something in it: a log on the disk that the video fills could not hold
 * the error that says so. */
#define LOG_KEEP ((size_t)64 << 10)

typedef struct log_reader {
  int fd;                    /* read end of ffmpeg's stderr */
  char *text;                /* the first LOG_KEEP bytes, NUL-terminated at the end */
  size_t n;
  size_t dropped;            /* bytes past LOG_KEEP, read and not kept */
} log_reader;

struct tso_video {
  tso_video_options opt;
  pid_t pid;
  int fd;                    /* write end of ffmpeg's stdin */
  int broken;                /* ffmpeg went away (seen by the writer) */
  int killed;                /* tso_video_kill was called (by the controlling thread) */
  size_t frame_bytes;
  log_reader lr;
  pthread_t reader;
  char tmp[4096];
  char path[4096];
  char log[4096];
};

static void *read_log(void *arg)
{
  log_reader *lr = arg;
  char buf[4096];
  for (;;) {
    const ssize_t k = read(lr->fd, buf, sizeof buf);
    if (k < 0 && errno == EINTR)
      continue;
    if (k <= 0)
      break;
    const size_t keep = (size_t)k < LOG_KEEP - lr->n ? (size_t)k : LOG_KEEP - lr->n;
    memcpy(lr->text + lr->n, buf, keep);
    lr->n += keep;
    lr->dropped += (size_t)k - keep;
  }
  lr->text[lr->n] = '\0';
  close(lr->fd);
  return NULL;
}

int tso_video_find_ffmpeg(char *out, size_t cap, char *err, size_t ecap)
{
  const char *env = getenv("TAXISIM_FFMPEG");
  if (tso_spawn_find("ffmpeg", "TAXISIM_FFMPEG", out, cap) == 0)
    return 0;
  if (env && env[0])
    snprintf(err, ecap, "TAXISIM_FFMPEG=%s is not an executable file (%s); point it at ffmpeg, unset it, or use --no-video",
             env, strerror(errno));
  else
    snprintf(err, ecap, "ffmpeg is not installed (not on PATH); install it with 'apt-get install ffmpeg', set "
                        "TAXISIM_FFMPEG to its path, or use --no-video");
  return -1;
}

int tso_video_args(const tso_video_options *o, const char *output, char *buf, size_t cap, char **argv)
{
  int n = 0;
  size_t used = 0;
#define ARG(...)                                                                                  \
  do {                                                                                            \
    int w_ = snprintf(buf + used, cap - used, __VA_ARGS__);                                        \
    if (w_ < 0 || (size_t)w_ >= cap - used || n >= 63)                                             \
      return -1;                                                                                  \
    argv[n++] = buf + used;                                                                       \
    used += (size_t)w_ + 1;                                                                       \
  } while (0)
  const int threads = o->threads > 0 ? o->threads : 2;
  ARG("%s", o->ffmpeg);
  ARG("-hide_banner"); ARG("-nostats"); ARG("-loglevel"); ARG("error"); ARG("-y");
  ARG("-f"); ARG("rawvideo"); ARG("-pix_fmt"); ARG("rgba");
  ARG("-s"); ARG("%dx%d", o->width, o->height);
  ARG("-framerate"); ARG("%.17g", o->fps);
  ARG("-i"); ARG("-");
  /* GL rows are bottom-up: flip; convert to BT.709 limited range with exact (SIMD-independent)
   * arithmetic, so that the decoded frames do not depend on the CPU */
  ARG("-vf"); ARG("vflip,scale=out_color_matrix=bt709:out_range=tv:flags=bitexact+accurate_rnd,format=yuv420p");
  if (o->codec == TSO_CODEC_VP9) {
    ARG("-c:v"); ARG("libvpx-vp9");
    ARG("-crf"); ARG("%d", o->crf >= 0 ? o->crf : 32);
    ARG("-b:v"); ARG("0");
    ARG("-deadline"); ARG("good"); ARG("-cpu-used"); ARG("4"); ARG("-row-mt"); ARG("1");
  } else {
    ARG("-c:v"); ARG("libx264");
    ARG("-preset"); ARG("%s", o->preset ? o->preset : "veryfast");
    ARG("-crf"); ARG("%d", o->crf >= 0 ? o->crf : 20);
  }
  ARG("-threads"); ARG("%d", threads);
  ARG("-colorspace"); ARG("bt709"); ARG("-color_primaries"); ARG("bt709");
  ARG("-color_trc"); ARG("bt709"); ARG("-color_range"); ARG("tv");
  ARG("-fflags"); ARG("+bitexact"); ARG("-flags:v"); ARG("+bitexact");
  if (o->codec == TSO_CODEC_VP9) {
    ARG("-f"); ARG("webm");
  } else {
    ARG("-movflags"); ARG("+faststart");
    ARG("-f"); ARG("mp4");
  }
  ARG("%s", output);
#undef ARG
  argv[n] = NULL;
  return n;
}

tso_video *tso_video_start(const tso_video_options *o, char *err, size_t cap)
{
  tso_video *v = ts_calloc(1, sizeof *v);
  if (!v) {
    snprintf(err, cap, "out of memory");
    return NULL;
  }
  v->opt = *o;
  v->fd = -1;
  v->pid = -1;
  v->frame_bytes = (size_t)o->width * (size_t)o->height * 4;
  snprintf(v->path, sizeof v->path, "%s", o->path);
  snprintf(v->log, sizeof v->log, "%s", o->log_path);
  const char *slash = strrchr(o->path, '/');
  const size_t dir = slash ? (size_t)(slash - o->path) + 1 : 0;
  /* keep the extension last: ffmpeg's +faststart reopens the file by name */
  snprintf(v->tmp, sizeof v->tmp, "%.*s.%s.partial", (int)dir, o->path, o->path + dir);

  int pipefd[2] = { -1, -1 }, errfd[2] = { -1, -1 };
  v->lr.text = ts_malloc(LOG_KEEP + 1); /* + its terminating NUL */
  if (!v->lr.text) {
    snprintf(err, cap, "out of memory");
    ts_free(v);
    return NULL;
  }
  if (pipe(pipefd) != 0 || fcntl(pipefd[1], F_SETFD, FD_CLOEXEC) != 0 || fcntl(pipefd[0], F_SETFD, FD_CLOEXEC) != 0 ||
      pipe(errfd) != 0 || fcntl(errfd[0], F_SETFD, FD_CLOEXEC) != 0 || fcntl(errfd[1], F_SETFD, FD_CLOEXEC) != 0) {
    snprintf(err, cap, "cannot create a pipe to ffmpeg: %s", strerror(errno));
    for (int i = 0; i < 2; i++) {
      if (pipefd[i] >= 0)
        close(pipefd[i]);
      if (errfd[i] >= 0)
        close(errfd[i]);
    }
    ts_free(v->lr.text);
    ts_free(v);
    return NULL;
  }
  char buf[8192];
  char *argv[64];
  if (tso_video_args(o, v->tmp, buf, sizeof buf, argv) < 0) {
    snprintf(err, cap, "ffmpeg arguments too long");
    close(pipefd[0]);
    close(pipefd[1]);
    close(errfd[0]);
    close(errfd[1]);
    ts_free(v->lr.text);
    ts_free(v);
    return NULL;
  }
  v->pid = tso_spawn(argv, pipefd[0], -1, errfd[1], err, cap);
  close(pipefd[0]);
  close(errfd[1]);
  v->lr.fd = errfd[0];
  if (v->pid < 0) {
    close(pipefd[1]);
    close(errfd[0]);
    ts_free(v->lr.text);
    ts_free(v);
    return NULL;
  }
  if (pthread_create(&v->reader, NULL, read_log, &v->lr) != 0) {
    snprintf(err, cap, "cannot start a thread to read ffmpeg's messages");
    close(pipefd[1]); /* ffmpeg sees the end of its input and exits */
    close(errfd[0]);
    tso_spawn_wait(v->pid);
    ts_free(v->lr.text);
    ts_free(v);
    return NULL;
  }
  v->fd = pipefd[1];
#ifdef F_SETPIPE_SZ
  /* a frame is megabytes: a larger pipe means fewer wake-ups of writer and ffmpeg (Linux; best effort) */
  fcntl(v->fd, F_SETPIPE_SZ, 1 << 20);
#endif
  return v;
}

int tso_video_write(tso_video *v, const uint8_t *rgba)
{
  if (v->broken)
    return -1;
  size_t off = 0;
  while (off < v->frame_bytes) {
    const ssize_t w = write(v->fd, rgba + off, v->frame_bytes - off);
    if (w < 0) {
      if (errno == EINTR)
        continue;
      v->broken = 1; /* EPIPE: ffmpeg has exited (SIGPIPE is ignored by the program) */
      return -1;
    }
    off += (size_t)w;
  }
  return 0;
}

void tso_video_kill(tso_video *v)
{
  if (v->broken)
    return; /* ffmpeg failed first: finish() reports its own words */
  v->killed = 1;
  if (v->pid > 0)
    kill(v->pid, SIGTERM);
}

/* The last `lines` non-empty lines of text[0..n), joined by " | ". */
static void log_tail(const char *text, size_t n, char *out, size_t cap, int lines)
{
  out[0] = '\0';
  size_t end = n;
  const char *first = text + n;
  for (int found = 0; found < lines && end > 0;) {
    while (end > 0 && (text[end - 1] == '\n' || text[end - 1] == '\r'))
      end--;
    size_t start = end;
    while (start > 0 && text[start - 1] != '\n' && text[start - 1] != '\r')
      start--;
    if (end > start) {
      first = text + start;
      found++;
    }
    end = start;
  }
  for (const char *p = first; p < text + n;) {
    size_t len = strcspn(p, "\r\n");
    if (p + len > text + n)
      len = (size_t)(text + n - p);
    if (len > 0) {
      const size_t k = strlen(out);
      snprintf(out + k, cap - k, "%s%.*s", k ? " | " : "", (int)(len < 240 ? len : 240), p);
    }
    p += len;
    while (p < text + n && (*p == '\n' || *p == '\r'))
      p++;
  }
}

/* The log file, written only when ffmpeg said something. Returns 0, or errno. */
static int write_log(const tso_video *v)
{
  FILE *f = fopen(v->log, "w");
  if (!f)
    return errno ? errno : EIO;
  size_t w = fwrite(v->lr.text, 1, v->lr.n, f);
  if (w == v->lr.n && v->lr.dropped)
    fprintf(f, "[taxisim: %zu more bytes of ffmpeg's messages not kept]\n", v->lr.dropped);
  const int bad = w != v->lr.n || ferror(f);
  const int e = errno;
  if (fclose(f) != 0 || bad)
    return e ? e : EIO;
  return 0;
}

int tso_video_finish(tso_video *v, char *err, size_t cap)
{
  if (v->fd >= 0)
    close(v->fd);
  const int status = tso_spawn_wait(v->pid);
  pthread_join(v->reader, NULL); /* ffmpeg has exited: its stderr is at its end */
  const int exited0 = !v->broken && !v->killed && WIFEXITED(status) && WEXITSTATUS(status) == 0;
  /* ffmpeg runs with -loglevel error, so whatever it printed is an error, and some it survives
   * with exit status 0: ffmpeg 5.1 exits 0 after "Error writing trailer ...: No space left on
   * device", leaving a video without its index. A clean run prints nothing. */
  const int logged = v->lr.n > 0 || v->lr.dropped > 0;
  const int ok = exited0 && !logged;
  int rc = 0;
  if (ok) {
    unlink(v->log); /* an earlier run's log says nothing of this one */
    if (rename(v->tmp, v->path) != 0) {
      snprintf(err, cap, "%s: rename failed: %s", v->path, strerror(errno));
      unlink(v->tmp);
      rc = -1;
    }
  } else {
    unlink(v->tmp);
    char tail[1024];
    log_tail(v->lr.text, v->lr.n, tail, sizeof tail, 3);
    char how[64];
    if (v->killed)
      snprintf(how, sizeof how, "was stopped");
    else if (WIFSIGNALED(status))
      snprintf(how, sizeof how, "was killed by signal %d", WTERMSIG(status));
    else if (WIFEXITED(status) && WEXITSTATUS(status) != 0)
      snprintf(how, sizeof how, "exited with status %d", WEXITSTATUS(status));
    else if (exited0)
      snprintf(how, sizeof how, "reported an error (though it exited with status 0)");
    else
      snprintf(how, sizeof how, "stopped reading frames");
    if (!logged) {
      unlink(v->log);
      snprintf(err, cap, "ffmpeg %s; no video written (it printed nothing)", how);
    } else {
      const int e = write_log(v);
      char where[4200];
      if (e == 0)
        snprintf(where, sizeof where, "full log: %s", v->log);
      else
        snprintf(where, sizeof where, "its log could not be written to %s: %s", v->log, strerror(e));
      snprintf(err, cap, "ffmpeg %s; no video written%s%s (%s)", how, tail[0] ? ": " : "", tail, where);
    }
    rc = v->killed ? -2 : -1;
  }
  ts_free(v->lr.text);
  ts_free(v);
  return rc;
}

typedef struct video_sink {
  tso_sink base;
  tso_video *v;
} video_sink;

static int sink_write(tso_sink *s, const uint8_t *rgba, long index, double t, char *err, size_t cap)
{
  (void)index;
  (void)t;
  if (tso_video_write(((video_sink *)s)->v, rgba) == 0)
    return 0;
  snprintf(err, cap, "ffmpeg stopped reading frames");
  return -1;
}

static int sink_finish(tso_sink *s, int ok, char *err, size_t cap)
{
  video_sink *vs = (video_sink *)s;
  if (!ok)
    tso_video_kill(vs->v); /* a partial video is never kept */
  const int rc = tso_video_finish(vs->v, err, cap);
  ts_free(vs);
  return rc;
}

tso_sink *tso_video_sink(const tso_video_options *o, char *err, size_t cap)
{
  video_sink *vs = ts_calloc(1, sizeof *vs);
  if (!vs) {
    snprintf(err, cap, "out of memory");
    return NULL;
  }
  vs->base = (tso_sink){ "video", 1, sink_write, sink_finish };
  if (!(vs->v = tso_video_start(o, err, cap))) {
    ts_free(vs);
    return NULL;
  }
  return &vs->base;
}

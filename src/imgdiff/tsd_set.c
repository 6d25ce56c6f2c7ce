#include "tsd_set.h"

#include <dirent.h>
#include <errno.h>
#include <pthread.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "ts_alloc.h"
#include "tso_decode.h"
#include "tso_png.h"

/* ---- a source of frames: a folder of PNG files (listed ahead) or a video (a stream) ---------- */

typedef struct source {
  const char *path;
  int listable;            /* a folder: names known ahead, frames loaded on demand, any thread */
  char **names;            /* folder: sorted PNG names */
  int count, next;
  tso_decoder *dec;        /* video */
  int w, h;
  long index;
} source;

static int cmp_names(const void *x, const void *y) { return strcmp(*(char *const *)x, *(char *const *)y); }

static void free_names(char **names, int n)
{
  for (int k = 0; k < n; k++)
    ts_free(names[k]);
  ts_free(names);
}

static char *dup_str(const char *s)
{
  const size_t n = strlen(s) + 1;
  char *d = ts_malloc(n);
  if (d)
    memcpy(d, s, n);
  return d;
}

/* Sorted PNG names of a folder. A listing cut short by a failed allocation would let a comparison
 * pass that never saw every frame: it is an error. */
static int open_folder(source *s, const char *dir, char *err, size_t cap)
{
  memset(s, 0, sizeof *s);
  s->path = dir;
  s->listable = 1;
  DIR *dp = opendir(dir);
  if (!dp) {
    snprintf(err, cap, "%s: cannot read the folder: %s", dir, strerror(errno));
    return -1;
  }
  int n = 0, cap_n = 0, ok = 1;
  struct dirent *e;
  while (ok && (e = readdir(dp))) {
    const size_t len = strlen(e->d_name);
    if (len < 5 || strcmp(e->d_name + len - 4, ".png") != 0 || e->d_name[0] == '.' || len >= 256)
      continue;
    if (n == cap_n) {
      const int grown = cap_n ? 2 * cap_n : 256;
      char **t = ts_realloc(s->names, (size_t)grown * sizeof *t);
      if (!t) {
        ok = 0;
        break;
      }
      s->names = t;
      cap_n = grown;
    }
    if (!(s->names[n] = dup_str(e->d_name)))
      ok = 0;
    else
      n++;
  }
  closedir(dp);
  s->count = n;
  if (!ok) {
    snprintf(err, cap, "%s: out of memory listing the folder", dir);
    return -1;
  }
  if (n == 0) {
    snprintf(err, cap, "%s: no PNG files in the folder", dir);
    return -1;
  }
  qsort(s->names, (size_t)n, sizeof *s->names, cmp_names);
  return 0;
}

static int open_video(source *s, const char *path, char *err, size_t cap)
{
  memset(s, 0, sizeof *s);
  s->path = path;
  s->dec = tso_decode_open(path, &s->w, &s->h, err, cap);
  return s->dec ? 0 : -1;
}

/* Ends a source; a video's ffmpeg is ended and reaped. Returns 0, or -1 with ffmpeg's words. */
static int close_source(source *s, char *err, size_t cap)
{
  int rc = 0;
  if (s->dec)
    rc = tso_decode_close(s->dec, err, cap);
  s->dec = NULL;
  free_names(s->names, s->count);
  s->names = NULL;
  s->count = 0;
  return rc;
}

/* ---- pairs -------------------------------------------------------------------------------- */

static int passes(const tsd_set_options *o, const tsd_result *r)
{
  return (o->max_pixels < 0 || r->diff_pixels <= o->max_pixels) && (o->max_ratio < 0 || r->diff_ratio <= o->max_ratio);
}

static void pair_error(tsd_pair *p, const char *fmt, ...)
{
  char buf[1200];
  va_list ap;
  va_start(ap, fmt);
  vsnprintf(buf, sizeof buf, fmt, ap);
  va_end(ap);
  p->status = TSD_ERROR;
  ts_free(p->err);
  p->err = dup_str(buf);
}

/* Compares two decoded (top-down) images; the diff image goes to diff_path when it is not NULL
 * (for a lone pair always, else only when the pair differs). diff_buf is the caller's scratch. */
static void compare_images(const tsd_set_options *o, const uint8_t *a, const uint8_t *b, int w, int h, tsd_pair *p,
                           const char *diff_path, int always, uint8_t **diff_buf, size_t *diff_cap)
{
  const size_t bytes = (size_t)w * h * 4;
  uint8_t *img = NULL;
  if (diff_path) {
    if (*diff_cap < bytes) {
      ts_free(*diff_buf);
      *diff_buf = ts_malloc(bytes);
      *diff_cap = *diff_buf ? bytes : 0;
    }
    if (!*diff_buf) {
      pair_error(p, "%s: out of memory for the diff image", diff_path);
      return;
    }
    img = *diff_buf;
  }
  tsd_compare(a, b, w, h, &o->cmp, &p->r, img);
  p->pass = passes(o, &p->r);
  p->w = w;
  p->h = h;
  p->status = TSD_COMPARED;
  char err[700];
  if (img && (always || !p->pass) && tso_png_write_topdown(diff_path, img, w, h, 6, err, sizeof err) != 0)
    pair_error(p, "%s", err);
}

/* A worker's decode buffers, kept from pair to pair so that megabyte frames are not faulted in
 * afresh each time. */
typedef struct buffers {
  uint8_t *a, *b, *diff;
  size_t ca, cb, cdiff;
} buffers;

static void free_buffers(buffers *bf)
{
  ts_free(bf->a);
  ts_free(bf->b);
  ts_free(bf->diff);
}

typedef struct decode_job {
  const char *path;
  uint8_t **buf;
  size_t *cap;
  int w, h, rc;
  char err[700];
} decode_job;

static void *decode(void *arg)
{
  decode_job *j = arg;
  j->rc = tso_png_read_into(j->path, j->buf, j->cap, &j->w, &j->h, j->err, sizeof j->err);
  return NULL;
}

/* Two PNG files: decoded (in parallel when `parallel`) and compared. */
static void compare_files(const tsd_set_options *o, const char *pa, const char *pb, tsd_pair *p, const char *diff_path,
                          int always, int parallel, buffers *bf)
{
  decode_job ja = { .path = pa, .buf = &bf->a, .cap = &bf->ca }, jb = { .path = pb, .buf = &bf->b, .cap = &bf->cb };
  pthread_t th;
  const int threaded = parallel && pthread_create(&th, NULL, decode, &jb) == 0;
  decode(&ja);
  if (threaded)
    pthread_join(th, NULL);
  else
    decode(&jb);
  if (ja.rc != 0 || jb.rc != 0)
    pair_error(p, "%s", ja.rc != 0 ? ja.err : jb.err);
  else if (ja.w != jb.w || ja.h != jb.h)
    pair_error(p, "different sizes: %s is %dx%d, %s is %dx%d", pa, ja.w, ja.h, pb, jb.w, jb.h);
  else
    compare_images(o, bf->a, bf->b, ja.w, ja.h, p, diff_path, always, &bf->diff, &bf->cdiff);
}

static int grow(tsd_report *rep, int *cap)
{
  if (rep->n < *cap)
    return 0;
  const int grown = *cap ? 2 * *cap : 256;
  tsd_pair *t = ts_realloc(rep->pairs, (size_t)grown * sizeof *t);
  if (!t)
    return -1;
  rep->pairs = t;
  *cap = grown;
  return 0;
}

/* ---- folders: pairs by name, a worker pool -------------------------------------------------- */

typedef struct pool {
  const tsd_set_options *o;
  const char *a, *b;
  tsd_report *rep;
  int next;
  long done;
  pthread_mutex_t mu;
} pool;

static void *worker(void *arg)
{
  pool *w = arg;
  buffers bf = { 0 };
  for (;;) {
    pthread_mutex_lock(&w->mu);
    const int i = w->next++;
    pthread_mutex_unlock(&w->mu);
    if (i >= w->rep->n)
      break;
    tsd_pair *p = &w->rep->pairs[i];
    if (p->status == TSD_COMPARED) {
      char pa[4400], pb[4400], diff[4400];
      snprintf(pa, sizeof pa, "%s/%s", w->a, p->name);
      snprintf(pb, sizeof pb, "%s/%s", w->b, p->name);
      if (w->o->diff_out)
        snprintf(diff, sizeof diff, "%s/%s", w->o->diff_out, p->name);
      compare_files(w->o, pa, pb, p, w->o->diff_out ? diff : NULL, 0, 0, &bf);
    }
    pthread_mutex_lock(&w->mu);
    ++w->done;
    if (w->o->progress) /* under the lock: one progress line at a time */
      w->o->progress(w->o->user, w->done, w->rep->n);
    pthread_mutex_unlock(&w->mu);
  }
  free_buffers(&bf);
  return NULL;
}

static int make_out_dir(const tsd_set_options *o, tsd_report *rep)
{
  if (!o->diff_out || mkdir(o->diff_out, 0777) == 0 || errno == EEXIST)
    return 0;
  snprintf(rep->failure, sizeof rep->failure, "%s: cannot create the folder: %s", o->diff_out, strerror(errno));
  return -1;
}

static int compare_folders(const char *a, const char *b, const tsd_set_options *o, tsd_report *rep)
{
  source sa, sb;
  memset(&sb, 0, sizeof sb);
  int rc = -1;
  if (open_folder(&sa, a, rep->failure, sizeof rep->failure) != 0)
    goto done;
  if (open_folder(&sb, b, rep->failure, sizeof rep->failure) != 0)
    goto done;
  if (make_out_dir(o, rep) != 0)
    goto done;
  rep->pairs = ts_calloc((size_t)(sa.count + sb.count), sizeof *rep->pairs);
  if (!rep->pairs) {
    snprintf(rep->failure, sizeof rep->failure, "out of memory");
    goto done;
  }
  int i = 0, j = 0;
  while (i < sa.count || j < sb.count) { /* merge the two sorted name lists */
    const int c = i >= sa.count ? 1 : j >= sb.count ? -1 : strcmp(sa.names[i], sb.names[j]);
    tsd_pair *p = &rep->pairs[rep->n++];
    if (!(p->name = dup_str(c <= 0 ? sa.names[i] : sb.names[j]))) {
      snprintf(rep->failure, sizeof rep->failure, "out of memory");
      goto done;
    }
    p->status = c == 0 ? TSD_COMPARED : c < 0 ? TSD_MISSING : TSD_EXTRA;
    i += c <= 0;
    j += c >= 0;
  }
  pool w = { o, a, b, rep, 0, 0, PTHREAD_MUTEX_INITIALIZER };
  int threads = o->threads > 0 ? o->threads : (int)sysconf(_SC_NPROCESSORS_ONLN);
  threads = threads < 1 ? 1 : threads > 64 ? 64 : threads;
  pthread_t th[64];
  int started = 0;
  for (int t = 0; t < threads; t++)
    started += pthread_create(&th[started], NULL, worker, &w) == 0;
  if (started == 0)
    worker(&w);
  for (int t = 0; t < started; t++)
    pthread_join(th[t], NULL);
  rc = 0;
done:
  close_source(&sa, rep->failure, sizeof rep->failure);
  close_source(&sb, rep->failure, sizeof rep->failure);
  return rc;
}

/* ---- videos: a stream of frames, compared as they come -------------------------------------- */

static int next_frame(source *s, uint8_t **buf, size_t *cap)
{
  const size_t bytes = (size_t)s->w * s->h * 4;
  if (*cap < bytes) {
    ts_free(*buf);
    *buf = ts_malloc(bytes);
    *cap = *buf ? bytes : 0;
    if (!*buf)
      return -2;
  }
  return tso_decode_next(s->dec, *buf);
}

static int compare_videos(const char *a, const char *b, const tsd_set_options *o, tsd_report *rep)
{
  source sa, sb;
  memset(&sa, 0, sizeof sa);
  memset(&sb, 0, sizeof sb);
  buffers bf = { 0 };
  int failed = 0, cap = 0;
  if (open_video(&sa, a, rep->failure, sizeof rep->failure) != 0 || open_video(&sb, b, rep->failure, sizeof rep->failure) != 0)
    failed = 1;
  if (!failed && (sa.w != sb.w || sa.h != sb.h)) {
    snprintf(rep->failure, sizeof rep->failure, "different sizes: %s is %dx%d, %s is %dx%d", a, sa.w, sa.h, b, sb.w,
             sb.h);
    failed = 1;
  }
  if (!failed && make_out_dir(o, rep) != 0)
    failed = 1;
  for (long k = 0; !failed; k++) {
    const int ra = next_frame(&sa, &bf.a, &bf.ca), rb = next_frame(&sb, &bf.b, &bf.cb);
    if (ra == -2 || rb == -2 || grow(rep, &cap) != 0) {
      snprintf(rep->failure, sizeof rep->failure, "out of memory after %ld frames", k);
      failed = 1;
      break;
    }
    if (ra < 0 || rb < 0) {
      snprintf(rep->failure, sizeof rep->failure, "%s: frame %ld is cut short (a truncated video?)", ra < 0 ? a : b, k);
      failed = 1;
      break;
    }
    if (ra == 0 && rb == 0)
      break;
    tsd_pair *p = &rep->pairs[rep->n];
    memset(p, 0, sizeof *p);
    char name[32];
    snprintf(name, sizeof name, "frame_%06ld", k);
    if (!(p->name = dup_str(name))) {
      snprintf(rep->failure, sizeof rep->failure, "out of memory after %ld frames", k);
      failed = 1;
      break;
    }
    rep->n++;
    if (ra == 0 || rb == 0) {
      p->status = ra > 0 ? TSD_MISSING : TSD_EXTRA; /* a frame only A has is missing in B */
      continue;
    }
    char diff[4400];
    if (o->diff_out)
      snprintf(diff, sizeof diff, "%s/%s.png", o->diff_out, name);
    compare_images(o, bf.a, bf.b, sa.w, sa.h, p, o->diff_out ? diff : NULL, 0, &bf.diff, &bf.cdiff);
    if (o->progress)
      o->progress(o->user, k + 1, -1);
  }
  /* both decoders are ended and reaped on every path */
  char why[700];
  if (sa.dec && close_source(&sa, why, sizeof why) != 0 && !failed) {
    snprintf(rep->failure, sizeof rep->failure, "%s", why);
    failed = 1;
  }
  if (sb.dec && close_source(&sb, why, sizeof why) != 0 && !failed) {
    snprintf(rep->failure, sizeof rep->failure, "%s", why);
    failed = 1;
  }
  free_buffers(&bf);
  return failed ? -1 : 0;
}

/* ---- the whole comparison ------------------------------------------------------------------ */

static int is_png(const char *path)
{
  unsigned char sig[8];
  FILE *f = fopen(path, "rb");
  if (!f)
    return -1;
  const size_t n = fread(sig, 1, 8, f);
  fclose(f);
  return n == 8 && memcmp(sig, "\x89PNG\r\n\x1a\n", 8) == 0;
}

static int is_video_name(const char *path)
{
  const char *dot = strrchr(path, '.');
  static const char *const ext[] = { ".mp4", ".webm", ".mkv", ".mov", ".avi", ".m4v", NULL };
  for (int i = 0; dot && ext[i]; i++)
    if (strcmp(dot, ext[i]) == 0)
      return 1;
  return 0;
}

static int status_of(tsd_report *rep)
{
  rep->different = rep->missing = rep->extra = rep->errors = 0;
  for (int i = 0; i < rep->n; i++) {
    const tsd_pair *p = &rep->pairs[i];
    rep->missing += p->status == TSD_MISSING;
    rep->extra += p->status == TSD_EXTRA;
    rep->errors += p->status == TSD_ERROR;
    rep->different += p->status == TSD_COMPARED && !p->pass;
  }
  if (rep->failure[0] || rep->errors)
    return 2;
  return rep->different || rep->missing || rep->extra ? 1 : 0;
}

tsd_set_options tsd_set_defaults(void)
{
  return (tsd_set_options){ .cmp = tsd_options_defaults(), .max_pixels = 0, .max_ratio = -1 };
}

int tsd_set_compare(const char *a, const char *b, const tsd_set_options *o, tsd_report *rep)
{
  memset(rep, 0, sizeof *rep);
  rep->a = a;
  rep->b = b;
  rep->threshold = o->cmp.threshold;
  struct stat sa, sb;
  if (stat(a, &sa) != 0 || stat(b, &sb) != 0) {
    const char *missing = stat(a, &sa) != 0 ? a : b;
    snprintf(rep->failure, sizeof rep->failure, "%s: %s", missing, strerror(errno));
    rep->kind = "images";
    return 2;
  }
  if (S_ISDIR(sa.st_mode) != S_ISDIR(sb.st_mode)) {
    snprintf(rep->failure, sizeof rep->failure, "%s and %s: compare two files or two folders, not one of each", a, b);
    rep->kind = "images";
    return 2;
  }
  if (S_ISDIR(sa.st_mode)) {
    rep->kind = "folders";
    compare_folders(a, b, o, rep);
    return status_of(rep);
  }
  if (is_png(a) != 1 && is_png(b) != 1 && is_video_name(a) && is_video_name(b)) {
    rep->kind = "videos";
    compare_videos(a, b, o, rep);
    return status_of(rep);
  }
  rep->kind = "images";
  rep->pairs = ts_calloc(1, sizeof *rep->pairs);
  char name[8400];
  snprintf(name, sizeof name, "%s vs %s", a, b);
  if (!rep->pairs || !(rep->pairs[0].name = dup_str(name))) {
    snprintf(rep->failure, sizeof rep->failure, "out of memory");
    return 2;
  }
  rep->n = 1;
  tsd_pair *p = &rep->pairs[0];
  if (is_png(a) != 1 || is_png(b) != 1) {
    pair_error(p, "%s: not a PNG file", is_png(a) != 1 ? a : b);
    return status_of(rep);
  }
  buffers bf = { 0 };
  compare_files(o, a, b, p, o->diff_out, 1, 1, &bf);
  free_buffers(&bf);
  return status_of(rep);
}

void tsd_report_free(tsd_report *rep)
{
  for (int i = 0; i < rep->n; i++) {
    ts_free(rep->pairs[i].name);
    ts_free(rep->pairs[i].err);
  }
  ts_free(rep->pairs);
  rep->pairs = NULL;
  rep->n = 0;
}

/* taxisim diff: two PNG files, two folders of frames or two videos, compared by decoded pixels. */
#include <dirent.h>
#include <malloc.h>
#include <errno.h>
#include <math.h>
#include <pthread.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cjson/cJSON.h>

#include "cli.h"
#include "tsd_diff.h"
#include "tso_decode.h"
#include "tso_png.h"

void cli_diff_help(void)
{
  printf("usage: taxisim diff A B [options]\n"
         "\n"
         "Compares decoded pixels (never file bytes) of two PNG files, two folders of PNG frames\n"
         "(paired by file name; missing and extra frames are reported) or two videos (decoded\n"
         "frame by frame by ffmpeg). A pixel differs when its perceptual colour distance (YIQ, as\n"
         "in pixelmatch) exceeds the threshold.\n"
         "\n"
         "  --threshold T        0-1, the colour distance that counts as different (default 0.1)\n"
         "  --ignore-aa          differences on anti-aliased edges do not count (shown yellow)\n"
         "  --max-diff-pixels N  a pair passes with at most N differing pixels (default 0)\n"
         "  --max-diff-ratio R   a pair passes with at most this fraction of its pixels differing\n"
         "  --diff-out PATH      diff image: a file for two images, a folder for folders and videos\n"
         "                       (one image per differing pair); the reference in grey, differences\n"
         "                       red, anti-aliasing yellow, the bounding box outlined\n"
         "  --json               the report as JSON on standard output\n"
         "  --threads N          worker threads for folders (default: the number of CPUs)\n"
         "  --quiet              only the summary line\n"
         "\n"
         "Reported per pair: differing pixels (count and %%), the largest distance, PSNR, and the\n"
         "bounding box of the difference. Exit status: 0 within tolerance, 1 different (or frames\n"
         "missing or extra), 2 errors (unreadable file, not a PNG, different sizes, empty folder).\n");
}

typedef struct diff_args {
  const char *a, *b, *diff_out;
  tsd_options opt;
  long max_pixels;
  double max_ratio;          /* < 0: no ratio rule */
  int json, quiet, threads;
} diff_args;

typedef struct pair {
  char name[256];
  char a[4096], b[4096];
  int status;                /* 0 compared, 1 only in A (missing in B), 2 only in B (extra), -1 error */
  char err[8400];
  int w, h;
  tsd_result r;
  int pass;
} pair;

static int parse(int argc, char **argv, diff_args *d)
{
  memset(d, 0, sizeof *d);
  d->max_ratio = -1;
  int have_pixels = 0;
  for (int i = 1; i < argc; i++) {
    const char *o = argv[i];
    if (strcmp(o, "--ignore-aa") == 0) { d->opt.ignore_aa = 1; continue; }
    if (strcmp(o, "--json") == 0) { d->json = 1; continue; }
    if (strcmp(o, "--quiet") == 0 || strcmp(o, "-q") == 0) { d->quiet = 1; continue; }
    if (strcmp(o, "-h") == 0 || strcmp(o, "--help") == 0) { cli_diff_help(); exit(CLI_OK); }
    const int takes = strcmp(o, "--threshold") == 0 || strcmp(o, "--max-diff-pixels") == 0
                   || strcmp(o, "--max-diff-ratio") == 0 || strcmp(o, "--diff-out") == 0 || strcmp(o, "--threads") == 0;
    if (!takes && o[0] == '-' && o[1]) {
      fprintf(stderr, "taxisim diff: unknown option '%s'; see 'taxisim help diff'\n", o);
      return -1;
    }
    if (!takes) {
      if (!d->a) d->a = o;
      else if (!d->b) d->b = o;
      else {
        fprintf(stderr, "taxisim diff: two inputs only ('%s' is extra)\n", o);
        return -1;
      }
      continue;
    }
    if (i + 1 >= argc) {
      fprintf(stderr, "taxisim diff: option '%s' needs a value\n", o);
      return -1;
    }
    const char *v = argv[++i];
    if (strcmp(o, "--diff-out") == 0) {
      d->diff_out = v;
      continue;
    }
    char *end = NULL;
    errno = 0;
    const double x = strtod(v, &end);
    if (end == v || *end || errno || !isfinite(x)) {
      fprintf(stderr, "taxisim diff: %s %s: not a number\n", o, v);
      return -1;
    }
    if (strcmp(o, "--threshold") == 0) {
      if (x < 0 || x > 1) {
        fprintf(stderr, "taxisim diff: --threshold %s: must be from 0 to 1\n", v);
        return -1;
      }
      d->opt.threshold = x;
      d->opt.threshold_set = 1;
    } else if (strcmp(o, "--max-diff-pixels") == 0) {
      if (x < 0 || x != floor(x)) {
        fprintf(stderr, "taxisim diff: --max-diff-pixels %s: must be a whole number, 0 or more\n", v);
        return -1;
      }
      d->max_pixels = (long)x;
      have_pixels = 1;
    } else if (strcmp(o, "--max-diff-ratio") == 0) {
      if (x < 0 || x > 1) {
        fprintf(stderr, "taxisim diff: --max-diff-ratio %s: must be from 0 to 1\n", v);
        return -1;
      }
      d->max_ratio = x;
    } else {
      if (x < 1 || x > 64 || x != floor(x)) {
        fprintf(stderr, "taxisim diff: --threads %s: must be from 1 to 64\n", v);
        return -1;
      }
      d->threads = (int)x;
    }
  }
  if (!d->a || !d->b) {
    fprintf(stderr, "usage: taxisim diff A B [--threshold T] [--max-diff-pixels N] [--diff-out FILE]\n");
    return -1;
  }
  /* with only a ratio given, the pixel count is not limited */
  if (!have_pixels)
    d->max_pixels = d->max_ratio >= 0 ? -1 : 0;
  return 0;
}

static int passes(const diff_args *d, const tsd_result *r)
{
  return (d->max_pixels < 0 || r->diff_pixels <= d->max_pixels) && (d->max_ratio < 0 || r->diff_ratio <= d->max_ratio);
}

/* Compares two decoded images; writes the diff image to diff_path if not NULL. */
static void compare_images(const diff_args *d, const uint8_t *a, const uint8_t *b, int w, int h, pair *p,
                           const char *diff_path)
{
  uint8_t *img = diff_path ? malloc((size_t)w * h * 4) : NULL;
  if (diff_path && !img) {
    p->status = -1;
    snprintf(p->err, sizeof p->err, "%s: out of memory for the diff image", diff_path);
    return;
  }
  tsd_compare(a, b, w, h, &d->opt, &p->r, img);
  p->pass = passes(d, &p->r);
  p->w = w;
  p->h = h;
  if (img && (!p->pass || !d->diff_out || strcmp(diff_path, d->diff_out) == 0)) {
    char err[600];
    if (tso_png_write_topdown(diff_path, img, w, h, 6, err, sizeof err) != 0) {
      p->status = -1;
      snprintf(p->err, sizeof p->err, "%s", err);
    }
  }
  free(img);
}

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

typedef struct decode_job {
  const char *path;
  uint8_t *rgba;
  int w, h, rc;
  char err[600];
} decode_job;

static void *decode(void *arg)
{
  decode_job *j = arg;
  j->rc = tso_png_read(j->path, &j->rgba, &j->w, &j->h, j->err, sizeof j->err);
  return NULL;
}

static void compare_png_pair(const diff_args *d, pair *p, const char *diff_path, int parallel)
{
  if (is_png(p->a) == 0 || is_png(p->b) == 0) {
    p->status = -1;
    snprintf(p->err, sizeof p->err, "%s: not a PNG file", is_png(p->a) == 0 ? p->a : p->b);
    return;
  }
  /* a lone pair decodes its two images at once; folder workers already run in parallel */
  decode_job ja = { .path = p->a }, jb = { .path = p->b };
  pthread_t th;
  const int threaded = parallel && pthread_create(&th, NULL, decode, &jb) == 0;
  decode(&ja);
  if (threaded)
    pthread_join(th, NULL);
  else
    decode(&jb);
  uint8_t *a = ja.rgba, *b = jb.rgba;
  const int wa = ja.w, ha = ja.h, wb = jb.w, hb = jb.h;
  if (ja.rc != 0 || jb.rc != 0) {
    p->status = -1;
    snprintf(p->err, sizeof p->err, "%s", ja.rc != 0 ? ja.err : jb.err);
  } else if (wa != wb || ha != hb) {
    p->status = -1;
    snprintf(p->err, sizeof p->err, "different sizes: %s is %dx%d, %s is %dx%d", p->a, wa, ha, p->b, wb, hb);
  } else {
    compare_images(d, a, b, wa, ha, p, diff_path);
  }
  free(a);
  free(b);
}

typedef struct work {
  const diff_args *d;
  pair *pairs;
  int n, next;
  pthread_mutex_t mu;
} work;

static void *worker(void *arg)
{
  work *w = arg;
  for (;;) {
    pthread_mutex_lock(&w->mu);
    const int i = w->next++;
    pthread_mutex_unlock(&w->mu);
    if (i >= w->n)
      return NULL;
    pair *p = &w->pairs[i];
    if (p->status != 0)
      continue;
    char diff_path[4500];
    if (w->d->diff_out)
      snprintf(diff_path, sizeof diff_path, "%s/%s", w->d->diff_out, p->name);
    compare_png_pair(w->d, p, w->d->diff_out ? diff_path : NULL, 0);
  }
}

static int cmp_names(const void *x, const void *y) { return strcmp(*(char *const *)x, *(char *const *)y); }

/* Sorted PNG file names of a folder; -1 if unreadable. */
static int list_pngs(const char *dir, char ***out, char *err, size_t cap)
{
  DIR *dp = opendir(dir);
  if (!dp) {
    snprintf(err, cap, "%s: cannot read the folder: %s", dir, strerror(errno));
    return -1;
  }
  char **names = NULL;
  int n = 0, cap_n = 0;
  struct dirent *e;
  while ((e = readdir(dp))) {
    const size_t len = strlen(e->d_name);
    if (len < 5 || strcmp(e->d_name + len - 4, ".png") != 0 || e->d_name[0] == '.' || len >= 256)
      continue;
    if (n == cap_n) {
      cap_n = cap_n ? 2 * cap_n : 256;
      char **t = realloc(names, (size_t)cap_n * sizeof *t);
      if (!t)
        break;
      names = t;
    }
    if (!(names[n] = strdup(e->d_name)))
      break;
    n++;
  }
  const int complete = e == NULL;
  closedir(dp);
  if (!complete) { /* a partial list could let a comparison pass that never saw every frame */
    for (int k = 0; k < n; k++)
      free(names[k]);
    free(names);
    snprintf(err, cap, "%s: out of memory listing the folder", dir);
    return -1;
  }
  if (n > 0) /* qsort(NULL, 0, ...) is undefined (found by UBSan) */
    qsort(names, (size_t)n, sizeof *names, cmp_names);
  *out = names;
  return n;
}

static void report_pair(const diff_args *d, const pair *p)
{
  if (d->json || d->quiet)
    return;
  if (p->status == 1) {
    printf("%s: missing in %s\n", p->name, d->b);
    return;
  }
  if (p->status == 2) {
    printf("%s: extra in %s (not in %s)\n", p->name, d->b, d->a);
    return;
  }
  if (p->status < 0) {
    printf("%s: error: %s\n", p->name, p->err);
    return;
  }
  const tsd_result *r = &p->r;
  printf("%s: %ld of %ld pixels differ (%.3f %%)", p->name, r->diff_pixels, (long)p->w * p->h, 100 * r->diff_ratio);
  if (d->opt.ignore_aa)
    printf(", %ld anti-aliasing", r->aa_pixels);
  printf("; max distance %.3f; PSNR %.1f dB", r->max_distance, r->psnr_db);
  if (r->x0 >= 0)
    printf("; box x %d-%d, y %d-%d", r->x0, r->x1, r->y0, r->y1);
  printf(": %s\n", p->pass ? "same within tolerance" : "DIFFERENT");
}

static cJSON *pair_json(const pair *p)
{
  cJSON *o = cJSON_CreateObject();
  cJSON_AddStringToObject(o, "name", p->name);
  cJSON_AddStringToObject(o, "status", p->status == 1 ? "missing" : p->status == 2 ? "extra" : p->status < 0 ? "error"
                                                                                      : p->pass ? "pass" : "different");
  if (p->status < 0)
    cJSON_AddStringToObject(o, "error", p->err);
  if (p->status == 0) {
    cJSON_AddNumberToObject(o, "width", p->w);
    cJSON_AddNumberToObject(o, "height", p->h);
    cJSON_AddNumberToObject(o, "diff_pixels", (double)p->r.diff_pixels);
    cJSON_AddNumberToObject(o, "diff_ratio", p->r.diff_ratio);
    cJSON_AddNumberToObject(o, "aa_pixels", (double)p->r.aa_pixels);
    cJSON_AddNumberToObject(o, "max_distance", p->r.max_distance);
    cJSON_AddNumberToObject(o, "psnr_db", p->r.psnr_db);
    if (p->r.x0 >= 0) {
      const int box[4] = { p->r.x0, p->r.y0, p->r.x1, p->r.y1 };
      cJSON_AddItemToObject(o, "bbox", cJSON_CreateIntArray(box, 4));
    } else {
      cJSON_AddNullToObject(o, "bbox");
    }
  }
  return o;
}

/* Prints the report; returns the exit status. */
static int finish(const diff_args *d, pair *pairs, int n, const char *kind)
{
  int differ = 0, missing = 0, extra = 0, errors = 0;
  for (int i = 0; i < n; i++) {
    report_pair(d, &pairs[i]);
    const pair *p = &pairs[i];
    missing += p->status == 1;
    extra += p->status == 2;
    errors += p->status < 0;
    differ += p->status == 0 && !p->pass;
  }
  const int rc = errors ? CLI_USAGE : (differ || missing || extra) ? 1 : CLI_OK;
  if (d->json) {
    cJSON *root = cJSON_CreateObject();
    cJSON_AddStringToObject(root, "a", d->a);
    cJSON_AddStringToObject(root, "b", d->b);
    cJSON_AddStringToObject(root, "kind", kind);
    cJSON_AddNumberToObject(root, "threshold", d->opt.threshold_set || d->opt.threshold > 0 ? d->opt.threshold : 0.1);
    cJSON *arr = cJSON_AddArrayToObject(root, "pairs");
    for (int i = 0; i < n; i++)
      cJSON_AddItemToArray(arr, pair_json(&pairs[i]));
    cJSON *s = cJSON_AddObjectToObject(root, "summary");
    cJSON_AddNumberToObject(s, "pairs", n - missing - extra);
    cJSON_AddNumberToObject(s, "different", differ);
    cJSON_AddNumberToObject(s, "missing", missing);
    cJSON_AddNumberToObject(s, "extra", extra);
    cJSON_AddNumberToObject(s, "errors", errors);
    cJSON_AddStringToObject(s, "result", rc == 0 ? "pass" : rc == 1 ? "different" : "error");
    char *txt = cJSON_Print(root);
    printf("%s\n", txt);
    cJSON_free(txt);
    cJSON_Delete(root);
  } else if (strcmp(kind, "images") != 0 || d->quiet) {
    printf("%d pairs compared: %d differ, %d missing in B, %d extra in B%s%d errors: %s\n", n - missing - extra, differ,
           missing, extra, ", ", errors, rc == 0 ? "same within tolerance" : rc == 1 ? "DIFFERENT" : "ERROR");
  }
  for (int i = 0; i < n; i++)
    if (pairs[i].status < 0 && !d->json)
      fprintf(stderr, "taxisim diff: %s\n", pairs[i].err);
  return rc;
}

static int make_out_dir(const char *dir)
{
  if (mkdir(dir, 0777) != 0 && errno != EEXIST)
    return -1;
  return 0;
}

static void free_names(char **names, int n)
{
  for (int k = 0; k < n; k++)
    free(names[k]);
  free(names);
}

static int diff_folders(const diff_args *d)
{
  char err[600];
  char **na = NULL, **nb = NULL;
  int ka = list_pngs(d->a, &na, err, sizeof err), kb = -1, rc = CLI_USAGE;
  if (ka >= 0)
    kb = list_pngs(d->b, &nb, err, sizeof err);
  if (ka < 0 || kb < 0) {
    fprintf(stderr, "taxisim diff: %s\n", err);
    goto done;
  }
  if (ka == 0 || kb == 0) {
    fprintf(stderr, "taxisim diff: %s: no PNG files in the folder\n", ka == 0 ? d->a : d->b);
    goto done;
  }
  if (d->diff_out && make_out_dir(d->diff_out) != 0) {
    fprintf(stderr, "taxisim diff: %s: cannot create the folder: %s\n", d->diff_out, strerror(errno));
    goto done;
  }
  pair *pairs = calloc((size_t)(ka + kb), sizeof *pairs);
  if (!pairs) {
    fprintf(stderr, "taxisim diff: out of memory\n");
    goto done;
  }
  int n = 0, i = 0, j = 0;
  while (i < ka || j < kb) {   /* merge the two sorted name lists */
    const int c = i >= ka ? 1 : j >= kb ? -1 : strcmp(na[i], nb[j]);
    pair *p = &pairs[n++];
    const char *name = c <= 0 ? na[i] : nb[j];
    snprintf(p->name, sizeof p->name, "%s", name);
    snprintf(p->a, sizeof p->a, "%s/%s", d->a, name);
    snprintf(p->b, sizeof p->b, "%s/%s", d->b, name);
    p->status = c == 0 ? 0 : c < 0 ? 1 : 2;
    if (c <= 0) i++;
    if (c >= 0) j++;
  }
  work w = { d, pairs, n, 0, PTHREAD_MUTEX_INITIALIZER };
  int threads = d->threads > 0 ? d->threads : (int)sysconf(_SC_NPROCESSORS_ONLN);
  if (threads < 1) threads = 1;
  if (threads > 64) threads = 64;
  pthread_t th[64];
  int started = 0;
  for (int t = 0; t < threads; t++)
    started += pthread_create(&th[started], NULL, worker, &w) == 0;
  if (started == 0)
    worker(&w);
  for (int t = 0; t < started; t++)
    pthread_join(th[t], NULL);
  rc = finish(d, pairs, n, "folders");
  free(pairs);
done:
  if (ka > 0 || na)
    free_names(na, ka > 0 ? ka : 0);
  if (kb > 0 || nb)
    free_names(nb, kb > 0 ? kb : 0);
  return rc;
}

/* Closes a decoder (ending and reaping its ffmpeg); the first failure is kept in err. */
static void close_decoder(tso_decoder *v, int *failed, char *err, size_t cap)
{
  char why[600];
  if (v && tso_decode_close(v, why, sizeof why) != 0 && !*failed) {
    snprintf(err, cap, "%s", why);
    *failed = 1;
  }
}

/* Two videos frame by frame. Every path closes both decoders (no ffmpeg left unreaped), and a
 * comparison that could not see every frame is an error, never a pass. */
static int diff_videos(const diff_args *d)
{
  char err[800] = "";
  int failed = 0, wa = 0, ha = 0, wb = 0, hb = 0, n = 0, cap = 0;
  uint8_t *fa = NULL, *fb = NULL;
  pair *pairs = NULL;
  tso_decoder *va = tso_decode_open(d->a, &wa, &ha, err, sizeof err), *vb = NULL;
  if (!va)
    failed = 1;
  if (!failed && !(vb = tso_decode_open(d->b, &wb, &hb, err, sizeof err)))
    failed = 1;
  if (!failed && (wa != wb || ha != hb)) {
    snprintf(err, sizeof err, "different sizes: %s is %dx%d, %s is %dx%d", d->a, wa, ha, d->b, wb, hb);
    failed = 1;
  }
  if (!failed && d->diff_out && make_out_dir(d->diff_out) != 0) {
    snprintf(err, sizeof err, "%s: cannot create the folder: %s", d->diff_out, strerror(errno));
    failed = 1;
  }
  if (!failed) {
    fa = malloc((size_t)wa * ha * 4);
    fb = malloc((size_t)wa * ha * 4);
    if (!fa || !fb) {
      snprintf(err, sizeof err, "out of memory for two %dx%d frames", wa, ha);
      failed = 1;
    }
  }
  for (long k = 0; !failed; k++) {
    const int ra = tso_decode_next(va, fa), rb = tso_decode_next(vb, fb);
    if (ra < 0 || rb < 0) {
      snprintf(err, sizeof err, "%s: frame %ld is cut short (a truncated video?)", ra < 0 ? d->a : d->b, k);
      failed = 1;
      break;
    }
    if (ra == 0 && rb == 0)
      break;
    if (n == cap) {
      const int grown = cap ? 2 * cap : 256;
      pair *t = realloc(pairs, (size_t)grown * sizeof *t);
      if (!t) {
        snprintf(err, sizeof err, "out of memory after %ld frames", k);
        failed = 1;
        break;
      }
      pairs = t;
      cap = grown;
    }
    pair *p = &pairs[n++];
    memset(p, 0, sizeof *p);
    snprintf(p->name, sizeof p->name, "frame_%06ld", k);
    snprintf(p->a, sizeof p->a, "%s", d->a);
    snprintf(p->b, sizeof p->b, "%s", d->b);
    if (ra == 0 || rb == 0) {
      p->status = ra > 0 ? 1 : 2;   /* a frame only A has is missing in B */
      continue;
    }
    char diff_path[4500];
    if (d->diff_out)
      snprintf(diff_path, sizeof diff_path, "%s/frame_%06ld.png", d->diff_out, k);
    compare_images(d, fa, fb, wa, ha, p, d->diff_out ? diff_path : NULL);
  }
  close_decoder(va, &failed, err, sizeof err);
  close_decoder(vb, &failed, err, sizeof err);
  int rc = CLI_USAGE;
  if (failed)
    fprintf(stderr, "taxisim diff: %s\n", err);
  else
    rc = finish(d, pairs, n, "videos");
  free(fa);
  free(fb);
  free(pairs);
  return rc;
}

int cli_diff(int argc, char **argv)
{
  diff_args d;
  if (parse(argc, argv, &d) != 0)
    return CLI_USAGE;
  /* frames are megabytes: keep freed buffers in the heap for the next pair, instead of handing
   * them back to the kernel and faulting fresh pages in again (glibc) */
  mallopt(M_MMAP_THRESHOLD, 256 << 20);
  mallopt(M_TRIM_THRESHOLD, 512 << 20);
  struct stat sa, sb;
  if (stat(d.a, &sa) != 0 || stat(d.b, &sb) != 0) {
    const char *missing = stat(d.a, &sa) != 0 ? d.a : d.b;
    fprintf(stderr, "taxisim diff: %s: %s\n", missing, strerror(errno));
    return CLI_USAGE;
  }
  if (S_ISDIR(sa.st_mode) != S_ISDIR(sb.st_mode)) {
    fprintf(stderr, "taxisim diff: %s and %s: compare two files or two folders, not one of each\n", d.a, d.b);
    return CLI_USAGE;
  }
  if (S_ISDIR(sa.st_mode))
    return diff_folders(&d);
  if (is_png(d.a) != 1 && is_png(d.b) != 1 && is_video_name(d.a) && is_video_name(d.b))
    return diff_videos(&d);
  pair p;
  memset(&p, 0, sizeof p);
  snprintf(p.name, sizeof p.name, "%s vs %s", d.a, d.b);
  snprintf(p.a, sizeof p.a, "%s", d.a);
  snprintf(p.b, sizeof p.b, "%s", d.b);
  compare_png_pair(&d, &p, d.diff_out, 1);
  if (p.status < 0) {
    fprintf(stderr, "taxisim diff: %s\n", p.err);
    return CLI_USAGE;
  }
  return finish(&d, &p, 1, "images");
}

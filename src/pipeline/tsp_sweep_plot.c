#include "tsp_sweep_plot.h"

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "ts_alloc.h"
#include "tso_png.h"
#include "tsp_run.h"
#include "tsr_renderer.h"
#include "tsv_heatmap.h"
#include "tsv_plot.h"

#define MAX_POINTS 4096

void tsp_table_free(tsp_table *t)
{
  ts_free(t->cell);
  ts_free(t->head);
  ts_free(t->text);
  memset(t, 0, sizeof *t);
}

/* splits buf in place into fields; returns the count, or -1 when out of memory */
static long split(char *buf, char ***out, long *lines, int *ncols)
{
  long cap = 1024, n = 0;
  char **f = ts_malloc((size_t)cap * sizeof *f);
  char *r = buf, *w = buf;
  int col = 0;
  *lines = 0;
  *ncols = 0;
  while (f && *r) {
    if (n == cap) {
      char **g = ts_realloc(f, (size_t)(cap *= 2) * sizeof *f);
      if (!g) { ts_free(f); return -1; }
      f = g;
    }
    f[n++] = w;
    col++;
    if (*r == '"') {
      r++;
      while (*r) {
        if (*r == '"') {
          if (r[1] != '"') {
            r++;                /* the closing quote */
            break;
          }
          r++;                  /* "" is one quote */
        }
        *w++ = *r++;
      }
    } else {
      while (*r && *r != ',' && *r != '\n' && *r != '\r')
        *w++ = *r++;
    }
    const char sep = *r;
    *w++ = '\0';
    if (sep == ',') {
      r++;
    } else {
      /* sep was read before the terminator overwrote it (w may equal r) */
      if (sep == '\r') {
        r++;
        if (*r == '\n')
          r++;
      } else if (sep == '\n') {
        r++;
      }
      if (*lines == 0)
        *ncols = col;
      (*lines)++;
      col = 0;
    }
  }
  if (!f)
    return -1;
  *out = f;
  return n;
}

int tsp_table_load(const char *path, tsp_table *t, char *err, size_t cap)
{
  memset(t, 0, sizeof *t);
  FILE *fp = fopen(path, "rb");
  if (!fp) {
    snprintf(err, cap, "%s: cannot open: %s", path, strerror(errno));
    return -1;
  }
  size_t n = 0, room = 65536;
  char *buf = ts_malloc(room + 1);
  while (buf) {
    n += fread(buf + n, 1, room - n, fp);
    if (n < room)
      break;
    char *g = ts_realloc(buf, 2 * room + 1);
    if (!g) { ts_free(buf); buf = NULL; break; }
    buf = g;
    room *= 2;
  }
  fclose(fp);
  if (!buf) {
    snprintf(err, cap, "%s: out of memory", path);
    return -1;
  }
  buf[n] = '\0';
  t->text = buf;
  char **f = NULL;
  long lines = 0;
  int ncols = 0;
  const long nf = split(buf, &f, &lines, &ncols);
  if (nf < 0) {
    snprintf(err, cap, "%s: out of memory", path);
    tsp_table_free(t);
    return -1;
  }
  if (lines < 1 || ncols < 2 || nf != lines * ncols || strcmp(f[0], "case") != 0) {
    ts_free(f);
    snprintf(err, cap, "%s: not a sweep's results.csv (a header starting with case, the same number of fields on "
             "every line)", path);
    tsp_table_free(t);
    return -1;
  }
  t->ncols = ncols;
  t->nrows = lines - 1;
  t->head = f;                 /* the header is the first row of fields */
  t->cell = NULL;
  t->cell = ts_malloc((size_t)(nf - ncols + 1) * sizeof *t->cell);
  if (!t->cell) {
    snprintf(err, cap, "%s: out of memory", path);
    tsp_table_free(t);
    return -1;
  }
  memcpy(t->cell, f + ncols, (size_t)(nf - ncols) * sizeof *t->cell);
  return 0;
}

int tsp_table_column(const tsp_table *t, const char *key)
{
  const size_t n = strlen(key);
  for (int c = 0; c < t->ncols; c++)
    if (strcmp(t->head[c], key) == 0)
      return c;
  for (int c = 0; c < t->ncols; c++)
    if (strncmp(t->head[c], key, n) == 0 && t->head[c][n] == '_' && !strchr(t->head[c] + n + 1, '.'))
      return c;
  return -1;
}

static int cmp(const void *a, const void *b)
{
  const double x = *(const double *)a, y = *(const double *)b;
  return x < y ? -1 : x > y;
}

static int number(const char *s, double *v)
{
  char *end = NULL;
  if (!s[0])
    return 0;
  *v = strtod(s, &end);
  return *end == '\0' ? 1 : -1;
}

/* rows usable for metric mc: no error and a number */
static int usable(const tsp_table *t, long r, int mc, double *v)
{
  const char *e = t->cell[r * t->ncols + t->ncols - 1];
  return e[0] == '\0' ? number(t->cell[r * t->ncols + mc], v) : 0;
}

static double percentile(const double *v, long k, double p)
{
  const double h = (double)(k - 1) * p;
  const long i = (long)floor(h);
  return i + 1 < k ? v[i] + (h - (double)i) * (v[i + 1] - v[i]) : v[k - 1];
}

int tsp_sweep_spread(const tsp_table *t, int xc, int mc, double *x, double *lo, double *mid, double *hi, double *p05,
                     double *p95, int cap, int *flag, long *count)
{
  *flag = 1;
  *count = 0;
  int nx = 0;
  for (long r = 0; r < t->nrows; r++) {
    double v, xv;
    const int u = usable(t, r, mc, &v);
    if (u < 0)
      return -1;
    if (u == 0 || number(t->cell[r * t->ncols + xc], &xv) != 1)
      continue;
    *flag &= v == 0 || v == 1;
    int seen = 0;
    for (int i = 0; i < nx && !seen; i++)
      seen = x[i] == xv;
    if (!seen && nx < cap)
      x[nx++] = xv;
  }
  qsort(x, (size_t)nx, sizeof *x, cmp);
  double *vals = ts_malloc((size_t)(t->nrows + 1) * sizeof *vals);
  if (!vals)
    return -1;
  for (int i = 0; i < nx; i++) {
    long k = 0;
    for (long r = 0; r < t->nrows; r++) {
      double v, xv;
      if (usable(t, r, mc, &v) == 1 && number(t->cell[r * t->ncols + xc], &xv) == 1 && xv == x[i])
        vals[k++] = v;
    }
    qsort(vals, (size_t)k, sizeof *vals, cmp);
    if (k > *count)
      *count = k;
    if (*flag) {
      double s = 0;
      for (long j = 0; j < k; j++)
        s += vals[j];
      lo[i] = mid[i] = hi[i] = s / (double)k;
      if (p05)
        p05[i] = p95[i] = lo[i];
    } else {
      lo[i] = vals[0];
      hi[i] = vals[k - 1];
      mid[i] = k % 2 ? vals[k / 2] : 0.5 * (vals[k / 2 - 1] + vals[k / 2]);
      if (p05) {
        p05[i] = percentile(vals, k, 0.05);
        p95[i] = percentile(vals, k, 0.95);
      }
    }
  }
  ts_free(vals);
  return nx;
}

static int render(const tsv_scene *sc, const tsp_sweep_plot_options *o, char *err, size_t cap)
{
  if (o->dir && tsp_make_dir(o->dir, err, cap) != 0)
    return -1;
  uint8_t *rgba = ts_malloc((size_t)o->w * o->h * 4);
  tsr_options ro = { o->w, o->h, o->backend, 0, 0 };
  tsr_renderer *r = rgba ? tsr_renderer_create(&ro, err, cap) : NULL;
  int rc = -1;
  if (!rgba)
    snprintf(err, cap, "out of memory for a %dx%d figure", o->w, o->h);
  else if (r && tsr_renderer_draw(r, sc, rgba, err, cap) == 0 && tso_png_write(o->png, rgba, o->w, o->h, 9, NULL, 0, err, cap) == 0)
    rc = 0;
  tsr_renderer_destroy(r);
  ts_free(rgba);
  return rc;
}

static int heatmap(const tsp_table *t, int xc, int yc, int mc, const tsp_sweep_plot_options *o, tsv_scene *sc,
                   char *err, size_t cap)
{
  static double xs[MAX_POINTS], ys[MAX_POINTS], a[MAX_POINTS], b[MAX_POINTS], c[MAX_POINTS];
  int fx = 0, fy = 0;
  long most = 0;
  const int nx = tsp_sweep_spread(t, xc, mc, xs, a, b, c, NULL, NULL, MAX_POINTS, &fx, &most);
  const int ny = tsp_sweep_spread(t, yc, mc, ys, a, b, c, NULL, NULL, MAX_POINTS, &fy, &most);
  if (nx < 1 || ny < 1) {
    snprintf(err, cap, "nothing to plot: no case without an error has numbers in %s, %s and %s", o->x, o->y, o->metric);
    return -2;
  }
  double *z = ts_malloc((size_t)nx * ny * sizeof *z), *v = ts_malloc((size_t)(t->nrows + 1) * sizeof *v);
  if (!z || !v) {
    ts_free(z);
    ts_free(v);
    snprintf(err, cap, "out of memory");
    return -1;
  }
  for (int j = 0; j < ny; j++)
    for (int i = 0; i < nx; i++) {
      long k = 0;
      for (long r = 0; r < t->nrows; r++) {
        double m, xv, yv;
        if (usable(t, r, mc, &m) == 1 && number(t->cell[r * t->ncols + xc], &xv) == 1
            && number(t->cell[r * t->ncols + yc], &yv) == 1 && xv == xs[i] && yv == ys[j])
          v[k++] = m;
      }
      qsort(v, (size_t)k, sizeof *v, cmp);
      double s = 0;
      for (long q = 0; q < k; q++)
        s += v[q];
      z[j * nx + i] = k == 0 ? NAN : fx ? s / (double)k : k % 2 ? v[k / 2] : 0.5 * (v[k / 2 - 1] + v[k / 2]);
    }
  char title[320], zl[200];
  snprintf(title, sizeof title, "%s %s", fx ? "probability of" : "median", t->head[mc]);
  snprintf(zl, sizeof zl, "%s", fx ? "P" : t->head[mc]);
  const tsv_heatmap hm = { title, t->head[xc], t->head[yc], zl, nx, ny, xs, ys, z };
  tsv_heatmap_build(sc, &hm, o->w, o->h);
  ts_free(v);
  const int rc = render(sc, o, err, cap);
  ts_free(z);
  return rc;
}

int tsp_sweep_plot(const tsp_table *t, const tsp_sweep_plot_options *o, char *err, size_t cap)
{
  const char *keys[3] = { o->x, o->y, o->metric };
  int col[3] = { -1, -1, -1 };
  for (int i = 0; i < 3; i++) {
    if (!keys[i])
      continue;
    if ((col[i] = tsp_table_column(t, keys[i])) <= 0 || col[i] == t->ncols - 1) {
      char names[1024] = "";
      for (int c = 1; c < t->ncols - 1; c++) {
        const size_t n = strlen(names);
        snprintf(names + n, sizeof names - n, "%s%s", n ? ", " : "", t->head[c]);
      }
      snprintf(err, cap, "%s %s: no such column; columns: %s", i == 0 ? "--x" : i == 1 ? "--y" : "--metric", keys[i],
               names);
      return -2;
    }
  }
  tsv_scene sc;
  tsv_scene_init(&sc);
  int rc;
  if (o->y) {
    rc = heatmap(t, col[0], col[1], col[2], o, &sc, err, cap);
  } else {
    static double x[MAX_POINTS], lo[MAX_POINTS], mid[MAX_POINTS], hi[MAX_POINTS], q05[MAX_POINTS], q95[MAX_POINTS];
    int flag = 0;
    long most = 0;
    const int n = tsp_sweep_spread(t, col[0], col[2], x, lo, mid, hi, q05, q95, MAX_POINTS, &flag, &most);
    if (n < 1) {
      snprintf(err, cap, n < 0 ? "--metric %s: not a number in every row" :
               "nothing to plot: no case without an error has numbers in %s and %s", o->metric, o->x);
      rc = -2;
    } else {
      char title[320];
      snprintf(title, sizeof title, "%s %s against %s", flag ? "probability of" : "spread of", t->head[col[2]],
               t->head[col[0]]);
      tsv_plot p = { title, t->head[col[0]], flag ? "P" : t->head[col[2]], { { 0 } }, 0, 0 };
      if (flag) {
        p.s[p.ns++] = (tsv_series){ x, mid, n, 0x1f77b4ffu, "probability (mean of the flag)" };
      } else {
        p.s[p.ns++] = (tsv_series){ x, hi, n, 0xd62728ffu, "max" };
        if (most >= 20)
          p.s[p.ns++] = (tsv_series){ x, q95, n, 0xff9f80ffu, "95th percentile" };
        p.s[p.ns++] = (tsv_series){ x, mid, n, 0x202428ffu, "median" };
        if (most >= 20)
          p.s[p.ns++] = (tsv_series){ x, q05, n, 0x8fc4e8ffu, "5th percentile" };
        p.s[p.ns++] = (tsv_series){ x, lo, n, 0x1f77b4ffu, "min" };
      }
      tsv_plot_build(&sc, &p, o->w, o->h);
      rc = render(&sc, o, err, cap);
    }
  }
  tsv_scene_free(&sc);
  return rc;
}

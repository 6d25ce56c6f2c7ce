#include "tsp_sweep_plot.h"

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "ts_alloc.h"
#include "tso_png.h"
#include "tsp_results.h"
#include "tsp_run.h"
#include "tsr_renderer.h"
#include "tsv_charts.h"
#include "tsv_heatmap.h"
#include "tsv_plot.h"

#define MAX_POINTS 4096

/* --- statistics ---------------------------------------------------------------------------------- */

static int cmp_double(const void *a, const void *b)
{
  const double x = *(const double *)a, y = *(const double *)b;
  return (x > y) - (x < y);
}

/* type 7: h = (n - 1) p, between the order statistics floor(h) and floor(h) + 1 */
static double quantile(const double *sorted, int n, double p)
{
  const double h = (n - 1) * p;
  const int i = (int)floor(h);
  return i + 1 < n ? sorted[i] + (h - i) * (sorted[i + 1] - sorted[i]) : sorted[n - 1];
}

typedef struct row_ref {
  double x, y, z;
} row_ref;

static int cmp_row(const void *a, const void *b)
{
  const row_ref *p = a, *q = b;
  if (p->x != q->x)
    return (p->x > q->x) - (p->x < q->x);
  if (p->y != q->y)
    return (p->y > q->y) - (p->y < q->y);
  return (p->z > q->z) - (p->z < q->z);
}

int tsp_sweep_points(const double *x, const double *y, const double *z, int n, int flag, tsp_sweep_point *out, int cap)
{
  row_ref *r = ts_malloc((size_t)(n > 0 ? n : 1) * sizeof *r);
  double *zs = ts_malloc((size_t)(n > 0 ? n : 1) * sizeof *zs);
  if (!r || !zs) {
    ts_free(r);
    ts_free(zs);
    return -1;
  }
  for (int i = 0; i < n; i++)
    r[i] = (row_ref){ x[i], y ? y[i] : 0.0, z[i] };
  qsort(r, (size_t)n, sizeof *r, cmp_row); /* groups, each sorted by z */
  int np = 0;
  for (int i = 0; i < n && np < cap;) {
    int j = i;
    double sum = 0;
    while (j < n && r[j].x == r[i].x && r[j].y == r[i].y) {
      zs[j - i] = r[j].z;
      sum += r[j].z;
      j++;
    }
    const int m = j - i;
    tsp_sweep_point *p = &out[np++];
    *p = (tsp_sweep_point){ r[i].x, r[i].y, m, zs[0], quantile(zs, m, 0.1), quantile(zs, m, 0.5),
                            quantile(zs, m, 0.9), zs[m - 1], sum / m, NAN, NAN };
    if (flag) { /* Wilson score interval, z = 1.96: sound at 0 and 1 and for few runs */
      const double k = 1.959963984540054, ph = p->mean, d = 1 + k * k / m;
      const double c = (ph + k * k / (2.0 * m)) / d, hw = k * sqrt(ph * (1 - ph) / m + k * k / (4.0 * m * m)) / d;
      p->lo95 = fmax(0.0, c - hw);
      p->hi95 = fmin(1.0, c + hw);
    }
    i = j;
  }
  ts_free(r);
  ts_free(zs);
  return np;
}

static int number(const char *s, double *v)
{
  char *end;
  errno = 0;
  *v = strtod(s, &end);
  return s[0] != '\0' && *end == '\0' && errno == 0 && isfinite(*v);
}

/* An axis of text values (a runway condition, a technique): each distinct text a category, in the
 * order the cases first give it (the plan's order). */
#define MAX_NAMES 512
typedef struct axis_names {
  int text;                   /* 1: the column holds a value that is not a number */
  int n;
  const char *name[MAX_NAMES];
} axis_names;

/* the category index of s, added if new; -1 when there are too many */
static int category(axis_names *a, const char *s)
{
  for (int i = 0; i < a->n; i++)
    if (strcmp(a->name[i], s) == 0)
      return i;
  if (a->n == MAX_NAMES)
    return -1;
  a->name[a->n] = s;
  return a->n++;
}

/* --- the figure ---------------------------------------------------------------------------------- */

static int render(const tsv_scene *scene, const char *path, int w, int h, tsr_backend backend, char *err, size_t cap)
{
  uint8_t *rgba = ts_malloc((size_t)w * h * 4);
  if (!rgba) {
    snprintf(err, cap, "out of memory for a %dx%d figure", w, h);
    return -1;
  }
  tsr_options ro = { w, h, backend, 0, 0 };
  tsr_renderer *r = tsr_renderer_create(&ro, err, cap);
  int rc = r && tsr_renderer_draw(r, scene, rgba, err, cap) == 0 && tso_png_write(path, rgba, w, h, 9, NULL, 0, err, cap) == 0
             ? 0
             : -1;
  tsr_renderer_destroy(r);
  ts_free(rgba);
  return rc;
}

static void file_name(char *buf, size_t cap, const tsp_sweep_plot_options *o, const char *dir)
{
  char stem[512];
  snprintf(stem, sizeof stem, "%s_by_%s%s%s", o->metric, o->x, o->y ? "_and_" : "", o->y ? o->y : "");
  for (char *c = stem; *c; c++)
    if (!((*c >= 'a' && *c <= 'z') || (*c >= 'A' && *c <= 'Z') || (*c >= '0' && *c <= '9') || *c == '.' || *c == '-'))
      *c = '_';
  snprintf(buf, cap, "%s/%s.png", dir, stem);
}

/* distinct values of v (sorted in place), as axis values */
static int distinct(double *v, int n)
{
  qsort(v, (size_t)n, sizeof *v, cmp_double);
  int m = 0;
  for (int i = 0; i < n; i++)
    if (m == 0 || v[i] != v[m - 1])
      v[m++] = v[i];
  return m;
}

static int figure(const tsp_sweep_plot_options *o, const tsp_sweep_point *pt, int np, int flag, const char *xname,
                  const char *yname, const char *zname, const axis_names *ax, const axis_names *ay, const char *path,
                  char *err, size_t cap)
{
  const int heat = o->y || ax->text; /* text along x alone: a heat map of one row */
  const int w = o->width > 0 ? o->width : 1600, h = o->height > 0 ? o->height : 1000;
  tsv_scene scene;
  tsv_scene_init(&scene);
  const double pc = flag ? 100.0 : 1.0;
  char title[600], zlabel[300];
  int minn = pt[0].n, maxn = pt[0].n;
  for (int i = 1; i < np; i++) {
    minn = pt[i].n < minn ? pt[i].n : minn;
    maxn = pt[i].n > maxn ? pt[i].n : maxn;
  }
  char runs[64];
  if (minn == maxn)
    snprintf(runs, sizeof runs, "%d run%s a point", minn, minn == 1 ? "" : "s");
  else
    snprintf(runs, sizeof runs, "%d to %d runs a point", minn, maxn);
  snprintf(zlabel, sizeof zlabel, flag ? "P(%s) [%%]" : "%s", zname);
  int rc = 0;
  double *buf = ts_malloc((size_t)np * 8 * sizeof *buf);
  if (!buf) {
    snprintf(err, cap, "out of memory");
    return -1;
  }
  if (!heat) {
    double *xs = buf, *med = buf + np, *lo = buf + 2 * np, *hi = buf + 3 * np, *p10 = buf + 4 * np, *p90 = buf + 5 * np;
    for (int i = 0; i < np; i++) {
      xs[i] = pt[i].x;
      med[i] = pc * (flag ? pt[i].mean : pt[i].median);
      lo[i] = pc * (flag ? pt[i].lo95 : pt[i].min);
      hi[i] = pc * (flag ? pt[i].hi95 : pt[i].max);
      p10[i] = pt[i].p10;
      p90[i] = pt[i].p90;
    }
    snprintf(title, sizeof title, flag ? "probability of %s, %s" : "%s, %s", zname, runs);
    tsv_plot p = { .title = title, .xlabel = xname, .ylabel = zlabel, .ns = 1, .markers = 1 };
    p.s[0] = (tsv_series){ xs, med, np, tsv_compare_color(0), flag ? "probability" : maxn > 1 ? "median" : NULL };
    if (maxn > 1) {
      p.b[p.nb++] = (tsv_band){ xs, lo, hi, np, 0x4c8bf540u, flag ? "95 % interval (Wilson)" : "min to max" };
      if (!flag && minn >= 10)
        p.b[p.nb++] = (tsv_band){ xs, p10, p90, np, 0x4c8bf560u, "10th to 90th percentile" };
    }
    tsv_plot_build(&scene, &p, w, h);
  } else {
    double *xs = buf, *ys = buf + np;
    for (int i = 0; i < np; i++) {
      xs[i] = pt[i].x;
      ys[i] = pt[i].y;
    }
    const int nx = distinct(xs, np), ny = distinct(ys, np);
    double *z = ts_malloc((size_t)nx * ny * sizeof *z);
    if (!z || nx > 512 || ny > 512) {
      snprintf(err, cap, z ? "%d x %d cells: a heat map takes at most 512 values an axis" : "out of memory", nx, ny);
      ts_free(z);
      ts_free(buf);
      return z ? -2 : -1;
    }
    for (int k = 0; k < nx * ny; k++)
      z[k] = NAN;
    for (int i = 0; i < np; i++) {
      const double *xi = bsearch(&pt[i].x, xs, (size_t)nx, sizeof *xs, cmp_double);
      const double *yj = bsearch(&pt[i].y, ys, (size_t)ny, sizeof *ys, cmp_double);
      z[(yj - ys) * nx + (xi - xs)] = pc * (flag ? pt[i].mean : pt[i].median);
    }
    snprintf(title, sizeof title, "%s%s, %s", flag ? "probability of " : maxn > 1 ? "median of " : "", zname, runs);
    tsv_heatmap m = { .title = title, .xlabel = xname, .ylabel = yname, .zlabel = zlabel, .x = xs, .y = ys,
                      .nx = nx, .ny = ny, .z = z, .zmin = flag ? 0 : 1, .zmax = flag ? 100 : 0 };
    static const char *const no_name[1] = { "" };
    const char *xn[MAX_NAMES], *yn[MAX_NAMES];
    if (ax->text) { /* the cells' values are category indices, increasing */
      for (int i = 0; i < nx; i++)
        xn[i] = ax->name[(int)xs[i]];
      m.xnames = xn;
    }
    if (ay->text) {
      for (int j = 0; j < ny; j++)
        yn[j] = ay->name[(int)ys[j]];
      m.ynames = yn;
    } else if (!o->y) {
      m.ynames = no_name;
    }
    tsv_heatmap_build(&scene, &m, w, h);
    ts_free(z);
  }
  ts_free(buf);
  if (tsv_scene_failed(&scene)) {
    snprintf(err, cap, "out of memory building the figure");
    rc = -1;
  }
  if (rc == 0)
    rc = render(&scene, path, w, h, o->backend, err, cap);
  tsv_scene_free(&scene);
  return rc;
}

int tsp_sweep_plot(const tsp_sweep_plot_options *o, char *path, size_t pcap, tsp_sweep_plot_counts *counts, char *err,
                   size_t cap)
{
  *counts = (tsp_sweep_plot_counts){ 0, 0 };
  long *left_out = &counts->left_out;
  tsp_results t;
  int rc = tsp_results_read(&t, o->results, err, cap);
  if (rc != 0) {
    tsp_results_free(&t);
    return rc;
  }
  const int cx = tsp_results_column(&t, o->x, o->results, "--x", err, cap);
  const int cy = cx >= 0 && o->y ? tsp_results_column(&t, o->y, o->results, "--y", err, cap) : -1;
  const int cz = cx >= 0 && (cy >= 0 || !o->y) ? tsp_results_column(&t, o->metric, o->results, "--metric", err, cap) : -1;
  int ce = -1;
  for (int c = 0; c < t.cols; c++)
    if (strcmp(t.cell[c], "error") == 0)
      ce = c;
  if (cx < 0 || (o->y && cy < 0) || cz < 0) {
    tsp_results_free(&t);
    return -2;
  }
  const long nrows = t.rows - 1;
  double *v = ts_malloc((size_t)(nrows > 0 ? nrows : 1) * 3 * sizeof *v);
  tsp_sweep_point *pt = ts_malloc(MAX_POINTS * sizeof *pt);
  if (!v || !pt) {
    snprintf(err, cap, "out of memory");
    rc = -1;
  }
  int n = 0, flag = 1;
  static axis_names ax, ay; /* pointers into t, only while this call runs */
  memset(&ax, 0, sizeof ax);
  memset(&ay, 0, sizeof ay);
  for (long r = 1; r <= nrows; r++) { /* an axis holding any text is an axis of categories */
    char **row = t.cell + r * t.cols;
    double d;
    if ((ce >= 0 && row[ce][0] != '\0') || row[cz][0] == '\0')
      continue;
    ax.text |= !number(row[cx], &d);
    ay.text |= o->y && !number(row[cy], &d);
  }
  for (long r = 1; r <= nrows && rc == 0; r++) {
    char **row = t.cell + r * t.cols;
    if (ce >= 0 && row[ce][0] != '\0') {
      (*left_out)++;
      continue;
    }
    double x = 0, y = 0, z;
    if (row[cz][0] == '\0') { /* a metric the case did not produce (no stop, say): left out too */
      (*left_out)++;
      continue;
    }
    if (ax.text)
      x = category(&ax, row[cx]);
    if (ay.text)
      y = category(&ay, row[cy]);
    if (x < 0 || y < 0) {
      snprintf(err, cap, "%s: more than %d different texts in %s; a heat map takes at most %d values an axis",
               o->results, MAX_NAMES, t.cell[x < 0 ? cx : cy], MAX_NAMES);
      rc = -2;
      break;
    }
    const int bad = !ax.text && !number(row[cx], &x)               ? cx
                    : (o->y && !ay.text && !number(row[cy], &y)) ? cy
                    : !number(row[cz], &z)                       ? cz
                                                                 : -1;
    if (bad >= 0) {
      snprintf(err, cap, "%s:%ld: %s = '%.40s' is not a number; plot --sweep takes numeric columns", o->results,
               r + 1, t.cell[bad], row[bad]);
      rc = -2;
      break;
    }
    v[3 * n] = x;
    v[3 * n + 1] = y;
    v[3 * n + 2] = z;
    flag &= z == 0.0 || z == 1.0;
    n++;
  }
  if (rc == 0 && n == 0) {
    snprintf(err, cap, "%s: no case with a value of %s to plot (%ld left out with an error or no value)", o->results,
             t.cell[cz], *left_out);
    rc = -2;
  }
  counts->plotted = n;
  int np = 0;
  if (rc == 0) {
    double *xs = ts_malloc((size_t)n * 3 * sizeof *xs);
    if (!xs) {
      snprintf(err, cap, "out of memory");
      rc = -1;
    } else {
      double *ys = xs + n, *zs = xs + 2 * n;
      for (int i = 0; i < n; i++) {
        xs[i] = v[3 * i];
        ys[i] = v[3 * i + 1];
        zs[i] = v[3 * i + 2];
      }
      np = tsp_sweep_points(xs, o->y ? ys : NULL, zs, n, flag, pt, MAX_POINTS);
      ts_free(xs);
      if (np < 0) {
        snprintf(err, cap, "out of memory");
        rc = -1;
      } else if (np == MAX_POINTS) {
        snprintf(err, cap, "%s: more than %d distinct points; plot fewer axis values", o->results, MAX_POINTS - 1);
        rc = -2;
      }
    }
  }
  if (rc == 0) {
    char dir[4096];
    if (o->out_dir) {
      snprintf(dir, sizeof dir, "%s", o->out_dir);
    } else {
      snprintf(dir, sizeof dir, "%s", o->results);
      char *slash = strrchr(dir, '/');
      if (slash)
        *slash = '\0';
      else
        snprintf(dir, sizeof dir, ".");
    }
    file_name(path, pcap, o, dir);
    rc = tsp_make_dir(dir, err, cap);
    if (rc == 0)
      rc = figure(o, pt, np, flag, t.cell[cx], o->y ? t.cell[cy] : "", t.cell[cz], &ax, &ay, path, err, cap);
  }
  ts_free(v);
  ts_free(pt);
  tsp_results_free(&t);
  return rc;
}

#include "ts_pavement.h"

#include <math.h>
#include <string.h>

#define JOIN_SIDES 16
#define SIDE_EPS 0.01   /* [m] probe offset either side of a boundary piece: gaps narrower are closed */
#define TOUCH_EPS 0.01  /* [m] a vertex this close to an edge splits it */
#define MAX_SPLITS 512

void ts_pavement_init(ts_pavement *pv) { memset(pv, 0, sizeof *pv); }

static double ring_area2(const double *x, const double *y, int n)
{
  double a = 0.0;
  for (int i = 0; i < n; i++) {
    const int j = (i + 1) % n;
    a += x[i] * y[j] - x[j] * y[i];
  }
  return a;
}

int ts_pavement_add_ring(ts_pavement *pv, const double *x, const double *y, int n, ts_area_kind kind, int feature)
{
  if (n >= 2 && x[0] == x[n - 1] && y[0] == y[n - 1])
    n--;
  if (n < 3)
    return -2;
  double x0 = x[0], x1 = x[0], y0 = y[0], y1 = y[0];
  for (int i = 1; i < n; i++) {
    x0 = fmin(x0, x[i]); x1 = fmax(x1, x[i]);
    y0 = fmin(y0, y[i]); y1 = fmax(y1, y[i]);
  }
  /* no area: zero, or thinner than a millionth of its extent (rounding of collinear points) */
  const double diag2 = (x1 - x0) * (x1 - x0) + (y1 - y0) * (y1 - y0);
  if (!(fabs(ring_area2(x, y, n)) > 1e-6 * diag2) || diag2 <= 0.0)
    return -2;
  if (pv->nrings >= TS_PAVE_MAX_RINGS || pv->npoints + n > TS_PAVE_MAX_POINTS)
    return -1;
  ts_ring *r = &pv->rings[pv->nrings++];
  r->first = pv->npoints;
  r->n = n;
  r->kind = kind;
  r->feature = feature;
  memcpy(pv->px + pv->npoints, x, (size_t)n * sizeof *x);
  memcpy(pv->py + pv->npoints, y, (size_t)n * sizeof *y);
  pv->npoints += n;
  if (kind == TS_AREA_OBSTACLE)
    pv->nobstacles++;
  return 0;
}

int ts_pavement_add_strip(ts_pavement *pv, const double *x, const double *y, int n, double w, ts_area_kind kind,
                          const char *ref, int feature)
{
  if (n < 2)
    return -2;
  for (int i = 0; i + 1 < n; i++)
    if (hypot(x[i + 1] - x[i], y[i + 1] - y[i]) < 1e-6)
      return -2;
  if (pv->nlines < TS_PAVE_MAX_LINES && pv->npoints + n <= TS_PAVE_MAX_POINTS) {
    ts_centreline *c = &pv->lines[pv->nlines++];
    c->first = pv->npoints;
    c->n = n;
    c->width = w;
    c->kind = kind;
    c->ref[0] = '\0';
    if (ref) {
      strncpy(c->ref, ref, sizeof c->ref - 1);
      c->ref[sizeof c->ref - 1] = '\0';
    }
    memcpy(pv->px + pv->npoints, x, (size_t)n * sizeof *x);
    memcpy(pv->py + pv->npoints, y, (size_t)n * sizeof *y);
    pv->npoints += n;
  } else {
    return -1;
  }
  if (w <= 0.0)
    return 0;
  const double h = 0.5 * w;
  for (int i = 0; i + 1 < n; i++) {
    const double dx = x[i + 1] - x[i], dy = y[i + 1] - y[i], len = hypot(dx, dy);
    const double nx = -dy / len * h, ny = dx / len * h;
    const double rx[4] = { x[i] + nx, x[i + 1] + nx, x[i + 1] - nx, x[i] - nx };
    const double ry[4] = { y[i] + ny, y[i + 1] + ny, y[i + 1] - ny, y[i] - ny };
    int rc = ts_pavement_add_ring(pv, rx, ry, 4, kind, feature);
    if (rc != 0)
      return rc;
  }
  for (int i = 1; i + 1 < n; i++) {
    double jx[JOIN_SIDES], jy[JOIN_SIDES];
    for (int k = 0; k < JOIN_SIDES; k++) {
      const double a = 2.0 * 3.14159265358979323846 * k / JOIN_SIDES;
      jx[k] = x[i] + h * cos(a);
      jy[k] = y[i] + h * sin(a);
    }
    int rc = ts_pavement_add_ring(pv, jx, jy, JOIN_SIDES, kind, feature);
    if (rc != 0)
      return rc;
  }
  return 0;
}

int ts_ring_contains(const ts_pavement *pv, int r, double x, double y)
{
  const ts_ring *g = &pv->rings[r];
  const double *px = pv->px + g->first, *py = pv->py + g->first;
  int in = 0;
  for (int i = 0, j = g->n - 1; i < g->n; j = i++) {
    if ((py[i] > y) != (py[j] > y)) {
      const double xc = px[j] + (y - py[j]) * (px[i] - px[j]) / (py[i] - py[j]);
      if (x < xc)
        in = !in;
    }
  }
  return in;
}

int ts_pavement_contains(const ts_pavement *pv, double x, double y)
{
  for (int r = 0; r < pv->nrings; r++)
    if (pv->rings[r].kind != TS_AREA_OBSTACLE && ts_ring_contains(pv, r, x, y))
      return 1;
  return 0;
}

double ts_segment_distance(double x0, double y0, double x1, double y1, double x, double y, double *u)
{
  const double dx = x1 - x0, dy = y1 - y0, l2 = dx * dx + dy * dy;
  double t = l2 > 0.0 ? ((x - x0) * dx + (y - y0) * dy) / l2 : 0.0;
  t = t < 0.0 ? 0.0 : t > 1.0 ? 1.0 : t;
  if (u)
    *u = t;
  return hypot(x - (x0 + t * dx), y - (y0 + t * dy));
}

/* Parameters along a-b where edge c-d crosses or touches it, appended to t[]. */
static int splits_with(double ax, double ay, double bx, double by, double cx, double cy, double dx, double dy,
                       double *t, int nt)
{
  const double rx = bx - ax, ry = by - ay, sx = dx - cx, sy = dy - cy;
  const double den = rx * sy - ry * sx;
  if (fabs(den) > 1e-12) {
    const double u = ((cx - ax) * sy - (cy - ay) * sx) / den;
    const double v = ((cx - ax) * ry - (cy - ay) * rx) / den;
    if (u > 0.0 && u < 1.0 && v >= 0.0 && v <= 1.0 && nt < MAX_SPLITS)
      t[nt++] = u;
  }
  double u;
  if (ts_segment_distance(ax, ay, bx, by, cx, cy, &u) < TOUCH_EPS && u > 0.0 && u < 1.0 && nt < MAX_SPLITS)
    t[nt++] = u;
  if (ts_segment_distance(ax, ay, bx, by, dx, dy, &u) < TOUCH_EPS && u > 0.0 && u < 1.0 && nt < MAX_SPLITS)
    t[nt++] = u;
  return nt;
}

int ts_pavement_finish(ts_pavement *pv)
{
  pv->nedges = 0;
  double t[MAX_SPLITS + 2];
  for (int r = 0; r < pv->nrings; r++) {
    const ts_ring *g = &pv->rings[r];
    if (g->kind == TS_AREA_OBSTACLE)
      continue;
    for (int i = 0; i < g->n; i++) {
      const int a = g->first + i, b = g->first + (i + 1) % g->n;
      const double ax = pv->px[a], ay = pv->py[a], bx = pv->px[b], by = pv->py[b];
      int nt = 0;
      t[nt++] = 0.0;
      for (int q = 0; q < pv->nrings; q++) {
        const ts_ring *o = &pv->rings[q];
        if (q == r || o->kind == TS_AREA_OBSTACLE)
          continue;
        for (int k = 0; k < o->n; k++) {
          const int c = o->first + k, d = o->first + (k + 1) % o->n;
          nt = splits_with(ax, ay, bx, by, pv->px[c], pv->py[c], pv->px[d], pv->py[d], t, nt);
        }
      }
      t[nt++] = 1.0;
      for (int k = 1; k < nt; k++) /* insertion sort */
        for (int j = k; j > 0 && t[j - 1] > t[j]; j--) {
          const double s = t[j]; t[j] = t[j - 1]; t[j - 1] = s;
        }
      const double len = hypot(bx - ax, by - ay), nx = -(by - ay) / len, ny = (bx - ax) / len;
      for (int k = 0; k + 1 < nt; k++) {
        if ((t[k + 1] - t[k]) * len < 1e-9)
          continue;
        const double tm = 0.5 * (t[k] + t[k + 1]);
        const double mx = ax + tm * (bx - ax), my = ay + tm * (by - ay);
        const int left = ts_pavement_contains(pv, mx + SIDE_EPS * nx, my + SIDE_EPS * ny);
        const int right = ts_pavement_contains(pv, mx - SIDE_EPS * nx, my - SIDE_EPS * ny);
        if (left == right)
          continue;
        if (pv->nedges >= TS_PAVE_MAX_EDGES)
          return -1;
        pv->ex0[pv->nedges] = ax + t[k] * (bx - ax);
        pv->ey0[pv->nedges] = ay + t[k] * (by - ay);
        pv->ex1[pv->nedges] = ax + t[k + 1] * (bx - ax);
        pv->ey1[pv->nedges] = ay + t[k + 1] * (by - ay);
        pv->nedges++;
      }
    }
  }
  return 0;
}

double ts_pavement_margin(const ts_pavement *pv, double x, double y)
{
  double d = INFINITY;
  for (int e = 0; e < pv->nedges; e++)
    d = fmin(d, ts_segment_distance(pv->ex0[e], pv->ey0[e], pv->ex1[e], pv->ey1[e], x, y, NULL));
  if (!isfinite(d))
    return -TS_CLEARANCE_FAR;
  return ts_pavement_contains(pv, x, y) ? d : -d;
}

double ts_pavement_clearance(const ts_pavement *pv, double x, double y)
{
  double best = TS_CLEARANCE_FAR;
  for (int r = 0; r < pv->nrings; r++) {
    const ts_ring *g = &pv->rings[r];
    if (g->kind != TS_AREA_OBSTACLE)
      continue;
    double d = INFINITY;
    for (int i = 0; i < g->n; i++) {
      const int a = g->first + i, b = g->first + (i + 1) % g->n;
      d = fmin(d, ts_segment_distance(pv->px[a], pv->py[a], pv->px[b], pv->py[b], x, y, NULL));
    }
    if (ts_ring_contains(pv, r, x, y))
      d = -d;
    best = fmin(best, d);
  }
  return best;
}

int ts_pavement_find_line(const ts_pavement *pv, ts_area_kind kind, const char *ref)
{
  for (int i = 0; i < pv->nlines; i++)
    if (pv->lines[i].kind == kind && strcmp(pv->lines[i].ref, ref) == 0)
      return i;
  return -1;
}

#include "tsv_pavement.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "ts_alloc.h"

#define ASPHALT 0x3b3d40ffu
#define YELLOW 0xf2c12effu
#define WHITE 0xefefe8ffu
#define OBSTACLE 0x7a2f2affu
#define OBSTACLE_EDGE 0xd0605aff
#define MAX_RING 4096
#define LINE_M 0.15          /* [m] taxiway line width */

int tsv_pavement_runway(tsv_runway *rw, const ts_pavement *pv)
{
  if (!pv)
    return 0;
  for (int i = 0; i < pv->nlines; i++) {
    const ts_centreline *c = &pv->lines[i];
    if (c->kind != TS_AREA_RUNWAY || fabs(c->width - TSV_RUNWAY_WIDTH) > 0.5)
      continue;
    const int a = c->first, b = c->first + c->n - 1;
    const double dx = pv->px[b] - pv->px[a], dy = pv->py[b] - pv->py[a];
    ts_state s = { 0, pv->px[a], pv->py[a], 0, 0, 0, 0 };
    tsv_runway_place(rw, &s, atan2(dy, dx), 0.0, hypot(dx, dy));
    /* the designation from the ref ("09/27" -> 09): the sim X axis need not point north */
    const int num = atoi(c->ref);
    if (num >= 1 && num <= 36)
      rw->number = num;
    return 1;
  }
  rw->n0 = rw->e0 = 1e9;   /* the airport has no such runway: draw none */
  return 1;
}

static double cross3(const double *x, const double *y, int a, int b, int c)
{
  return (x[b] - x[a]) * (y[c] - y[a]) - (y[b] - y[a]) * (x[c] - x[a]);
}

int tsv_pavement_triangulate(const double *x, const double *y, int n, int *tri)
{
  if (n < 3 || n > MAX_RING)
    return -1;
  int idx[MAX_RING];
  double area = 0.0;
  for (int i = 0; i < n; i++) {
    idx[i] = i;
    area += x[i] * y[(i + 1) % n] - x[(i + 1) % n] * y[i];
  }
  const double sgn = area >= 0.0 ? 1.0 : -1.0;   /* ears are convex in the ring's own orientation */
  int m = n, nt = 0, guard = 0;
  while (m > 3) {
    int found = 0;
    for (int k = 0; k < m && !found; k++) {
      const int a = idx[(k + m - 1) % m], b = idx[k], c = idx[(k + 1) % m];
      if (sgn * cross3(x, y, a, b, c) <= 0.0)
        continue;
      int inside = 0;
      for (int j = 0; j < m && !inside; j++) {
        const int p = idx[j];
        if (p == a || p == b || p == c)
          continue;
        inside = sgn * cross3(x, y, a, b, p) >= 0.0 && sgn * cross3(x, y, b, c, p) >= 0.0
              && sgn * cross3(x, y, c, a, p) >= 0.0;
      }
      if (inside)
        continue;
      tri[3 * nt] = a; tri[3 * nt + 1] = b; tri[3 * nt + 2] = c;
      nt++;
      memmove(idx + k, idx + k + 1, (size_t)(m - k - 1) * sizeof idx[0]);
      m--;
      found = 1;
    }
    if (!found) {
      /* degenerate (collinear run): drop the flattest vertex, no triangle */
      if (++guard > n)
        return -1;
      memmove(idx, idx + 1, (size_t)(m - 1) * sizeof idx[0]);
      m--;
    }
  }
  tri[3 * nt] = idx[0]; tri[3 * nt + 1] = idx[1]; tri[3 * nt + 2] = idx[2];
  return nt + 1;
}

/* A ring filled in colour c; world x = east = sim Y, y = north = sim X. */
static void fill_ring(tsv_layer *l, const ts_pavement *pv, const ts_ring *g, tsv_rgba c, int *tri)
{
  const double *sx = pv->px + g->first, *sy = pv->py + g->first;
  const int nt = tsv_pavement_triangulate(sy, sx, g->n, tri);
  for (int t = 0; t < nt; t++) {
    const int a = tri[3 * t], b = tri[3 * t + 1], d = tri[3 * t + 2];
    tsv_tri(l, sy[a], sx[a], sy[b], sx[b], sy[d], sx[d], c);
  }
}

static void line_m(tsv_layer *l, double x0, double y0, double x1, double y1, double width_m, tsv_rgba c)
{
  const double px = l->unit_per_px > 0.0 ? width_m / l->unit_per_px : 1.0;
  tsv_stroke(l, y0, x0, y1, x1, px < 1.0 ? 1.0 : px, c);
}

/* Dashed polyline: `on` metres drawn, `off` skipped (off = 0: solid), offset `side` metres to the right */
static void dashed(tsv_layer *l, const double *x, const double *y, int n, double side, double on, double off,
                   double width_m, tsv_rgba c)
{
  double start = 0.0;   /* path distance where this segment begins */
  for (int i = 0; i + 1 < n; i++) {
    const double dx = x[i + 1] - x[i], dy = y[i + 1] - y[i], len = hypot(dx, dy);
    const double ux = dx / len, uy = dy / len, ox = -uy * side, oy = ux * side;   /* right of X is +Y */
    if (off <= 0.0) {
      line_m(l, x[i] + ox, y[i] + oy, x[i + 1] + ox, y[i + 1] + oy, width_m, c);
    } else {
      const double period = on + off;
      /* dashes k cover path distances [k period, k period + on] */
      for (long k = (long)floor(start / period); k * period < start + len; k++) {
        const double a = fmax(k * period, start) - start, b = fmin(k * period + on, start + len) - start;
        if (b > a)
          line_m(l, x[i] + ux * a + ox, y[i] + uy * a + oy, x[i] + ux * b + ox, y[i] + uy * b + oy, width_m, c);
      }
    }
    start += len;
  }
}

void tsv_pavement_build(tsv_layer *l, const ts_pavement *pv)
{
  if (!pv)
    return;
  int *tri = ts_malloc(3 * MAX_RING * sizeof *tri);
  if (!tri) {
    l->failed = 1;
    return;
  }
  for (int r = 0; r < pv->nrings; r++)
    if (pv->rings[r].kind != TS_AREA_OBSTACLE && pv->rings[r].kind != TS_AREA_HOLDING)
      fill_ring(l, pv, &pv->rings[r], ASPHALT, tri);
  /* edges: runway edges white, the others yellow (the side of the edge that is pavement decides) */
  for (int e = 0; e < pv->nedges; e++) {
    const double x0 = pv->ex0[e], y0 = pv->ey0[e], x1 = pv->ex1[e], y1 = pv->ey1[e];
    const double len = hypot(x1 - x0, y1 - y0), nx = -(y1 - y0) / len, ny = (x1 - x0) / len;
    const double side = ts_pavement_contains(pv, 0.5 * (x0 + x1) + 0.5 * nx, 0.5 * (y0 + y1) + 0.5 * ny) ? 1.0 : -1.0;
    const double mx = 0.5 * (x0 + x1) + side * 0.5 * nx, my = 0.5 * (y0 + y1) + side * 0.5 * ny;
    int runway = 0;
    for (int r = 0; r < pv->nrings && !runway; r++)
      runway = pv->rings[r].kind == TS_AREA_RUNWAY && ts_ring_contains(pv, r, mx, my);
    const double w = runway ? 0.9 : LINE_M, in = 0.5 * w * side;   /* painted on the pavement's side */
    line_m(l, x0 + in * nx, y0 + in * ny, x1 + in * nx, y1 + in * ny, w, runway ? WHITE : YELLOW);
  }
  for (int i = 0; i < pv->nlines; i++) {
    const ts_centreline *c = &pv->lines[i];
    const double *x = pv->px + c->first, *y = pv->py + c->first;
    if (c->kind == TS_AREA_TAXIWAY)
      dashed(l, x, y, c->n, 0.0, 1.0, 0.0, LINE_M, YELLOW);
    else if (c->kind == TS_AREA_RUNWAY && fabs(c->width - TSV_RUNWAY_WIDTH) > 0.5)
      dashed(l, x, y, c->n, 0.0, 30.0, 20.0, 0.9, WHITE);
    else if (c->kind == TS_AREA_HOLDING) {
      /* pattern A: two solid lines, then two dashed (the runway side is not known: drawn across) */
      dashed(l, x, y, c->n, -0.45, 1.0, 0.0, LINE_M, YELLOW);
      dashed(l, x, y, c->n, -0.15, 1.0, 0.0, LINE_M, YELLOW);
      dashed(l, x, y, c->n, 0.15, 0.9, 0.9, LINE_M, YELLOW);
      dashed(l, x, y, c->n, 0.45, 0.9, 0.9, LINE_M, YELLOW);
    }
  }
  for (int r = 0; r < pv->nrings; r++) {
    const ts_ring *g = &pv->rings[r];
    if (g->kind != TS_AREA_OBSTACLE)
      continue;
    fill_ring(l, pv, g, OBSTACLE, tri);
    for (int i = 0; i < g->n; i++) {
      const int a = g->first + i, b = g->first + (i + 1) % g->n;
      line_m(l, pv->px[a], pv->py[a], pv->px[b], pv->py[b], 0.5, OBSTACLE_EDGE);
    }
  }
  ts_free(tri);
}

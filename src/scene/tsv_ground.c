#include "tsv_ground.h"

#include <math.h>

#define ASPHALT 0x3b3d40ffu
#define PAINT 0xefefe8ffu
#define GRASS 0x5d7b48ffu
#define APRON 0x9c9a93ffu

tsv_rgba tsv_ground_clear(int apron) { return apron ? APRON : GRASS; }

void tsv_runway_place(tsv_runway *rw, const ts_state *start, double heading, double behind, double length)
{
  rw->bearing = heading;
  rw->length = length;
  rw->n0 = start->x - behind * cos(heading);
  rw->e0 = start->y - behind * sin(heading);
  tsv_runway_number(rw, heading);
}

void tsv_runway_number(tsv_runway *rw, double true_bearing)
{
  double deg = fmod(true_bearing * 180.0 / TS_PI, 360.0);
  if (deg < 0)
    deg += 360.0;
  int num = (int)floor(deg / 10.0 + 0.5) % 36;
  rw->number = num == 0 ? 36 : num;
}

void tsv_runway_point(const tsv_runway *rw, double along, double right, double *north, double *east)
{
  const double c = cos(rw->bearing), s = sin(rw->bearing);
  *north = rw->n0 + along * c - right * s;
  *east = rw->e0 + along * s + right * c;
}

/* A painted rectangle on the runway: along a0..a1, across r0..r1 (metres), from the end `end`
 * (0 = threshold, 1 = far end, mirrored). Layer x = east, y = north. */
static void paint(tsv_layer *l, const tsv_runway *rw, int end, double a0, double a1, double r0, double r1, tsv_rgba c)
{
  if (end) {
    double t0 = rw->length - a1, t1 = rw->length - a0;
    a0 = t0; a1 = t1;
    double q0 = -r1, q1 = -r0;
    r0 = q0; r1 = q1;
  }
  double n[4], e[4];
  tsv_runway_point(rw, a0, r0, &n[0], &e[0]);
  tsv_runway_point(rw, a1, r0, &n[1], &e[1]);
  tsv_runway_point(rw, a1, r1, &n[2], &e[2]);
  tsv_runway_point(rw, a0, r1, &n[3], &e[3]);
  tsv_convex_aa(l, e, n, 4, c);
}

static int push(tsv_mark *out, int n, int cap, double a0, double a1, double r0, double r1, int kind)
{
  if (n < cap)
    out[n] = (tsv_mark){ a0, a1, r0, r1, kind };
  return n + 1;
}

int tsv_runway_marks(double width, double length, tsv_mark *out, int cap)
{
  int n = 0;
  const double half = 0.5 * length; /* one end's markings stay in its half */
  /* threshold stripes, by runway width (Annex 14 5.2.4.6): symmetric, 1.8 m wide, 1.8 m apart */
  const int stripes = width >= 60 ? 16 : width >= 45 ? 12 : width >= 30 ? 8 : width >= 23 ? 6 : 4;
  if (36.0 <= half)
    for (int i = 0; i < stripes / 2; i++) {
      const double off = 2.7 + 3.6 * i;
      n = push(out, n, cap, 6, 36, off - 0.9, off + 0.9, 0);
      n = push(out, n, cap, 6, 36, -off - 0.9, -off + 0.9, 0);
    }
  /* aiming point, Table 5-2 */
  double aim, aim_len, aim_w, inner;
  if (length < 800) { aim = 150; aim_len = 30; aim_w = 4; inner = 3; }
  else if (length < 1200) { aim = 250; aim_len = 45; aim_w = 6; inner = 4.5; }
  else if (length < 2400) { aim = 300; aim_len = 45; aim_w = 6; inner = 9; }
  else { aim = 400; aim_len = 60; aim_w = 10; inner = 9; }
  if (aim + aim_len <= half) {
    n = push(out, n, cap, aim, aim + aim_len, inner, inner + aim_w, 1);
    n = push(out, n, cap, aim, aim + aim_len, -inner - aim_w, -inner, 1);
  }
  /* touchdown zone, Table 5-3 */
  static const int bars[6] = { 3, 2, 2, 2, 1, 1 };
  const int pairs = length < 900 ? 1 : length < 1200 ? 2 : length < 1500 ? 3 : length < 2400 ? 4 : 6;
  for (int k = 0; k < pairs; k++) {
    const double a = 150.0 * (k + 1);
    if (a + 22.5 > half || (a + 22.5 > aim - 50.0 && a < aim + aim_len + 50.0))
      continue;
    for (int b = 0; b < bars[k]; b++) {
      const double r = inner + 4.5 * b;
      n = push(out, n, cap, a, a + 22.5, r, r + 3.0, 2);
      n = push(out, n, cap, a, a + 22.5, -r - 3.0, -r, 2);
    }
  }
  return n < cap ? n : cap;
}

static void end_markings(tsv_layer *l, const tsv_runway *rw, int end)
{
  tsv_mark m[64];
  const int n = tsv_runway_marks(TSV_RUNWAY_WIDTH, rw->length, m, 64);
  for (int i = 0; i < n; i++)
    paint(l, rw, end, m[i].a0, m[i].a1, m[i].r0, m[i].r1, PAINT);
}

void tsv_ground_build(tsv_layer *l, const tsv_runway *rw, int apron, double grid, double n0, double n1, double e0,
                      double e1)
{
  /* grid first, under the runway */
  const tsv_rgba gc = apron ? 0x00000022u : 0xffffff1cu;
  for (double e = floor(e0 / grid) * grid; e <= e1; e += grid)
    tsv_stroke(l, e, n0, e, n1, 1.0, gc);
  for (double n = floor(n0 / grid) * grid; n <= n1; n += grid)
    tsv_stroke(l, e0, n, e1, n, 1.0, gc);

  const double hw = 0.5 * TSV_RUNWAY_WIDTH;
  paint(l, rw, 0, 0, rw->length, -hw, hw, ASPHALT);
  /* edge lines 0.9 m wide, dashed centre line 30 m stripes with 20 m gaps, 0.9 m wide */
  paint(l, rw, 0, 0, rw->length, hw - 0.9, hw, PAINT);
  paint(l, rw, 0, 0, rw->length, -hw, -hw + 0.9, PAINT);
  for (double a = 75.0; a + 30.0 <= rw->length - 75.0; a += 50.0)
    paint(l, rw, 0, a, a + 30.0, -0.45, 0.45, PAINT);
  end_markings(l, rw, 0);
  end_markings(l, rw, 1);
}

void tsv_ground_texts(tsv_scene *sc, const tsv_runway *rw)
{
  const int other = (rw->number + 18 - 1) % 36 + 1;
  double n, e;
  tsv_runway_point(rw, 45.0, 0.0, &n, &e);   /* baseline 9 m after the threshold stripes */
  tsv_text *t = tsv_text_add(sc, TSV_WORLD, e, n, 12.0, TSV_CENTER, PAINT, "%02d", rw->number);
  if (t) {
    t->angle = rw->bearing;
    t->big = 1;
  }
  tsv_runway_point(rw, rw->length - 45.0, 0.0, &n, &e);
  t = tsv_text_add(sc, TSV_WORLD, e, n, 12.0, TSV_CENTER, PAINT, "%02d", other);
  if (t) {
    t->angle = rw->bearing + TS_PI;
    t->big = 1;
  }
}

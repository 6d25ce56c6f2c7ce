#include "tsv_charts.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "tsv_camera.h"

static int is_force(tsv_channel c) { return strcmp(ts_fields[c].unit, "N") == 0; }
static int is_length(tsv_channel c) { return strcmp(ts_fields[c].unit, "m") == 0; }

double tsv_channel_display(tsv_channel c, const ts_sample *s, int aviation_units)
{
  const double v = TS_FIELD_VALUE(s, c) * ts_fields[c].scale;
  if (is_force(c))
    return v / 1e3;
  if (aviation_units && is_length(c)) /* the deviations, cross-track errors and height in feet */
    return v / TSV_FT;
  return aviation_units && ts_fields[c].speed ? v / TSV_KT : v;
}

const char *tsv_channel_unit(tsv_channel c, int aviation_units)
{
  if (is_force(c))
    return "kN";
  if (aviation_units && is_length(c))
    return "ft";
  return aviation_units && ts_fields[c].speed ? "kt" : ts_fields[c].unit;
}

double tsv_channel_min_span(tsv_channel c, int aviation_units)
{
  const char *u = tsv_channel_unit(c, aviation_units);
  if (strcmp(u, "deg") == 0) return 2.0;
  if (strcmp(u, "deg/s") == 0) return 1.0;
  if (strcmp(u, "m/s") == 0) return 1.0;
  if (strcmp(u, "kt") == 0) return 2.0;
  if (strcmp(u, "kN") == 0) return 10.0;
  if (strcmp(u, "m/s^2") == 0) return 1.0;
  if (strcmp(u, "m") == 0) return 1.0;
  if (strcmp(u, "ft") == 0) return 3.0;
  return 0.2; /* ratios: slip, friction use */
}

void tsv_charts_init(tsv_charts *c, const tsv_channel *ch, int n, const ts_trajectory *const *tr, int ntr,
                     const tsv_rgba *colors, double t0, double t1, int aviation_units)
{
  memset(c, 0, sizeof *c);
  c->aviation_units = aviation_units;
  c->n = n < TSV_CHART_MAX ? n : TSV_CHART_MAX;
  c->ncases = ntr < TSV_CHART_CASES ? ntr : TSV_CHART_CASES;
  for (int j = 0; j < c->ncases; j++)
    c->case_color[j] = colors ? colors[j] : 0xffffffffu;
  for (int j = 0; j < c->ncases; j++) {
    const double tend = tr[j]->s[tr[j]->n - 1].s.t;
    int k = (int)floor((tend - t0) / ((t1 > t0 ? t1 : t0 + 1.0) - t0) * (TSV_CHART_POINTS - 1) + 1e-9) + 1;
    c->case_points[j] = k < 2 ? 2 : k > TSV_CHART_POINTS ? TSV_CHART_POINTS : k;
  }
  c->t0 = t0;
  c->t1 = t1 > t0 ? t1 : t0 + 1.0;
  c->npts = TSV_CHART_POINTS;
  for (int i = 0; i < c->n; i++) {
    c->ch[i] = ch[i];
    double lo = 1e300, hi = -1e300;
    for (int j = 0; j < c->ncases; j++)
      for (int k = 0; k < c->npts; k++) {
        ts_sample s;
        ts_trajectory_at(tr[j], c->t0 + (c->t1 - c->t0) * k / (c->npts - 1), &s);
        const double v = tsv_channel_display(ch[i], &s, aviation_units);
        c->pt[j][i][k] = v;
        lo = fmin(lo, v);
        hi = fmax(hi, v);
      }
    /* never narrower than the channel's minimum span, centred on the data (no +-6e-05 deg axes) */
    const double span = tsv_channel_min_span(ch[i], aviation_units);
    if (hi - lo < span) {
      const double mid = 0.5 * (lo + hi);
      lo = mid - 0.5 * span;
      hi = mid + 0.5 * span;
    }
    const double pad = 0.08 * (hi - lo);
    c->lo[i] = lo - pad;
    c->hi[i] = hi + pad;
  }
}

/* the 1-2-5 step below `step` */
static double smaller_step(double step)
{
  const double e = pow(10.0, floor(log10(step) + 1e-9)), f = step / e;
  return f > 4.999 ? 2.0 * e : f > 1.999 ? e : 0.5 * e;
}

int tsv_chart_ticks(double lo, double hi, double *step, double *ticks)
{
  /* about 3.5 steps across; a step rounded up to the next 1-2-5 value can leave only one multiple
   * inside the range (span 7.4 from -2.5: step 5, only the 0): then the next smaller step, until
   * two (a step of at most half the span always holds two multiples) */
  double st = hi > lo ? tsv_nice_step((hi - lo) / 3.5) : 1.0, first = 0.0, n = 1.0;
  for (int tries = 0;; tries++) {
    first = ceil(lo / st - 1e-9);
    n = floor(hi / st + 1e-9) - first + 1.0;
    if (n >= 2.0 || tries == 8)   /* 8: no range at all (lo == hi), which the axes never have */
      break;
    st = smaller_step(st);
  }
  int k = 0;
  for (; k < n && k < TSV_CHART_TICKS; k++) {
    const double v = (first + k) * st;
    ticks[k] = fabs(v) < 1e-9 * st ? 0.0 : v;
  }
  *step = st;
  return k;
}

/* a tick value with the decimals its step needs, never "-0" */
static void tick_text(char *buf, size_t cap, double v, double step)
{
  int dec = (int)ceil(-log10(step) - 1e-9);
  if (dec < 0) dec = 0;
  if (dec > 4) dec = 4;
  const double q = pow(10.0, -dec);
  snprintf(buf, cap, "%.*f", dec, fabs(v) < 0.5 * q ? 0.0 : v);
}

void tsv_charts_draw(tsv_scene *sc, const tsv_charts *c, const ts_trajectory *tr, double t, double x0, double y0,
                     double x1, double y1, double fs)
{
  if (c->n == 0)
    return;
  const double gap = 0.5 * fs, h = (y1 - y0 - (c->n - 1) * gap) / c->n, small = fmax(0.8 * fs, fmin(7.0, fs));
  ts_sample now;
  ts_trajectory_at(tr, t, &now);
  /* ticks: 1-2-5 steps inside each range; the widest label of all the charts sets one left margin,
   * so that the time axes, and the "now" cursors, line up down the column */
  double ticks_of[TSV_CHART_MAX][TSV_CHART_TICKS], step_of[TSV_CHART_MAX];
  int nt_of[TSV_CHART_MAX];
  char lab_of[TSV_CHART_MAX][TSV_CHART_TICKS][32];
  double lw = 0;
  for (int i = 0; i < c->n && i < TSV_CHART_MAX; i++) {
    nt_of[i] = tsv_chart_ticks(c->lo[i], c->hi[i], &step_of[i], ticks_of[i]);
    for (int k = 0; k < nt_of[i]; k++) {
      tick_text(lab_of[i][k], sizeof lab_of[i][k], ticks_of[i][k], step_of[i]);
      lw = fmax(lw, tsv_text_width_of(lab_of[i][k], small));
    }
  }
  const double px0 = x0 + 0.4 * fs + lw + 0.4 * small, px1 = x1 - 0.4 * fs; /* plot area */
  for (int i = 0; i < c->n && i < TSV_CHART_MAX; i++) {
    const double top = y1 - i * (h + gap), bottom = top - h;
    const double lo = c->lo[i], hi = c->hi[i];
    const double *ticks = ticks_of[i];
    const int nt = nt_of[i];
    char(*lab)[32] = lab_of[i];
    const double py0 = bottom + 0.5 * fs, py1 = top - 1.8 * fs; /* room for the title above the top tick */
    tsv_rect(&sc->screen, x0, bottom, x1, top, TSV_PANEL_RGBA);
    /* the rendered window on the whole run's axis: a lighter band */
    if (c->w1 > c->w0) {
      const double a = px0 + (px1 - px0) * fmax(0.0, (c->w0 - c->t0) / (c->t1 - c->t0));
      const double b = px0 + (px1 - px0) * fmin(1.0, (c->w1 - c->t0) / (c->t1 - c->t0));
      if (b > a)
        tsv_rect(&sc->screen, a, py0, b, py1, 0xffffff1cu);
    }
    for (int k = 0; k < nt; k++) {
      const double y = py0 + (ticks[k] - lo) / (hi - lo) * (py1 - py0);
      tsv_stroke(&sc->screen, px0, y, px1, y, 1.0, ticks[k] == 0.0 ? 0xffffff55u : 0xffffff30u);
      tsv_text_add(sc, TSV_SCREEN, px0 - 0.4 * small, y - 0.35 * small, small, TSV_RIGHT, 0xaab4bfffu, "%s", lab[k]);
    }
    tsv_stroke(&sc->screen, px0, py0, px0, py1, 1.0, 0xffffff60u);
    double xs[TSV_CHART_POINTS], ys[TSV_CHART_POINTS];
    for (int j = 0; j < c->ncases; j++) {
      for (int k = 0; k < c->npts; k++) {
        xs[k] = px0 + (px1 - px0) * k / (c->npts - 1);
        ys[k] = py0 + (c->pt[j][i][k] - lo) / (hi - lo) * (py1 - py0);
      }
      tsv_polyline(&sc->screen, xs, ys, c->ncases > 1 ? c->case_points[j] : c->npts, 1.5,
                   c->ncases > 1 ? c->case_color[j] : ts_fields[c->ch[i]].color);
    }
    /* the "now" cursor and the current value */
    const double u = (t - c->t0) / (c->t1 - c->t0), xc = px0 + (px1 - px0) * fmin(fmax(u, 0.0), 1.0);
    tsv_stroke(&sc->screen, xc, py0, xc, py1, 1.5, 0xffffffc0u);
    const double v = tsv_channel_display(c->ch[i], &now, c->aviation_units);
    const char *unit = tsv_channel_unit(c->ch[i], c->aviation_units);
    char name[32];
    ts_field_chart_name(c->ch[i], name, sizeof name);
    if (c->ncases > 1)
      tsv_text_add(sc, TSV_SCREEN, x0 + 0.4 * fs, top - 1.05 * fs, fs, TSV_LEFT, 0xd8dee6ffu, "%s, %s", name, unit);
    else
      tsv_text_add(sc, TSV_SCREEN, x0 + 0.4 * fs, top - 1.05 * fs, fs, TSV_LEFT, ts_fields[c->ch[i]].color,
                   "%s %+.2f %s", name, fabs(v) < 0.005 ? 0.0 : v, unit);
  }
}

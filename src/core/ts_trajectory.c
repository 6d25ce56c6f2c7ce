#include "ts_trajectory.h"

#include <stdlib.h>

#include "ts_alloc.h"
#include "ts_fields.h"

#include "ts_sim.h"

int ts_trajectory_simulate(const ts_model *m, ts_trajectory *tr)
{
  tr->n = 0;
  ts_sim sim;
  if (ts_sim_init(&sim, m) != 0)
    return -1;
  ts_sample s;
  ts_sim_status st;
  int rc = 0;
  while ((st = ts_sim_next(&sim, &s)) == TS_SIM_SAMPLE)
    if (ts_trajectory_push(tr, &s) != 0) {
      rc = -1;
      break;
    }
  if (rc == 0 && st == TS_SIM_ERROR)
    rc = -2;
  ts_sim_free(&sim);
  return rc;
}

int ts_trajectory_push(ts_trajectory *tr, const ts_sample *smp)
{
  if (tr->n == tr->cap) {
    size_t cap = tr->cap ? 2 * tr->cap : 1024;
    ts_sample *s = ts_realloc(tr->s, cap * sizeof *s);
    if (!s)
      return -1;
    tr->s = s;
    tr->cap = cap;
  }
  tr->s[tr->n++] = *smp;
  return 0;
}

void ts_trajectory_free(ts_trajectory *tr)
{
  ts_free(tr->s);
  tr->s = NULL;
  tr->n = tr->cap = 0;
}

size_t ts_trajectory_index(const ts_trajectory *tr, double t)
{
  if (tr->n == 0 || t <= tr->s[0].s.t)
    return 0;
  size_t lo = 0, hi = tr->n - 1;
  if (t >= tr->s[hi].s.t)
    return hi;
  while (hi - lo > 1) {
    size_t mid = lo + (hi - lo) / 2;
    if (tr->s[mid].s.t <= t)
      lo = mid;
    else
      hi = mid;
  }
  return lo;
}

static double lerp(double a, double b, double w) { return a + w * (b - a); }

void ts_trajectory_at(const ts_trajectory *tr, double t, ts_sample *out)
{
  size_t i = ts_trajectory_index(tr, t);
  if (i + 1 >= tr->n || t <= tr->s[i].s.t) {
    *out = tr->s[i];
    return;
  }
  const ts_sample *a = &tr->s[i], *b = &tr->s[i + 1];
  const double w = (t - a->s.t) / (b->s.t - a->s.t);
  *out = *a;
  for (int f = 0; f < TS_FIELD_COUNT; f++) {
    if (ts_fields[f].held)
      continue; /* a flag keeps the earlier sample's value */
    double *v = (double *)((char *)out + ts_fields[f].offset);
    *v = lerp(TS_FIELD_VALUE(a, f), TS_FIELD_VALUE(b, f), w);
  }
  out->s.t = t;
  out->at_rest = a->at_rest && b->at_rest;
}

void ts_trajectory_bounds(const ts_trajectory *tr, double *xmin, double *xmax, double *ymin, double *ymax)
{
  *xmin = *xmax = tr->n ? tr->s[0].s.x : 0.0;
  *ymin = *ymax = tr->n ? tr->s[0].s.y : 0.0;
  for (size_t i = 1; i < tr->n; i++) {
    const ts_state *s = &tr->s[i].s;
    if (s->x < *xmin) *xmin = s->x;
    if (s->x > *xmax) *xmax = s->x;
    if (s->y < *ymin) *ymin = s->y;
    if (s->y > *ymax) *ymax = s->y;
  }
}

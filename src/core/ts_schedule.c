#include "ts_schedule.h"

#include <math.h>

void ts_schedule_constant(ts_schedule *s, double v)
{
  s->n = 1;
  s->t[0] = 0.0;
  s->v[0] = v;
}

double ts_schedule_eval(const ts_schedule *s, double t)
{
  if (s->n <= 0)
    return 0.0;
  if (t <= s->t[0])
    return s->v[0];
  if (t >= s->t[s->n - 1])
    return s->v[s->n - 1];
  /* binary search for the segment [t[lo], t[lo+1]) containing t */
  int lo = 0, hi = s->n - 1;
  while (hi - lo > 1) {
    int mid = lo + (hi - lo) / 2;
    if (s->t[mid] <= t)
      lo = mid;
    else
      hi = mid;
  }
  double w = (t - s->t[lo]) / (s->t[hi] - s->t[lo]);
  return s->v[lo] + w * (s->v[hi] - s->v[lo]);
}

double ts_schedule_max_abs(const ts_schedule *s)
{
  double m = 0.0;
  for (int i = 0; i < s->n; i++)
    m = fmax(m, fabs(s->v[i]));
  return m;
}

double ts_schedule_next_break(const ts_schedule *s, double t, double t_end)
{
  for (int i = 0; i < s->n; i++)
    if (s->t[i] > t)
      return s->t[i] < t_end ? s->t[i] : t_end;
  return t_end;
}

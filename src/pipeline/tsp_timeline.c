#include "tsp_timeline.h"

#include <math.h>

double tsp_timeline_speed(const tsp_timeline *t) { return t->speed > 0 ? t->speed : 1.0; }

long tsp_timeline_lead_frames(const tsp_timeline *t) { return t->lead > 0 ? (long)floor(t->lead * t->fps + 0.5) : 0; }

long tsp_timeline_frames(const tsp_timeline *t)
{
  return tsp_timeline_lead_frames(t) + (long)(floor((t->end - t->start) / tsp_timeline_speed(t) * t->fps + 1e-9) + 1);
}

double tsp_timeline_time(const tsp_timeline *t, long k)
{
  return t->start + (double)(k - tsp_timeline_lead_frames(t)) * tsp_timeline_speed(t) / t->fps;
}

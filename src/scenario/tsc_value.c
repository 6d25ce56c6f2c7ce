#include "tsc_value.h"

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static int fail(char *why, size_t cap, const char *msg, const char *detail)
{
  if (why && cap)
    snprintf(why, cap, msg, detail);
  return -1;
}

int tsc_parse_number(const char *text, double *out, char *why, size_t cap)
{
  while (*text == ' ' || *text == '\t')
    text++;
  size_t n = strlen(text);
  while (n > 0 && (text[n - 1] == ' ' || text[n - 1] == '\t'))
    n--;
  if (n == 0)
    return fail(why, cap, "empty value; expected a number%s", "");
  char buf[64];
  if (n >= sizeof buf)
    return fail(why, cap, "not a number (too long)%s", "");
  memcpy(buf, text, n);
  buf[n] = '\0';
  for (size_t i = 0; i < n; i++)
    if (!strchr("0123456789+-.eE", buf[i]))
      return fail(why, cap, "'%s' is not a number", buf);
  char *end = NULL;
  errno = 0;
  double v = strtod(buf, &end);
  if (end == buf || *end != '\0')
    return fail(why, cap, "'%s' is not a number", buf);
  if (!isfinite(v) || errno == ERANGE)
    return fail(why, cap, "'%s' is out of the range of numbers", buf);
  *out = v;
  return 0;
}

int tsc_parse_schedule(const char *text, ts_schedule *out, char *why, size_t cap)
{
  out->n = 0;
  if (!strchr(text, ':')) {
    double v;
    if (tsc_parse_number(text, &v, why, cap) != 0)
      return -1;
    ts_schedule_constant(out, v);
    return 0;
  }
  const char *p = text;
  for (int k = 1;; k++) {
    const char *comma = strchr(p, ',');
    size_t len = comma ? (size_t)(comma - p) : strlen(p);
    char item[128];
    if (len >= sizeof item)
      return fail(why, cap, "schedule point is too long: '%.40s...'", p);
    memcpy(item, p, len);
    item[len] = '\0';
    char *colon = strchr(item, ':');
    if (!colon) {
      char msg[200];
      snprintf(msg, sizeof msg, "point %d '%s' is not 'time:value'; expected e.g. '0:0, 2:10, 5:10'", k, item);
      return fail(why, cap, "%s", msg);
    }
    *colon = '\0';
    double t, v;
    char sub[160];
    if (tsc_parse_number(item, &t, sub, sizeof sub) != 0 || tsc_parse_number(colon + 1, &v, sub, sizeof sub) != 0) {
      char msg[240];
      snprintf(msg, sizeof msg, "point %d: %s", k, sub);
      return fail(why, cap, "%s", msg);
    }
    if (t < 0.0) {
      char msg[120];
      snprintf(msg, sizeof msg, "point %d: time %g s is negative; times start at 0", k, t);
      return fail(why, cap, "%s", msg);
    }
    if (out->n > 0 && !(t > out->t[out->n - 1])) {
      char msg[160];
      snprintf(msg, sizeof msg, "point %d: time %g s does not increase (previous point at %g s); times must strictly increase",
               k, t, out->t[out->n - 1]);
      return fail(why, cap, "%s", msg);
    }
    if (out->n == TS_SCHEDULE_MAX_POINTS) {
      char msg[120];
      snprintf(msg, sizeof msg, "more than %d points; a schedule holds at most %d", TS_SCHEDULE_MAX_POINTS,
               TS_SCHEDULE_MAX_POINTS);
      return fail(why, cap, "%s", msg);
    }
    out->t[out->n] = t;
    out->v[out->n] = v;
    out->n++;
    if (!comma)
      break;
    p = comma + 1;
  }
  return 0;
}

void tsc_range_text(tsc_range r, char *out, size_t cap)
{
  const char *sp = r.unit && r.unit[0] ? " " : "";
  const char *u = r.unit ? r.unit : "";
  if (r.lo_open)
    snprintf(out, cap, "more than %g and at most %g%s%s", r.lo, r.hi, sp, u);
  else
    snprintf(out, cap, "%g to %g%s%s", r.lo, r.hi, sp, u);
}

int tsc_parse_ranged(const char *text, tsc_range r, double *out, char *why, size_t cap)
{
  char allowed[128], sub[160];
  tsc_range_text(r, allowed, sizeof allowed);
  double v;
  if (tsc_parse_number(text, &v, sub, sizeof sub) != 0) {
    snprintf(why, cap, "%s; %s must be a number, %s", sub, r.what, allowed);
    return -1;
  }
  if (v > r.hi || (r.lo_open ? v <= r.lo : v < r.lo)) {
    snprintf(why, cap, "%s out of range; allowed %s", r.what, allowed);
    return -1;
  }
  *out = v;
  return 0;
}

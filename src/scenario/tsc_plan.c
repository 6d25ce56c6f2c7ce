#include "tsc_plan.h"

#include <ctype.h>
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "ts_alloc.h"
#include "ts_rng.h"
#include "tsc_scenario.h"

const char *const tsc_plan_default_metrics[] = {
  "peaks.abs_yaw_rate_degps", "peaks.abs_vy_mps", "peaks.abs_psi_deg", "peaks.decel_mps2",
  "final.x_m", "final.y_m", "final.psi_deg", "final.vx_mps", "stop.distance_m", NULL
};

/* the unit of a scenario key in its file, as a column suffix (docs/scenarios.md) */
static const char *const units[][2] = {
  { "scenario.duration", "s" }, { "scenario.sample_rate", "Hz" }, { "aircraft.mass", "kg" },
  { "aircraft.cg", "pct_mac" }, { "aircraft.izz", "kgm2" }, { "initial.vx", "mps" }, { "initial.vy", "mps" },
  { "initial.yaw_rate", "degps" }, { "initial.x", "m" }, { "initial.y", "m" }, { "initial.heading", "deg" },
  { "controls.thrust", "pct" }, { "controls.thrust_left", "pct" }, { "controls.thrust_right", "pct" },
  { "controls.steering", "deg" }, { "controls.brake", "pct" }, { "controls.brake_left", "pct" },
  { "controls.brake_right", "pct" }, { "controls.autobrake_from", "s" }, { "controls.reverse", "pct" },
  { "environment.elevation", "m" }, { "environment.isa_deviation", "K" },
  { "environment.contaminant_depth", "mm" },
};

void tsc_format_number(double v, char *buf, size_t cap)
{
  for (int digits = 15; digits <= 17; digits++) {
    snprintf(buf, cap, "%.*g", digits, v);
    if (strtod(buf, NULL) == v)
      return;
  }
}

static char *trim(char *s)
{
  while (*s == ' ' || *s == '\t')
    s++;
  size_t n = strlen(s);
  while (n > 0 && (s[n - 1] == ' ' || s[n - 1] == '\t'))
    s[--n] = '\0';
  return s;
}

/* "name(x, y[, z])" with numbers: returns the count of arguments read (want of them), or -1 */
static int call_args(const char *text, const char *name, double *args, int want, char *why, size_t cap)
{
  const size_t n = strlen(name);
  if (strncmp(text, name, n) != 0 || text[n] != '(')
    return 0;
  const char *close = strrchr(text, ')');
  if (!close || close[1] != '\0') {
    snprintf(why, cap, "%s(...) needs its closing parenthesis at the end", name);
    return -1;
  }
  char inner[256];
  const size_t len = (size_t)(close - text) - n - 1;
  if (len >= sizeof inner) {
    snprintf(why, cap, "%s(...): arguments too long", name);
    return -1;
  }
  memcpy(inner, text + n + 1, len);
  inner[len] = '\0';
  int k = 0;
  char *save = NULL;
  for (char *tok = strtok_r(inner, ",", &save); tok; tok = strtok_r(NULL, ",", &save)) {
    char w[128];
    if (k == want || tsc_parse_number(trim(tok), &args[k], w, sizeof w) != 0) {
      k = -1;
      break;
    }
    k++;
  }
  if (k != want) {
    snprintf(why, cap, "%s takes %d numbers: %s", name, want,
             want == 2 ? (strcmp(name, "normal") == 0 ? "normal(mean, sd)" : "uniform(a, b)") : "triangular(a, mode, b)");
    return -1;
  }
  return want;
}

static int vary_fail(const tsc_ini *ini, const tsc_entry *e, tsc_error *err, const char *why)
{
  return tsc_ini_fail(ini, e, err,
                      "%s; a [vary] value is a list (0, 5, 10), a range a:step:b, normal(mean, sd), "
                      "uniform(a, b) or triangular(a, mode, b)", why);
}

static int read_axis(tsc_ini *ini, tsc_entry *e, tsc_axis *a, tsc_error *err)
{
  memset(a, 0, sizeof *a);
  a->line = e->line;
  const char *dot = strchr(e->key, '.');
  const size_t ok = strspn(e->key, "abcdefghijklmnopqrstuvwxyz0123456789_.");
  if (!dot || dot == e->key || dot[1] == '\0' || strchr(dot + 1, '.') || ok != strlen(e->key))
    return tsc_ini_fail(ini, e, err, "a [vary] key is a scenario key written section.key, e.g. aircraft.mass");
  memcpy(a->section, e->key, (size_t)(dot - e->key));
  strcpy(a->key, dot + 1);
  /* named here, at the plan's line, before any case: a draw would otherwise fail every case */
  char unknown[1024];
  if (tsc_scenario_check_key(a->section, a->key, unknown, sizeof unknown) != 0)
    return tsc_ini_fail(ini, e, err, "%s", unknown);
  const char *unit = NULL;
  for (size_t i = 0; i < sizeof units / sizeof units[0]; i++)
    if (strcmp(units[i][0], e->key) == 0)
      unit = units[i][1];
  const char *v = e->value;
  if (strncmp(v, "shift ", 6) == 0 || strncmp(v, "scale ", 6) == 0) {
    a->op = v[1] == 'h' ? TSC_OP_SHIFT : TSC_OP_SCALE;
    v += 6;
    while (*v == ' ' || *v == '\t')
      v++;
    unit = a->op == TSC_OP_SHIFT ? "shift_s" : "scale";
  }
  snprintf(a->column, sizeof a->column, "%s%s%s", e->key, unit ? "_" : "", unit ? unit : "");

  char why[256] = "";
  int r;
  if ((r = call_args(v, "normal", a->p, 2, why, sizeof why)) != 0) {
    if (r < 0)
      return vary_fail(ini, e, err, why);
    if (!(a->p[1] > 0))
      return tsc_ini_fail(ini, e, err, "the standard deviation must be more than 0");
    a->kind = TSC_AXIS_NORMAL;
    return 0;
  }
  if ((r = call_args(v, "uniform", a->p, 2, why, sizeof why)) != 0) {
    if (r < 0)
      return vary_fail(ini, e, err, why);
    if (!(a->p[0] < a->p[1]))
      return tsc_ini_fail(ini, e, err, "uniform(a, b) needs a < b");
    a->kind = TSC_AXIS_UNIFORM;
    return 0;
  }
  if ((r = call_args(v, "triangular", a->p, 3, why, sizeof why)) != 0) {
    if (r < 0)
      return vary_fail(ini, e, err, why);
    if (!(a->p[0] < a->p[2] && a->p[0] <= a->p[1] && a->p[1] <= a->p[2]))
      return tsc_ini_fail(ini, e, err, "triangular(a, mode, b) needs a <= mode <= b and a < b");
    a->kind = TSC_AXIS_TRIANGULAR;
    return 0;
  }
  if (strchr(v, '(') || strchr(v, ')'))
    return vary_fail(ini, e, err, "unknown distribution");
  /* a range: exactly three numbers a:step:b */
  if (!strchr(v, ',') && strchr(v, ':')) {
    char buf[256];
    if (strlen(v) >= sizeof buf)
      return vary_fail(ini, e, err, "range too long");
    strcpy(buf, v);
    char *c1 = strchr(buf, ':'), *c2 = c1 ? strchr(c1 + 1, ':') : NULL;
    if (!c2 || strchr(c2 + 1, ':'))
      return vary_fail(ini, e, err, "a range is three numbers a:step:b");
    *c1 = *c2 = '\0';
    char w[128];
    if (tsc_parse_number(trim(buf), &a->p[0], w, sizeof w) || tsc_parse_number(trim(c1 + 1), &a->p[1], w, sizeof w)
        || tsc_parse_number(trim(c2 + 1), &a->p[2], w, sizeof w))
      return vary_fail(ini, e, err, "a range is three numbers a:step:b");
    const double span = (a->p[2] - a->p[0]) / a->p[1];
    if (a->p[1] == 0 || span < -1e-9)
      return tsc_ini_fail(ini, e, err, "the step must be non-zero and go from a towards b");
    if (span + 1 > (double)TSC_PLAN_MAX_POINTS)
      return tsc_ini_fail(ini, e, err, "%.0f values; at most %ld on one axis", floor(span + 1e-9) + 1,
                          TSC_PLAN_MAX_POINTS);
    a->n = (long)floor(span + 1e-9) + 1;
    a->kind = TSC_AXIS_RANGE;
    return 0;
  }
  /* a list of values as written (numbers or words, checked by the scenario reader) */
  a->kind = TSC_AXIS_LIST;
  long n = 1;
  for (const char *c = v; *c; c++)
    n += *c == ',';
  if (n > TSC_PLAN_MAX_POINTS)
    return tsc_ini_fail(ini, e, err, "%ld values; at most %ld on one axis", n, TSC_PLAN_MAX_POINTS);
  a->item = ts_malloc((size_t)n * sizeof *a->item);
  if (!a->item)
    return tsc_fail(err, "out of memory reading %s", ini->path);
  const char *s = v;
  for (long i = 0; i < n; i++) {
    const char *end = strchr(s, ',');
    size_t len = end ? (size_t)(end - s) : strlen(s);
    char tmp[TSC_PLAN_VALUE + 64];
    if (len >= sizeof tmp)
      len = sizeof tmp - 1;
    memcpy(tmp, s, len);
    tmp[len] = '\0';
    const char *t = trim(tmp);
    if (t[0] == '\0')
      return vary_fail(ini, e, err, "empty list value");
    if (strlen(t) >= TSC_PLAN_VALUE)
      return tsc_ini_fail(ini, e, err, "value %ld is longer than %d characters", i + 1, TSC_PLAN_VALUE - 1);
    double num;
    if (a->op != TSC_OP_SET && tsc_parse_number(t, &num, why, sizeof why) != 0)
      return tsc_ini_fail(ini, e, err, "a %s takes numbers (value %ld is not one)", a->op == TSC_OP_SHIFT ? "shift" : "scale",
                          i + 1);
    a->item[i] = ts_malloc(strlen(t) + 1);
    if (!a->item[i])
      return tsc_fail(err, "out of memory reading %s", ini->path);
    strcpy(a->item[i], t);
    a->n = i + 1;
    s = end ? end + 1 : s + len;
  }
  return 0;
}

static int read_metrics(tsc_ini *ini, tsc_plan *p, tsc_error *err)
{
  tsc_entry *e = tsc_ini_find(ini, "sweep", "metrics");
  if (!e) {
    for (int i = 0; tsc_plan_default_metrics[i]; i++)
      strcpy(p->metrics[p->nmetrics++], tsc_plan_default_metrics[i]);
    return 0;
  }
  p->metrics_line = e->line;
  const char *s = e->value;
  while (1) {
    const char *end = strchr(s, ',');
    size_t len = end ? (size_t)(end - s) : strlen(s);
    char tmp[256];
    if (len >= sizeof tmp)
      return tsc_ini_fail(ini, e, err, "a metric name longer than %zu characters", sizeof p->metrics[0] - 1);
    memcpy(tmp, s, len);
    tmp[len] = '\0';
    const char *t = trim(tmp);
    const size_t n = strlen(t);
    if (n == 0 || n >= sizeof p->metrics[0] || t[0] == '.' || t[n - 1] == '.' || strstr(t, "..")
        || strspn(t, "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789_.") != n)
      return tsc_ini_fail(ini, e, err,
                          "metrics are dotted paths into summary.json, comma-separated, e.g. "
                          "peaks.abs_yaw_rate_degps, final.y_m, peaks.abs_slip_deg.nose");
    if (p->nmetrics == TSC_PLAN_MAX_METRICS)
      return tsc_ini_fail(ini, e, err, "at most %d metrics", TSC_PLAN_MAX_METRICS);
    for (int i = 0; i < p->nmetrics; i++)
      if (strcmp(p->metrics[i], t) == 0)
        return tsc_ini_fail(ini, e, err, "metric %s given twice", t);
    strcpy(p->metrics[p->nmetrics++], t);
    if (!end)
      break;
    s = end + 1;
  }
  return 0;
}

static int read_sweep(tsc_ini *ini, tsc_plan *p, int has_draws, tsc_error *err)
{
  tsc_entry *e = tsc_ini_find(ini, "sweep", "name");
  if (!e)
    return tsc_ini_fail_missing(ini, "sweep", "name", "the sweep's name, its folder under -o", err);
  const size_t n = strlen(e->value);
  if (n == 0 || n >= sizeof p->name || e->value[0] == '.'
      || strspn(e->value, "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789_-.") != n)
    return tsc_ini_fail(ini, e, err, "a name is 1 to %zu ASCII letters, digits, '_', '-' or '.', not starting with '.'",
                        sizeof p->name - 1);
  strcpy(p->name, e->value);

  e = tsc_ini_find(ini, "sweep", "base");
  if (!e)
    return tsc_ini_fail_missing(ini, "sweep", "base", "the scenario file to vary, relative to the plan", err);
  p->base_line = e->line;
  const char *slash = strrchr(p->path, '/');
  const int dirlen = e->value[0] == '/' || !slash ? 0 : (int)(slash - p->path + 1);
  if (snprintf(p->base, sizeof p->base, "%.*s%s", dirlen, p->path, e->value) >= (int)sizeof p->base)
    return tsc_ini_fail(ini, e, err, "path too long");
  FILE *f = fopen(p->base, "rb");
  if (!f)
    return tsc_ini_fail(ini, e, err, "%s: %s (the path is relative to the plan's folder)", p->base, strerror(errno));
  fclose(f);

  e = tsc_ini_find(ini, "sweep", "seed");
  if (!e && has_draws)
    return tsc_ini_fail_missing(ini, "sweep", "seed", "a whole number 0 to 18446744073709551615; [vary] draws from it", err);
  if (e) {
    const size_t d = strspn(e->value, "0123456789");
    errno = 0;
    const unsigned long long s = strtoull(e->value, NULL, 10);
    if (d == 0 || d != strlen(e->value) || errno == ERANGE)
      return tsc_ini_fail(ini, e, err, "a seed is a whole number 0 to 18446744073709551615");
    p->seed = (uint64_t)s;
  }
  double runs = 1;
  if (tsc_ini_number(ini, "sweep", "runs", 0, (tsc_range){ 1, 1e6, 0, "", "Monte Carlo runs per grid point" }, &runs,
                     err) < 0)
    return -1;
  e = tsc_ini_find(ini, "sweep", "runs");
  if (runs != floor(runs))
    return tsc_ini_fail(ini, e, err, "a whole number of runs");
  if (e && runs > 1 && !has_draws)
    return tsc_ini_fail(ini, e, err, "runs > 1 repeat the same case without a distribution in [vary]");
  p->runs = (long)runs;
  return read_metrics(ini, p, err);
}

static int plan_build(tsc_plan *p, tsc_ini *ini, int rc, tsc_error *err);

int tsc_plan_load(const char *path, tsc_plan *p, tsc_error *err)
{
  memset(p, 0, sizeof *p);
  if (snprintf(p->path, sizeof p->path, "%s", path) >= (int)sizeof p->path)
    return tsc_fail(err, "%s: path too long", path);
  tsc_ini ini;
  const int rc = tsc_ini_load(&ini, p->path, err);
  return plan_build(p, &ini, rc, err);
}

int tsc_plan_parse(const char *name, const char *text, size_t len, tsc_plan *p, tsc_error *err)
{
  memset(p, 0, sizeof *p);
  if (snprintf(p->path, sizeof p->path, "%s", name) >= (int)sizeof p->path)
    return tsc_fail(err, "%s: path too long", name);
  tsc_ini ini;
  const int rc = tsc_ini_parse(&ini, p->path, text, len, err);
  return plan_build(p, &ini, rc, err);
}

/* Validates a parsed plan into p; frees ini. rc is the parse result. */
static int plan_build(tsc_plan *p, tsc_ini *ini_p, int rc, tsc_error *err)
{
  static const char *const k_sweep[] = { "base", "name", "seed", "runs", "metrics", "description", NULL };
  static const char *const m_sweep[] = { "metrics", "description", NULL };
  static const tsc_schema schema[] = { { "sweep", k_sweep, m_sweep }, { "vary", NULL, NULL } };
  tsc_ini ini = *ini_p;
  if (rc == 0)
    rc = tsc_ini_check_schema(&ini, schema, 2, err);
  int has_draws = 0;
  p->ngrid = 1;
  for (int i = 0; rc == 0 && i < ini.count; i++) {
    tsc_entry *e = &ini.entries[i];
    if (strcmp(e->section, "vary") != 0)
      continue;
    if (p->naxes == TSC_PLAN_MAX_AXES) {
      rc = tsc_ini_fail(&ini, e, err, "at most %d [vary] lines", TSC_PLAN_MAX_AXES);
      break;
    }
    tsc_axis *a = &p->axes[p->naxes++];
    rc = read_axis(&ini, e, a, err);
    if (rc == 0 && a->n > 0) {
      if ((double)p->ngrid * (double)a->n > (double)TSC_PLAN_MAX_CASES)
        rc = tsc_ini_fail(&ini, e, err, "the grid would have %.0f points; at most %ld cases",
                          (double)p->ngrid * (double)a->n, TSC_PLAN_MAX_CASES);
      p->ngrid *= a->n;
    }
    has_draws |= a->n == 0;
  }
  if (rc == 0)
    rc = read_sweep(&ini, p, has_draws, err);
  if (rc == 0 && (double)p->ngrid * (double)p->runs > (double)TSC_PLAN_MAX_CASES)
    rc = tsc_ini_fail(&ini, tsc_ini_find(&ini, "sweep", "runs"), err, "%ld grid points x %ld runs: at most %ld cases",
                      p->ngrid, p->runs, TSC_PLAN_MAX_CASES);
  if (rc == 0) {
    p->ncases = p->ngrid * p->runs;
    long stride = 1;
    for (int i = p->naxes - 1; i >= 0; i--)
      if (p->axes[i].n > 0) {
        p->axes[i].stride = stride;
        stride *= p->axes[i].n;
      }
  }
  tsc_ini_free(&ini);
  return rc;
}

void tsc_plan_free(tsc_plan *p)
{
  for (int i = 0; i < p->naxes; i++) {
    tsc_axis *a = &p->axes[i];
    if (a->item)
      for (long j = 0; j < a->n; j++)
        ts_free(a->item[j]);
    ts_free(a->item);
    a->item = NULL;
  }
  p->naxes = 0;
}

int tsc_plan_case(const tsc_plan *p, long k, char values[][TSC_PLAN_VALUE])
{
  if (k < 0 || k >= p->ncases)
    return -1;
  const long g = k / p->runs;
  for (int i = 0; i < p->naxes; i++) {
    const tsc_axis *a = &p->axes[i];
    const uint64_t s = (uint64_t)i, K = (uint64_t)k;
    double v = 0;
    switch (a->kind) {
    case TSC_AXIS_LIST:
      snprintf(values[i], TSC_PLAN_VALUE, "%s", a->item[(g / a->stride) % a->n]);
      continue;
    case TSC_AXIS_RANGE: {
      const long j = (g / a->stride) % a->n;
      v = a->p[0] + (double)j * a->p[1];
      if (j == a->n - 1 && fabs(v - a->p[2]) <= 1e-9 * fabs(a->p[1]))
        v = a->p[2];   /* the end as written, not 0.30000000000000004 */
      break;
    }
    case TSC_AXIS_NORMAL: v = ts_rng_normal(p->seed, K, s, a->p[0], a->p[1]); break;
    case TSC_AXIS_UNIFORM: v = ts_rng_uniform(p->seed, K, s, a->p[0], a->p[1]); break;
    case TSC_AXIS_TRIANGULAR: v = ts_rng_triangular(p->seed, K, s, a->p[0], a->p[1], a->p[2]); break;
    }
    if (v == 0)
      v = 0;   /* no "-0" */
    tsc_format_number(v, values[i], TSC_PLAN_VALUE);
  }
  return 0;
}

static int put(char *out, size_t cap, size_t *n, double t, double v)
{
  char a[40], b[40];
  tsc_format_number(t == 0 ? 0.0 : t, a, sizeof a);
  tsc_format_number(v == 0 ? 0.0 : v, b, sizeof b);
  const int w = snprintf(out + *n, cap - *n, "%s%s:%s", *n ? ", " : "", a, b);
  if (w < 0 || (size_t)w >= cap - *n)
    return -1;
  *n += (size_t)w;
  return 0;
}

int tsc_plan_apply(const tsc_axis *a, const char *base, const char *v, char *out, size_t cap, char *why, size_t wcap)
{
  if (a->op == TSC_OP_SET) {
    if (snprintf(out, cap, "%s", v) >= (int)cap) {
      snprintf(why, wcap, "value too long");
      return -1;
    }
    return 0;
  }
  ts_schedule s;
  double d;
  char w[256];
  if (!base || tsc_parse_schedule(base, &s, w, sizeof w) != 0) {
    snprintf(why, wcap, "%s needs a schedule or a number in the base scenario (%s)", a->op == TSC_OP_SHIFT ? "shift" : "scale",
             base ? w : "it has none");
    return -1;
  }
  if (tsc_parse_number(v, &d, w, sizeof w) != 0) {
    snprintf(why, wcap, "%s", w);
    return -1;
  }
  size_t n = 0;
  int rc = 0;
  out[0] = '\0';
  if (a->op == TSC_OP_SCALE) {
    for (int i = 0; i < s.n && rc == 0; i++)
      rc = put(out, cap, &n, s.t[i], s.v[i] * d);
  } else if (s.n == 1) {
    rc = put(out, cap, &n, s.t[0] + (d > 0 ? d : 0), s.v[0]);
  } else {
    /* s'(t) = s(t - d): the points move by d; a point moved before 0 gives way to s'(0) = s(-d) */
    if (s.t[0] + d < 0)
      rc = put(out, cap, &n, 0.0, ts_schedule_eval(&s, -d));
    for (int i = 0; i < s.n && rc == 0; i++)
      if (s.t[i] + d >= 0 && !(n > 0 && s.t[i] + d == 0))
        rc = put(out, cap, &n, s.t[i] + d, s.v[i]);
  }
  if (rc != 0)
    snprintf(why, wcap, "the %s schedule is longer than %zu characters", a->op == TSC_OP_SHIFT ? "shifted" : "scaled", cap - 1);
  return rc;
}

void tsc_plan_overrides(const tsc_plan *p, char values[][TSC_PLAN_VALUE], tsc_override *ov)
{
  for (int i = 0; i < p->naxes; i++)
    ov[i] = (tsc_override){ p->axes[i].section, p->axes[i].key, values[i], p->path, p->axes[i].line };
}

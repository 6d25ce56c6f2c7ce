/* tsc_plan.h: a sweep plan (sweeps/NAME.ini, docs/sweeps.md) read and validated like a scenario,
 * with file:line errors, and its cases enumerated.
 *
 *   [sweep]  base = SCENARIO (relative to the plan's folder), name, seed, runs (default 1),
 *            metrics = dotted paths into summary.json, comma-separated
 *   [vary]   section.key = a list (0, 5, 10), a range a:step:b (b included), normal(mean, sd),
 *            uniform(a, b) or triangular(a, mode, b)
 *
 * Lists and ranges are grid axes, in file order, the first one varying slowest; distributions
 * draw once per case. Case K (0-based) is grid point K / runs, run K % runs, and the draw of the
 * vary line numbered j (0-based among the [vary] lines) comes from ts_rng (seed, K, stream 2j and
 * 2j + 1) alone: the same case is the same scenario whichever machine or thread runs it.
 * Values are in the scenario file's units (kg, % MAC, deg, ...), passed to it as text. */
#ifndef TSC_PLAN_H
#define TSC_PLAN_H

#include <stddef.h>
#include <stdint.h>

#include "tsc_error.h"
#include "tsc_ini.h"

#define TSC_PLAN_MAX_AXES 16
#define TSC_PLAN_MAX_METRICS 32
#define TSC_PLAN_MAX_CASES 10000000L
#define TSC_PLAN_MAX_POINTS 1000000L    /* values of one list or range */
#define TSC_PLAN_VALUE 48               /* bytes of a value's text */

typedef enum tsc_axis_kind {
  TSC_AXIS_LIST, TSC_AXIS_RANGE, TSC_AXIS_NORMAL, TSC_AXIS_UNIFORM, TSC_AXIS_TRIANGULAR
} tsc_axis_kind;

/* What a [vary] value does to its key: sets it, or (for a schedule) shifts it in time by the
 * value in seconds, s'(t) = s(t - d), or scales its values by the value: "shift normal(0, 0.3)",
 * "scale 0.9, 1, 1.1". */
typedef enum tsc_axis_op { TSC_OP_SET, TSC_OP_SHIFT, TSC_OP_SCALE } tsc_axis_op;

typedef struct tsc_axis {
  char section[64], key[64];
  tsc_axis_op op;
  char column[160];    /* results.csv column: "aircraft.mass_kg" (the file's unit appended, if any),
                          "controls.steering_shift_s", "controls.thrust_scale" */
  int line;            /* of the [vary] line */
  tsc_axis_kind kind;
  long n;              /* values of a list or range; 0 for a distribution */
  long stride;         /* grid points between successive values of this axis */
  char **item;         /* list: the n values as written */
  double p[3];         /* range: a, step, b; normal: mean, sd; uniform: a, b; triangular: a, mode, b */
} tsc_axis;

typedef struct tsc_plan {
  char path[4096];
  char base[4096];     /* the scenario, resolved against the plan's folder */
  int base_line;
  char name[64];       /* names the sweep's folder DIR/NAME */
  uint64_t seed;
  long runs;           /* cases per grid point */
  long ngrid;          /* grid points (1 without lists or ranges) */
  long ncases;         /* ngrid * runs */
  int naxes;
  tsc_axis axes[TSC_PLAN_MAX_AXES];
  int nmetrics;
  char metrics[TSC_PLAN_MAX_METRICS][128];
  int metrics_line;    /* of [sweep] metrics; 0: the default metrics */
} tsc_plan;

/* The metrics without a `metrics` key. */
extern const char *const tsc_plan_default_metrics[];

/* Reads and validates path. Returns 0, or -1 with "PLAN:LINE: [section] key = value: ..." in err.
 * Free with tsc_plan_free either way. */
int tsc_plan_load(const char *path, tsc_plan *p, tsc_error *err);
void tsc_plan_free(tsc_plan *p);

/* The same for a plan held in memory; `name` stands for the file in messages and its folder is
 * where `base` is looked for. */
int tsc_plan_parse(const char *name, const char *text, size_t len, tsc_plan *p, tsc_error *err);

/* Case k's value of each axis as text into values[0 .. naxes-1] (numbers as the shortest text
 * that reads back to the same double). Returns 0, or -1 when k is out of range. */
int tsc_plan_case(const tsc_plan *p, long k, char values[][TSC_PLAN_VALUE]);

/* The overrides of a case (ov[0 .. naxes-1]), pointing into values and p: the plan's lines. */
void tsc_plan_overrides(const tsc_plan *p, char values[][TSC_PLAN_VALUE], tsc_override *ov);

/* The text case value v gives axis a's key: v itself (TSC_OP_SET), or the base scenario's value
 * base (a schedule "t:v, ..." or a number) shifted or scaled by v. Returns 0, or -1 with the
 * reason in why (base not a schedule, the result too long for cap). */
int tsc_plan_apply(const tsc_axis *a, const char *base, const char *v, char *out, size_t cap, char *why, size_t wcap);

/* v as the shortest %.{15,16,17}g text that strtod reads back as v. */
void tsc_format_number(double v, char *buf, size_t cap);

#endif

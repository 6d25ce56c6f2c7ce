/* tsp_sweep.h: `taxisim sweep` as library calls: a plan's cases (tsc_plan) simulated, summary
 * only, each to its own file, on N threads of this process or one case per call for a scheduler.
 *
 *   DIR/NAME/sweep.json            the plan's shape: case count, value columns, metrics
 *   DIR/NAME/cases/K/summary.json  case K: the run's summary plus "sweep": {case, values[, error]}
 *   DIR/NAME/cases/K/trajectory.csv  its samples, when asked (o->csv)
 *   DIR/NAME/results.csv           tsp_sweep_merge: one row per case
 *
 * Every file is written under a temporary name and renamed (tso_file), so a killed case leaves
 * no summary.json and a re-run (which skips cases that have one, unless forced) completes it.
 * A case whose scenario fails validation or integration is a result too: its summary.json holds
 * the error, and its row in results.csv an `error` text. Case K is the same scenario whatever
 * ran it (tsc_plan.h), and a case's file depends only on the case: -j 2, GNU parallel and a
 * Slurm array give the same bytes. */
#ifndef TSP_SWEEP_H
#define TSP_SWEEP_H

#include <stddef.h>

#include "tsc_plan.h"
#include "tsc_scenario.h"

#define TSP_SWEEP_JSON_MAX (16u << 20) /* [bytes] a sweep.json or a case's summary.json: far above either */

typedef struct tsp_sweep_options {
  const char *out_dir;        /* NULL: "out" */
  const char *assets;         /* aircraft search folder, may be NULL */
  int jobs;                   /* threads; 0 or 1: this one */
  int force;                  /* run cases that have a result already */
  int csv;                    /* also DIR/NAME/cases/K/trajectory.csv */
  int (*interrupted)(void *user);  /* polled during each case; may be NULL */
  void *user;
  /* told of each case, one call at a time: status 0 ran, 1 failed (a row with an error), 2 skipped */
  void (*done)(void *user, long k, int status, const char *msg);
} tsp_sweep_options;

typedef struct tsp_sweep {
  tsc_plan plan;
  char *base_text;            /* the base scenario's bytes, parsed once per case with overrides */
  size_t base_len;
  char *base_value[TSC_PLAN_MAX_AXES]; /* the base's value of each shift or scale axis, else NULL */
  char dir[4096];             /* DIR/NAME */
} tsp_sweep;

typedef struct tsp_sweep_counts {
  long ran, failed, skipped;
} tsp_sweep_counts;

/* Loads and checks the plan: its base alone, then each list value and each range's ends alone,
 * through the scenario reader (errors name the plan's line). Returns 0, or -1 with the message
 * (bad input). Close either way. */
int tsp_sweep_open(tsp_sweep *s, const char *plan_path, const tsp_sweep_options *o, char *err, size_t cap);
void tsp_sweep_close(tsp_sweep *s);

/* Whether metric (a dotted path) names a value that a case's summary.json can hold: a summary's
 * (tso_summary_check_path: a value that applies to some runs only passes) or sweep.case,
 * sweep.error, sweep.values.COLUMN of this plan. The plan's metrics are checked by
 * tsp_sweep_open ("PLAN:LINE: [sweep] metrics: unknown metric ..."). Returns 0; -1 when no case
 * can have it, -2 when it names a group or a list; with the reason and what is there in why. */
int tsp_sweep_check_metric(const tsp_sweep *s, const char *metric, char *why, size_t cap);

/* Makes DIR/NAME and writes sweep.json; a folder that holds another plan's sweep.json is refused
 * unless o->force. Returns 0, -1 runtime failure, -2 another sweep's folder. */
int tsp_sweep_prepare(tsp_sweep *s, const tsp_sweep_options *o, char *err, size_t cap);

/* Runs cases first .. last (inclusive) on o->jobs threads. Returns 0 (cases that failed are
 * counted, not errors), -1 when a result could not be written, -2 when interrupted. */
int tsp_sweep_run(tsp_sweep *s, long first, long last, const tsp_sweep_options *o, tsp_sweep_counts *c, char *err,
                  size_t cap);

/* The JSON of case k into a new string (ts_free it): the summary and "sweep", or the error; with
 * csv (a path, may be NULL) also every sample there, as `taxisim simulate` writes it. NULL when
 * out of memory. *failed is set when the case failed; -2 in *failed when interrupted. */
char *tsp_sweep_case_json(const tsp_sweep *s, long k, const char *assets, const char *csv,
                          int (*interrupted)(void *user), void *user, int *failed);

/* Case k's scenario (the base with the case's values), named "case_K", for rendering it as
 * `taxisim run` does. Returns 0, or -1 with the reader's message. */
int tsp_sweep_scenario(const tsp_sweep *s, long k, const char *assets, tsc_scenario *sc, char *err, size_t cap);

/* Among the cases of dir (DIR/NAME) that ran without an error, the one whose metric (a dotted
 * path into summary.json, a number) is largest; the lowest index on a tie. Returns 0 with *k and
 * *value, or -1 with the reason (no case has it). */
int tsp_sweep_worst(const char *dir, const char *metric, long *k, double *value, char *err, size_t cap);

/* DIR/NAME/results.csv from sweep.json and every cases/K/summary.json there:
 *   case,<value columns>,<metrics>,error
 * Numbers round-trip (shortest %.17g), booleans 1 or 0, an absent or null metric an empty cell.
 * Returns 0 when every case was there, 1 when some were missing (their rows are left out and
 * "missing cases: 3, 7-9" is in err; results.csv is still written), -1 on failure. */
int tsp_sweep_merge(const char *dir, long *rows, char *err, size_t cap);

#endif

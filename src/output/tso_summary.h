/* tso_summary.h: key figures of a run as JSON (cJSON): peaks, final state and the resolved model
 * parameters, so that others can check the physics. Degrees and deg/s, labelled in each key.
 * Takes the model and plain metadata, not the scenario: output does not depend on its reader. */
#ifndef TSO_SUMMARY_H
#define TSO_SUMMARY_H

#include "ts_stats.h"

/* What the summary names besides the numbers. */
typedef struct tso_summary_meta {
  const char *scenario;       /* the scenario's name */
  const char *description;
  const char *aircraft_type;  /* "a319" */
  const char *aircraft_name;  /* "Airbus A319-100" */
  const char *engine;         /* "CFM56-5B5/P" */
} tso_summary_meta;

/* A newly allocated, formatted JSON text ending in a newline, or NULL when out of memory. */
char *tso_summary_json(const tso_summary_meta *meta, const ts_model *m, const ts_stats *st);

/* Whether a dotted path ("final.y_m", "peaks.abs_slip_deg.nose") names a value that a summary
 * can hold: checked against the keys of a run that has every optional part, so that a value some
 * runs lack (stop.distance_m of a run that never stops, pavement.* without an [airport]) passes
 * and a typo does not. Returns 0 for a number, flag or text; -1 when no summary has it; -2 when
 * it names a group (an object) or a list; with the reason and what is there in why. */
int tso_summary_check_path(const char *path, char *why, size_t cap);

/* The friction-bound warning of a run whose tyres went over the bound (only the linear law can):
 * one line, without a newline, naming each gear with the first time and the largest use. Returns
 * 1 and fills buf when there is one, else 0. */
int tso_summary_warning(const ts_stats *st, char *buf, size_t cap);

#endif

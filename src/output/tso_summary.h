/* tso_summary.h: key figures of a run as JSON (cJSON): peaks, final state and the resolved model
 * parameters, so that others can check the physics. Degrees and deg/s, labelled in each key. */
#ifndef TSO_SUMMARY_H
#define TSO_SUMMARY_H

#include "ts_stats.h"
#include "tsc_scenario.h"

/* A newly allocated, formatted JSON text ending in a newline, or NULL when out of memory. */
char *tso_summary_json(const tsc_scenario *sc, const ts_stats *st);

#endif

/* tsp_simulate.h: a scenario simulated to its files: the CSV of every sample and the JSON
 * summary, each written under a temporary name, both renamed only when both are whole (so a
 * failure on one leaves the other's old file too), and optionally the samples kept in memory for
 * rendering. */
#ifndef TSP_SIMULATE_H
#define TSP_SIMULATE_H

#include <stddef.h>

#include "ts_stats.h"
#include "ts_trajectory.h"
#include "tsc_scenario.h"
#include "tso_summary.h"

typedef struct tsp_sim_files {
  const char *csv;            /* path, "-" = standard output, NULL = none */
  const char *summary;        /* path, NULL = none */
} tsp_sim_files;

/* The summary's metadata from a scenario. */
tso_summary_meta tsp_summary_meta(const tsc_scenario *sc);

/* Simulates sc into the files, tr (may be NULL: not kept) and st (may be NULL). A reader that
 * closes a pipe early (`| head`) is no failure: writing stops, the rest still runs. Returns 0;
 * -1 with the reason in err and nothing written; -2 when interrupted (polled each sample), with
 * nothing written. */
int tsp_simulate(const tsc_scenario *sc, const tsp_sim_files *files, ts_trajectory *tr, ts_stats *st,
                 int (*interrupted)(void *user), void *user, char *err, size_t cap);

#endif

#include "tsp_simulate.h"

#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "ts_alloc.h"
#include "ts_sim.h"
#include "tso_csv.h"
#include "tso_file.h"

tso_summary_meta tsp_summary_meta(const tsc_scenario *sc)
{
  return (tso_summary_meta){ sc->name, sc->description, sc->aircraft_type, sc->aircraft.name, sc->aircraft.engine };
}

int tsp_simulate(const tsc_scenario *sc, const tsp_sim_files *files, ts_trajectory *tr, ts_stats *st_out,
                 int (*interrupted)(void *user), void *user, char *err, size_t cap)
{
  tso_file csv = { 0 }, sum = { 0 };
  int have_csv = 0, have_sum = 0, rc = -1;
  ts_sim sim;
  if (ts_sim_init(&sim, &sc->model) != 0) {
    snprintf(err, cap, "cannot allocate the integrator (out of memory)");
    return -1;
  }
  if (files && files->csv) {
    if (tso_file_open(&csv, files->csv, err, cap) != 0)
      goto done;
    have_csv = 1;
  }
  if (files && files->summary) {
    if (tso_file_open(&sum, files->summary, err, cap) != 0)
      goto done;
    have_sum = 1;
  }
  ts_stats st;
  ts_stats_init(&st);
  ts_excursion_init(&st.pavement, &sc->model);
  int io = have_csv ? tso_csv_header(csv.f) : 0, io_errno = io < 0 ? errno : 0;
  /* a reader that leaves early (`| head`) is no failure: stop writing, finish the summary */
  int reader_gone = io < 0 && csv.through && io_errno == EPIPE;
  ts_sample smp;
  ts_sim_status s;
  while ((s = ts_sim_next(&sim, &smp)) == TS_SIM_SAMPLE) {
    ts_stats_add(&st, &smp);
    if (have_csv && io >= 0 && (io = tso_csv_row(csv.f, &smp)) < 0) {
      io_errno = errno;
      reader_gone = csv.through && io_errno == EPIPE;
    }
    if (tr && ts_trajectory_push(tr, &smp) != 0) {
      snprintf(err, cap, "out of memory holding the trajectory (%zu samples)", tr->n);
      goto done;
    }
    if (interrupted && interrupted(user)) {
      snprintf(err, cap, "interrupted; no output written");
      rc = -2;
      goto done;
    }
    if (io < 0 && !reader_gone)
      break;
  }
  if (io < 0 && !reader_gone) {
    snprintf(err, cap, "%s: write failed: %s", tso_file_name(&csv), strerror(io_errno));
    goto done;
  }
  if (s == TS_SIM_ERROR) {
    snprintf(err, cap, "integration failed at t = %.3f s: %s", sim.state.t, ts_sim_error(&sim));
    goto done;
  }
  if (have_sum) {
    const tso_summary_meta meta = tsp_summary_meta(sc);
    char *json = tso_summary_json(&meta, &sc->model, &st);
    if (!json) {
      snprintf(err, cap, "out of memory writing the summary");
      goto done;
    }
    const int bad = fputs(json, sum.f) < 0;
    const int saved = errno;
    ts_free(json);
    if (bad) {
      snprintf(err, cap, "%s: write failed: %s", tso_file_name(&sum), strerror(saved));
      goto done;
    }
  }
  /* all or nothing: both finished (a summary on /dev/full fails here) before either is renamed */
  if (have_csv && reader_gone) {
    have_csv = 0;
    tso_file_abort(&csv);
  } else if (have_csv && tso_file_finish(&csv, err, cap) != 0) {
    if (!(csv.through && csv.error == EPIPE))
      goto done;
    have_csv = 0;
  }
  if (have_sum && tso_file_finish(&sum, err, cap) != 0)
    goto done;
  if (have_csv) {
    have_csv = 0;
    if (tso_file_publish(&csv, err, cap) != 0)
      goto done;
  }
  if (have_sum) {
    have_sum = 0;
    if (tso_file_publish(&sum, err, cap) != 0)
      goto done;
  }
  if (st_out)
    *st_out = st;
  rc = 0;
done:
  if (have_csv)
    tso_file_abort(&csv);
  if (have_sum)
    tso_file_abort(&sum);
  ts_sim_free(&sim);
  return rc;
}

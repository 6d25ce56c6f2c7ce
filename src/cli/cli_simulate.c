/* taxisim simulate: scenario -> validated model -> samples -> CSV (+ JSON summary). */
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cli.h"
#include "ts_sim.h"
#include "ts_stats.h"
#include "tsc_scenario.h"
#include "tso_csv.h"
#include "tso_file.h"
#include "tso_summary.h"

void cli_simulate_help(void)
{
  printf("usage: taxisim simulate SCENARIO [-o FILE.csv] [--summary FILE.json] [--assets DIR]\n"
         "\n"
         "Simulates SCENARIO (an INI file, see docs/scenarios.md) and writes every sample as CSV:\n"
         "  " "t_s,x_m,y_m,psi_deg,vx_mps,... (a unit in each column name; docs/model.md)\n"
         "\n"
         "  -o FILE          write the CSV to FILE instead of standard output\n"
         "  --summary FILE   also write key figures and resolved model parameters as JSON\n"
         "  --assets DIR     look for aircraft files in DIR/aircraft/ first\n"
         "                   (then $TAXISIM_ASSETS, the install prefix, the source tree)\n"
         "\n"
         "Files are written under a temporary name and renamed when complete; on any error no\n"
         "output file is created or changed. Exit status: 0 ok, 1 runtime failure, 2 bad input.\n");
}

typedef struct sim_args {
  const char *scenario, *csv, *summary, *assets;
} sim_args;

static int parse_args(int argc, char **argv, sim_args *a)
{
  memset(a, 0, sizeof *a);
  a->csv = "-";
  for (int i = 1; i < argc; i++) {
    const char *o = argv[i];
    const char **dst = NULL;
    if (strcmp(o, "-o") == 0 || strcmp(o, "--output") == 0)
      dst = &a->csv;
    else if (strcmp(o, "--summary") == 0)
      dst = &a->summary;
    else if (strcmp(o, "--assets") == 0)
      dst = &a->assets;
    else if (strcmp(o, "-h") == 0 || strcmp(o, "--help") == 0) {
      cli_simulate_help();
      exit(CLI_OK);
    } else if (o[0] == '-' && o[1] != '\0') {
      fprintf(stderr, "taxisim simulate: unknown option '%s'; see 'taxisim help simulate'\n", o);
      return -1;
    } else if (!a->scenario) {
      a->scenario = o;
      continue;
    } else {
      fprintf(stderr, "taxisim simulate: one scenario at a time ('%s' is extra)\n", o);
      return -1;
    }
    if (i + 1 >= argc) {
      fprintf(stderr, "taxisim simulate: option '%s' needs a value\n", o);
      return -1;
    }
    *dst = argv[++i];
  }
  if (!a->scenario) {
    fprintf(stderr, "usage: taxisim simulate SCENARIO [-o FILE.csv] [--summary FILE.json]\n");
    return -1;
  }
  return 0;
}

int cli_simulate(int argc, char **argv)
{
  sim_args a;
  if (parse_args(argc, argv, &a) != 0)
    return CLI_USAGE;

  tsc_scenario *sc = malloc(sizeof *sc);
  if (!sc) {
    fprintf(stderr, "taxisim: out of memory\n");
    return CLI_RUNTIME;
  }
  tsc_error err;
  if (tsc_scenario_load(a.scenario, a.assets, sc, &err) != 0) {
    fprintf(stderr, "taxisim: %s\n", err.msg);
    free(sc);
    return CLI_USAGE;
  }
  cli_install_signals();

  int rc = CLI_RUNTIME;
  char msg[4200] = "";
  tso_file csv = { 0 }, sum = { 0 };
  ts_sim sim;
  int sim_ok = ts_sim_init(&sim, &sc->model) == 0;
  if (!sim_ok) {
    snprintf(msg, sizeof msg, "cannot allocate the integrator");
    goto done;
  }
  if (tso_file_open(&csv, a.csv, msg, sizeof msg) != 0)
    goto done;
  if (a.summary && tso_file_open(&sum, a.summary, msg, sizeof msg) != 0)
    goto done;

  ts_stats st;
  ts_stats_init(&st);
  int io = tso_csv_header(csv.f);
  ts_sample smp;
  ts_sim_status s;
  int io_errno = io < 0 ? errno : 0;
  while (io >= 0 && (s = ts_sim_next(&sim, &smp)) == TS_SIM_SAMPLE) {
    ts_stats_add(&st, &smp);
    io = tso_csv_row(csv.f, &smp);
    if (io < 0)
      io_errno = errno;
    if (cli_interrupted())
      break;
  }
  if (cli_interrupted()) {
    snprintf(msg, sizeof msg, "interrupted; no output written");
    rc = 128 + cli_interrupted();
    goto done;
  }
  if (io < 0) {
    snprintf(msg, sizeof msg, "%s: write failed: %s", csv.is_stdout ? "standard output" : csv.path, strerror(io_errno));
    goto done;
  }
  if (s == TS_SIM_ERROR) {
    snprintf(msg, sizeof msg, "%s: integration failed at t = %.3f s: %s", a.scenario, sim.state.t,
             ts_sim_error(&sim));
    goto done;
  }
  if (tso_file_commit(&csv, msg, sizeof msg) != 0)
    goto done;
  char warning[512];
  if (tso_summary_warning(&st, warning, sizeof warning))
    fprintf(stderr, "taxisim: %s: warning: %s\n", sc->name, warning);
  if (a.summary) {
    char *json = tso_summary_json(sc, &st);
    if (!json) {
      snprintf(msg, sizeof msg, "out of memory writing the summary");
      goto done;
    }
    int bad = fputs(json, sum.f) < 0;
    const int saved = errno;
    free(json);
    if (bad) {
      snprintf(msg, sizeof msg, "%s: write failed: %s", sum.path, strerror(saved));
      goto done;
    }
    if (tso_file_commit(&sum, msg, sizeof msg) != 0)
      goto done;
  }
  rc = CLI_OK;

done:
  if (rc != CLI_OK) {
    tso_file_abort(&csv);
    tso_file_abort(&sum);
    fprintf(stderr, "taxisim: %s\n", msg);
  }
  if (sim_ok)
    ts_sim_free(&sim);
  free(sc);
  return rc;
}

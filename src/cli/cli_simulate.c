/* taxisim simulate: scenario -> validated model -> samples -> CSV (+ JSON summary). */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "cli.h"
#include "ts_alloc.h"
#include "tsp_simulate.h"

typedef struct sim_values {
  const char *csv, *summary, *assets;
} sim_values;

#define V(m) offsetof(sim_values, m)
static const cli_option options[] = {
  { "--output", 'o', CLI_PATH, "FILE", V(csv), 0, 0, NULL, NULL,
    "write the CSV to FILE instead of standard output (- is standard output)" },
  { "--summary", 0, CLI_PATH, "FILE", V(summary), 0, 0, NULL, NULL,
    "also write key figures and resolved model parameters as JSON" },
  { "--assets", 0, CLI_PATH, "DIR", V(assets), 0, 0, NULL, NULL,
    "look for aircraft files in DIR/aircraft/ first\n(then $TAXISIM_ASSETS, the install prefix, the source tree)" },
};
#undef V

const cli_command cli_simulate_command = {
  "simulate", "SCENARIO", 1, 1,
  "Simulates SCENARIO (an INI file, see docs/scenarios.md) and writes every sample as CSV:\n"
  "  t_s,x_m,y_m,psi_deg,vx_mps,... (a unit in each column name; docs/model.md)",
  options, (int)(sizeof options / sizeof options[0]),
  "Files are written under a temporary name and renamed when complete; on any error no output\n"
  "file is created or changed. FIFOs, devices and /dev/stdout are written through. A reader that\n"
  "stops early (| head) is no error. Exit status: 0 ok, 1 runtime failure, 2 bad input."
};

static int interrupted(void *user)
{
  (void)user;
  return cli_interrupted();
}

/* the CSV and the summary on one regular file (or one new name): the second would replace the first */
static int one_file(const char *a, const char *b)
{
  if (!a || !b || strcmp(a, "-") == 0 || strcmp(b, "-") == 0)
    return 0;
  struct stat sa, sb;
  const int ea = stat(a, &sa) == 0, eb = stat(b, &sb) == 0;
  if (ea && eb)
    return S_ISREG(sa.st_mode) && sa.st_dev == sb.st_dev && sa.st_ino == sb.st_ino;
  return !ea && !eb && strcmp(a, b) == 0;
}

int cli_simulate(int argc, char **argv)
{
  sim_values v = { 0 };
  const char *scenario = NULL;
  int n = 0;
  const int pr = cli_parse(&cli_simulate_command, argc, argv, &v, &scenario, &n);
  if (pr != 0)
    return pr > 0 ? CLI_OK : CLI_USAGE;
  if (cli_check_folder("simulate", "--assets", v.assets) != 0)
    return CLI_USAGE;
  tsc_scenario *sc = ts_malloc(sizeof *sc);
  if (!sc) {
    fprintf(stderr, "taxisim: out of memory\n");
    return CLI_RUNTIME;
  }
  tsc_error err;
  if (tsc_scenario_load(scenario, v.assets, sc, &err) != 0) {
    fprintf(stderr, "taxisim: %s\n", err.msg);
    ts_free(sc);
    return CLI_USAGE;
  }
  /* an output that is an input would replace what was read; two outputs on one file, each other */
  const cli_input in[] = { { scenario, "the scenario" }, { sc->aircraft_path, "the aircraft file" },
                           { sc->outline_path, "the aircraft's outline" },
                           { sc->airport_path[0] ? sc->airport_path : NULL, "the airport file" } };
  const int nin = (int)(sizeof in / sizeof in[0]);
  char label[4200];
  snprintf(label, sizeof label, "-o %s", v.csv ? v.csv : "");
  int bad = cli_check_output("simulate", label, v.csv, in, nin) != 0;
  snprintf(label, sizeof label, "--summary %s", v.summary ? v.summary : "");
  bad = bad || cli_check_output("simulate", label, v.summary, in, nin) != 0;
  if (!bad && one_file(v.csv, v.summary)) {
    fprintf(stderr, "taxisim simulate: -o %s and --summary %s are one file; give each its own\n", v.csv, v.summary);
    bad = 1;
  }
  if (bad) {
    ts_free(sc);
    return CLI_USAGE;
  }
  cli_install_signals();
  char msg[4400] = "";
  const tsp_sim_files files = { v.csv ? v.csv : "-", v.summary };
  ts_stats st;
  const int r = tsp_simulate(sc, &files, NULL, &st, interrupted, NULL, msg, sizeof msg);
  char warning[512];
  if (r == 0 && tso_summary_warning(&st, warning, sizeof warning))
    fprintf(stderr, "taxisim: %s: warning: %s\n", sc->name, warning);
  ts_free(sc);
  if (r == 0)
    return CLI_OK;
  fprintf(stderr, "taxisim: %s%s%s\n", r == -1 ? scenario : "", r == -1 ? ": " : "", msg);
  return r == -2 ? 128 + cli_interrupted() : CLI_RUNTIME;
}

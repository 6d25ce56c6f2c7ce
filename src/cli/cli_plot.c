/* taxisim plot: figures like the paper's Figs 2-6, each case a labelled line, as PNG files; or,
 * with --sweep, a sweep's results as a line with its spread or a heat map. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "cli.h"
#include "tsp_plot.h"
#include "tsp_sweep_plot.h"

typedef struct plot_values {
  const char *out, *assets, *sweep, *x, *y, *metric;
  double width, height;
  int backend;
} plot_values;

#define V(m) offsetof(plot_values, m)
static const cli_option options[] = {
  { "--output", 'o', CLI_PATH, "DIR", V(out), 0, 0, NULL, NULL, "the folder for the figures (required, but with --sweep: the results' folder)" },
  { "--width", 0, CLI_WHOLE, "W", V(width), 160, 7680, NULL, "the figure width in pixels", "figure width in pixels, 160-7680 (default 1600)" },
  { "--height", 0, CLI_WHOLE, "H", V(height), 160, 7680, NULL, "the figure height in pixels", "figure height in pixels, 160-7680 (default 1000)" },
  { "--backend", 0, CLI_CHOICE, "NAME", V(backend), 0, 0, tsr_backend_names, "backend", "osmesa or egl (default osmesa, or $TAXISIM_GL_BACKEND)" },
  { "--assets", 0, CLI_PATH, "DIR", V(assets), 0, 0, NULL, NULL, "look for aircraft files in DIR/aircraft/ first" },
  { "--sweep", 0, CLI_PATH, "CSV", V(sweep), 0, 0, NULL, NULL, "plot a sweep's results.csv (taxisim sweep merge) instead of scenarios" },
  { "--x", 0, CLI_TEXT, "KEY", V(x), 0, 0, NULL, NULL, "--sweep: the column along x, e.g. environment.wind_speed (unit suffix optional)" },
  { "--y", 0, CLI_TEXT, "KEY", V(y), 0, 0, NULL, NULL, "--sweep: a second column: a heat map over x and y" },
  { "--metric", 0, CLI_TEXT, "NAME", V(metric), 0, 0, NULL, NULL, "--sweep: the column to show, e.g. peaks.abs_yaw_rate_degps" },
};
#undef V

const cli_command cli_plot_command = {
  "plot", "SCENARIO...", 0, TSV_PLOT_SERIES,
  "Simulates each scenario (up to 6) and writes figures like the paper's, one line per case:\n"
  "  DIR/vx.png (Fig. 2), vy.png (Fig. 3), r.png (Fig. 4), psi.png (Fig. 5), xy.png (Fig. 6),\n"
  "  delta.png, alpha_n.png, alpha_l.png, alpha_r.png (slip angle per gear),\n"
  "  and swept.png (the swept-path plan on the pavement) when the first has an [airport]\n"
  "with axis titles and units, ticks, grid and a legend.\n"
  "With --sweep CSV --x KEY --metric NAME (no scenarios): one figure of a sweep, METRIC_by_X.png:\n"
  "the median over x with the runs' spread (min to max; 10th to 90th percentile with 10 runs a\n"
  "point or more); with --y KEY a heat map of the median over x and y. A metric that is 0 or 1 in\n"
  "every case is a flag: its probability is shown, in percent (with a 95 % Wilson interval on a\n"
  "line). Cases with an error are left out and counted.",
  options, (int)(sizeof options / sizeof options[0]),
  "The figures are written under temporary names and renamed together when every one is complete:\n"
  "on any error no figure is created or changed.\n"
  "Exit status: 0 ok, 1 runtime failure, 2 bad usage or input."
};

static int plot_sweep(const plot_values *v, int n, tsr_backend backend)
{
  if (n > 0) {
    fprintf(stderr, "taxisim plot: --sweep plots a results file; give no scenarios with it\n");
    return CLI_USAGE;
  }
  if (!v->x || !v->metric) {
    fprintf(stderr, "taxisim plot: --sweep needs --x KEY and --metric NAME (columns of %s)\n", v->sweep);
    return CLI_USAGE;
  }
  if (v->assets) {
    fprintf(stderr, "taxisim plot: --assets does not apply to --sweep (nothing is simulated)\n");
    return CLI_USAGE;
  }
  char label[4600];
  snprintf(label, sizeof label, "-o %s", v->out ? v->out : "");
  const cli_input in = { v->sweep, "the sweep's results (--sweep)" };
  if (cli_check_output("plot", label, v->out, &in, 1) != 0)
    return CLI_USAGE;
  tsp_sweep_plot_options o = { .results = v->sweep, .x = v->x, .y = v->y, .metric = v->metric, .out_dir = v->out,
                               .width = isnan(v->width) ? 0 : (int)v->width,
                               .height = isnan(v->height) ? 0 : (int)v->height, .backend = backend };
  char path[4600], err[4600];
  tsp_sweep_plot_counts n_cases;
  const int rc = tsp_sweep_plot(&o, path, sizeof path, &n_cases, err, sizeof err);
  if (rc != 0) {
    fprintf(stderr, "taxisim plot: %s\n", err);
    return rc == -2 ? CLI_USAGE : CLI_RUNTIME;
  }
  printf("plot: %s (%ld cases", path, n_cases.plotted);
  if (n_cases.left_out > 0)
    printf("; %ld left out: an error, or no value of %s", n_cases.left_out, v->metric);
  printf(")\n");
  return CLI_OK;
}

/* no figure (nor the folder) may be a file being read: the scenarios, their aircraft and airports */
static int check_outputs(const plot_values *v, const char *const *paths, const tsc_scenario *sc, int n)
{
  cli_input in[4 * TSV_PLOT_SERIES];
  int nin = 0;
  for (int i = 0; i < n; i++) {
    in[nin++] = (cli_input){ paths[i], "a scenario" };
    in[nin++] = (cli_input){ sc[i].aircraft_path, "an aircraft file" };
    in[nin++] = (cli_input){ sc[i].outline_path, "an aircraft's outline" };
    in[nin++] = (cli_input){ sc[i].airport_path[0] ? sc[i].airport_path : NULL, "an airport file" };
  }
  char label[4600], path[4400], names[400];
  snprintf(label, sizeof label, "-o %s", v->out);
  if (cli_check_output("plot", label, v->out, in, nin) != 0)
    return -1;
  tsp_plot_names(&sc[0], names, sizeof names);
  for (const char *p = names; *p;) {
    const size_t len = strcspn(p, ",");
    snprintf(path, sizeof path, "%s/%.*s", v->out, (int)len, p);
    snprintf(label, sizeof label, "-o %s: %s", v->out, path);
    if (cli_check_output("plot", label, path, in, nin) != 0)
      return -1;
    p += len;
    p += strspn(p, ", ");
  }
  return 0;
}

int cli_plot(int argc, char **argv)
{
  plot_values v = { .width = NAN, .height = NAN, .backend = -1 };
  const char *paths[TSV_PLOT_SERIES];
  int n = 0;
  const int pr = cli_parse(&cli_plot_command, argc, argv, &v, paths, &n);
  if (pr != 0)
    return pr > 0 ? CLI_OK : CLI_USAGE;
  char err[4600];
  tsr_backend backend = (tsr_backend)v.backend;
  if (v.backend < 0 && tsr_backend_default(&backend, err, sizeof err) != 0) {
    fprintf(stderr, "taxisim plot: %s\n", err);
    return CLI_USAGE;
  }
  if (v.sweep)
    return plot_sweep(&v, n, backend);
  if (v.x || v.y || v.metric) {
    fprintf(stderr, "taxisim plot: --%s applies to --sweep only\n", v.x ? "x" : v.y ? "y" : "metric");
    return CLI_USAGE;
  }
  if (n == 0) {
    fprintf(stderr, "taxisim plot: no scenario given; usage: taxisim plot SCENARIO... -o DIR, or taxisim plot --sweep CSV ...\n");
    return CLI_USAGE;
  }
  if (!v.out) {
    fprintf(stderr, "taxisim plot: where should the figures go? give a folder with -o DIR\n");
    return CLI_USAGE;
  }
  if (cli_check_folder("plot", "--assets", v.assets) != 0)
    return CLI_USAGE;
  static tsc_scenario sc[TSV_PLOT_SERIES];
  for (int i = 0; i < n; i++) {
    tsc_error e;
    if (tsc_scenario_load(paths[i], v.assets, &sc[i], &e) != 0) {
      fprintf(stderr, "taxisim: %s\n", e.msg);
      return CLI_USAGE;
    }
  }
  if (check_outputs(&v, paths, sc, n) != 0)
    return CLI_USAGE;
  if (tsp_plot_figures(sc, n, v.out, isnan(v.width) ? 1600 : (int)v.width, isnan(v.height) ? 1000 : (int)v.height,
                       backend, err, sizeof err) != 0) {
    fprintf(stderr, "taxisim plot: %s\n", err);
    return CLI_RUNTIME;
  }
  char names[400];
  tsp_plot_names(&sc[0], names, sizeof names);
  printf("plot: %s/ (%s)\n", v.out, names);
  return CLI_OK;
}

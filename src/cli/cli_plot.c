/* taxisim plot: figures like the paper's Figs 2-6, each case a labelled line, as PNG files. */
#include <math.h>
#include <stdio.h>

#include "cli.h"
#include "tsp_plot.h"

typedef struct plot_values {
  const char *out, *assets;
  double width, height;
  int backend;
} plot_values;

#define V(m) offsetof(plot_values, m)
static const cli_option options[] = {
  { "--output", 'o', CLI_TEXT, "DIR", V(out), 0, 0, NULL, NULL, "the folder for the figures (required)" },
  { "--width", 0, CLI_WHOLE, "W", V(width), 160, 7680, NULL, "the figure width in pixels", "figure width in pixels, 160-7680 (default 1600)" },
  { "--height", 0, CLI_WHOLE, "H", V(height), 160, 7680, NULL, "the figure height in pixels", "figure height in pixels, 160-7680 (default 1000)" },
  { "--backend", 0, CLI_CHOICE, "NAME", V(backend), 0, 0, tsr_backend_names, "backend", "osmesa or egl (default osmesa, or $TAXISIM_GL_BACKEND)" },
  { "--assets", 0, CLI_TEXT, "DIR", V(assets), 0, 0, NULL, NULL, "look for aircraft files in DIR/aircraft/ first" },
};
#undef V

const cli_command cli_plot_command = {
  "plot", "SCENARIO...", 1, TSV_PLOT_SERIES,
  "Simulates each scenario (up to 6) and writes figures like the paper's, one line per case:\n"
  "  DIR/vx.png (Fig. 2), vy.png (Fig. 3), r.png (Fig. 4), psi.png (Fig. 5), xy.png (Fig. 6),\n"
  "  delta.png, alpha_n.png, alpha_l.png, alpha_r.png (slip angle per gear),\n"
  "  and swept.png (the swept-path plan on the pavement) when the first has an [airport]\n"
  "with axis titles and units, ticks, grid and a legend.",
  options, (int)(sizeof options / sizeof options[0]),
  "Exit status: 0 ok, 1 runtime failure, 2 bad usage or input."
};

int cli_plot(int argc, char **argv)
{
  plot_values v = { .width = NAN, .height = NAN, .backend = -1 };
  const char *paths[TSV_PLOT_SERIES];
  int n = 0;
  const int pr = cli_parse(&cli_plot_command, argc, argv, &v, paths, &n);
  if (pr != 0)
    return pr > 0 ? CLI_OK : CLI_USAGE;
  if (!v.out) {
    fprintf(stderr, "taxisim plot: where should the figures go? give a folder with -o DIR\n");
    return CLI_USAGE;
  }
  if (cli_check_folder("plot", "--assets", v.assets) != 0)
    return CLI_USAGE;
  const char *out = v.out, *assets = v.assets;
  const int w = isnan(v.width) ? 1600 : (int)v.width, h = isnan(v.height) ? 1000 : (int)v.height;
  char err[4600];
  tsr_backend backend = (tsr_backend)v.backend;
  if (v.backend < 0 && tsr_backend_default(&backend, err, sizeof err) != 0) {
    fprintf(stderr, "taxisim plot: %s\n", err);
    return CLI_USAGE;
  }
  static tsc_scenario sc[TSV_PLOT_SERIES];
  for (int i = 0; i < n; i++) {
    tsc_error e;
    if (tsc_scenario_load(paths[i], assets, &sc[i], &e) != 0) {
      fprintf(stderr, "taxisim: %s\n", e.msg);
      return CLI_USAGE;
    }
  }
  if (tsp_plot_figures(sc, n, out, w, h, backend, err, sizeof err) != 0) {
    fprintf(stderr, "taxisim plot: %s\n", err);
    return CLI_RUNTIME;
  }
  printf("plot: %s/ (%s)\n", out, tsp_plot_names());
  return CLI_OK;
}

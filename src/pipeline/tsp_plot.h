/* tsp_plot.h: figures like the paper's Figs 2-6, one line per scenario, as PNG files. */
#ifndef TSP_PLOT_H
#define TSP_PLOT_H

#include <stddef.h>

#include "tsc_scenario.h"
#include "tsr_context.h"
#include "tsv_plot.h"

/* Simulates the n scenarios (1 .. TSV_PLOT_SERIES) and writes DIR/vx.png, vy.png, r.png, psi.png,
 * xy.png, delta.png, alpha_n.png, alpha_l.png, alpha_r.png at w x h pixels, and swept.png (the
 * swept-path plan, tsv_swept.h) when the first has an [airport]. Returns 0, or -1 with the reason in err. */
int tsp_plot_figures(const tsc_scenario *sc, int n, const char *dir, int w, int h, tsr_backend backend, char *err,
                     size_t cap);

/* The files tsp_plot_figures writes for these scenarios, for messages: "vx.png, vy.png, ...", with
 * swept.png when the first has an [airport]. Cut short (never overrun) when cap is too small. */
void tsp_plot_names(const tsc_scenario *sc, char *buf, size_t cap);

#endif

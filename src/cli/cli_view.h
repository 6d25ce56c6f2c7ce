/* cli_view.h: what a scenario's [render] section and captions mean for the scene builder: the one
 * mapping from tsc_scenario to tsv_view, shared by `run`, the golden test and the benchmarks. */
#ifndef CLI_VIEW_H
#define CLI_VIEW_H

#include "tsc_scenario.h"
#include "tsv_frame.h"

/* The view of sc at width x height pixels (the scenario's own camera, view width, runway and
 * captions); the caller adds command-line choices (cards, charts, units, compare). */
tsv_view cli_view_of(const tsc_scenario *sc, int width, int height);

#endif

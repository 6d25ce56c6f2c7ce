/* tsp_show.h: what one video shows: one scenario, or several at once (compare mode), over a
 * timeline, with the presentation chosen for it (units, charts, cards); and the one mapping from
 * that to the scene builder's view (tsv_frames), shared by `taxisim run`, the golden test and the
 * benchmarks. */
#ifndef TSP_SHOW_H
#define TSP_SHOW_H

#include "ts_stats.h"
#include "ts_trajectory.h"
#include "tsc_scenario.h"
#include "tsp_timeline.h"
#include "tsv_frame.h"

#define TSP_MAX_CASES TSV_CHART_CASES

/* One simulated scenario. */
typedef struct tsp_case {
  const tsc_scenario *sc;     /* model, silhouette, [render] settings, captions */
  const ts_trajectory *traj;  /* at least one sample */
  const ts_stats *stats;      /* for the end card; NULL = no end card */
} tsp_case;

/* Presentation; zero-initialised: SI units, no cards. (The strip charts are the first
 * scenario's [render] charts.) */
typedef struct tsp_look {
  int aviation_units;         /* 0: SI (m/s, m), 1: kt and ft; the data stay SI */
  double title_card_s;        /* [s of video] the set-up card at the start; 0 = none (run: 2) */
  double end_card_s;          /* [s of video] the summary card at the end; 0 = none */
  int compare_grid;           /* compare mode: 0 the cases overlaid in one view, 1 each in its own tile */
} tsp_look;

typedef struct tsp_show {
  const char *name;           /* the HUD title and the PNG tEXt: a scenario's name, or "compare" */
  int ncases;                 /* 1, or 2 .. TSP_MAX_CASES: compare mode */
  tsp_case cases[TSP_MAX_CASES];
  tsp_timeline timeline;
  tsp_look look;
} tsp_show;

/* The show of one scenario from start to end at its [render] frame rate. */
tsp_show tsp_show_one(const tsc_scenario *sc, const ts_trajectory *tr, const ts_stats *st);

/* The view (and the storage it points into) for the scene builder. */
typedef struct tsp_view {
  tsv_view view;
  const ts_trajectory *traj[TSP_MAX_CASES];
  const ts_model *model[TSP_MAX_CASES];
  const ts_outline *outline[TSP_MAX_CASES];
  const char *name[TSP_MAX_CASES];
  char title[8][TSV_TEXT_BYTES], ending[8][TSV_TEXT_BYTES];
} tsp_view;

/* Fills v for `show` at the first case's frame size. v must stay put while in use (the view
 * points into it). */
void tsp_view_of(tsp_view *v, const tsp_show *show);

/* The scene builder for the show: tsv_frames_init with the show's first case and v. */
void tsp_frames_init(tsv_frames *f, const tsp_show *show, tsp_view *v);

#endif

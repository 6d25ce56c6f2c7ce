/* tsv_swept.h: a swept-path plan in the style airport planners use (AutoTURN, AviPLAN): the
 * [airport] pavement, the aircraft's outline stamped along each run (its envelope), the tracks of
 * the outer tyre edges of every gear, of the wing tips, nose and tail, and a red mark where a gear's
 * pavement margin was least. North (sim X) up, to scale, with a scale bar. */
#ifndef TSV_SWEPT_H
#define TSV_SWEPT_H

#include "ts_model.h"
#include "ts_outline.h"
#include "ts_trajectory.h"
#include "tsv_scene.h"

/* One run on the plan: its model (geometry, pavement), outline, trajectory and colour. */
typedef struct tsv_swept_run {
  const ts_model *m;
  const ts_outline *o;
  const ts_trajectory *tr;
  tsv_rgba color;
  const char *label;
} tsv_swept_run;

/* Fills sc (cleared first) with the plan of n runs on a w x h frame; the pavement is the first run's.
 * The outline is stamped every `every` seconds (0: 1 s). */
void tsv_swept_build(tsv_scene *sc, const tsv_swept_run *runs, int n, int w, int h, double every);

#endif

/* tsv_excursion.h: frame overlays for the pavement margins: a gear whose margin is negative at the
 * frame's time (an [airport]'s pavement or the generated runway) gets a red disc at its wheels and a
 * red caption near the top naming it and the time it left the pavement (the first sample of that
 * excursion), placed through the layout, never over a panel; on an [airport], the least margin so
 * far is marked where it happened (once 1 s behind): an amber disc at that gear's centre and its value. */
#ifndef TSV_EXCURSION_H
#define TSV_EXCURSION_H

#include "ts_model.h"
#include "ts_trajectory.h"
#include "tsv_scene.h"

/* s: the sample at the frame's time (interpolated); fs: the HUD text size [px]. Nothing without a
 * pavement or while every gear is on it. */
void tsv_excursion_draw(tsv_scene *sc, const ts_model *m, const ts_trajectory *tr, const ts_sample *s, double fs);

/* The least gear margin of the samples up to the frame's time t [s], on an [airport] only, once it
 * is at least 1 s behind t (while it is where the aircraft is, nothing): an amber disc at that
 * gear's centre then, and "min X.XX m" ("min X.X ft" with aviation_units) beside it, placed by tsv_layout_place (left out when no
 * candidate is clear of the panels). Returns the sample's index, or -1 (nothing drawn). */
long tsv_excursion_min_draw(tsv_scene *sc, const ts_model *m, const ts_trajectory *tr, double t, double fs,
                            int aviation_units);

#endif

/* tsv_excursion.h: a frame overlay for an [airport] run: a gear whose pavement margin is negative
 * at the frame's time gets a red disc at its wheels and a red caption near the top naming it and
 * the time it left the pavement (the first sample of that excursion). */
#ifndef TSV_EXCURSION_H
#define TSV_EXCURSION_H

#include "ts_model.h"
#include "ts_trajectory.h"
#include "tsv_scene.h"

/* s: the sample at the frame's time (interpolated); fs: the HUD text size [px]. Nothing without a
 * pavement or while every gear is on it. */
void tsv_excursion_draw(tsv_scene *sc, const ts_model *m, const ts_trajectory *tr, const ts_sample *s, double fs);

#endif

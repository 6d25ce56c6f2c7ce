/* tsv_hud.h: screen-space overlays: telemetry panel, legend, scale bar and north arrow. */
#ifndef TSV_HUD_H
#define TSV_HUD_H

#include "ts_model.h"
#include "tsv_aircraft.h"
#include "tsv_scene.h"


typedef struct tsv_hud_info {
  const char *scenario;
  const ts_model *model;
  const ts_sample *sample;
  tsv_vector_scales scales;
  double grid;                            /* [m] grid spacing */
  double speed;                           /* playback speed; 1 (or 0) is not shown */
  int aviation_units;                     /* kt and ft instead of m/s and m */
} tsv_hud_info;

/* Text em size [px] for a frame of height h. */
double tsv_hud_text_px(int h);

void tsv_hud_draw(tsv_scene *sc, const tsv_hud_info *info);

/* A card in the middle of the frame: lines[0] large, the rest below it. */
void tsv_hud_card(tsv_scene *sc, const char (*lines)[TSV_TEXT_BYTES], int n);

/* A caption banner at the top (or bottom) centre of the frame. */
void tsv_hud_caption(tsv_scene *sc, const char *text, int bottom);

#endif

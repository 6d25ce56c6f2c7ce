/* tsv_hud.h: screen-space overlays: telemetry panel, legend, scale bar and north arrow, captions
 * and cards. Each reserves its rectangle in the scene's layout (tsv_layout.h) first; one that
 * would cover another panel is left out (a legend on a frame too small for it). */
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
  int brakes;                             /* 1: the run brakes or reverses: brake lines and legend */
  int stop;                               /* 1: the run comes to rest: a stop line */
  double stop_t, stop_distance;           /* [s], [m] along the path */
  double x_true_bearing;                  /* [rad] true bearing of the sim's X axis; 0: X is north */
} tsv_hud_info;

/* Text em size [px] for a w x h frame: a 42nd of the height, but of no more than 10/16 of the
 * width (a 16:10 frame's height), so that a portrait or square frame gets the panels of the
 * landscape frame of its width, not ones as wide as itself. At least 7. */
double tsv_hud_text_px(int w, int h);

/* Stroke widths' scale for a w x h frame: its text size over 1280x720's (17 px), at least 1 (1.53
 * at 1920x1080, 3 at 3840x2160), so lines keep their weight as the frame grows. */
double tsv_hud_line_scale(int w, int h);

/* Telemetry (top left), legend (bottom left), scale bar (bottom right), north arrow (top right)
 * and, when the model has wind, the wind panel under it. The telemetry shows the rudder [deg]
 * when tsv_hud_has_rudder, the tiller [deg] and pedals [%] when the run schedules either, the
 * nose-wheel command beside the angle achieved while they differ by 0.05 deg or more ("castering"
 * with the nose-wheel steering off), and an
 * engine's thrust as "failed" once it has. */
void tsv_hud_draw(tsv_scene *sc, const tsv_hud_info *info);

/* 1 when the model has a steady wind or gusts: the wind panel is shown (on every frame, so that
 * the layout does not change during the run). */
int tsv_hud_has_wind(const ts_model *m);

/* 1 when the run has a Physics III input (rudder, pedals, tiller, wind, an engine failure): the
 * rudder line is shown. */
int tsv_hud_has_rudder(const ts_model *m);

/* The wind of sample s from its headwind and crosswind components: speed [m/s] and the bearing
 * it blows towards [rad, clockwise from north, 0..2 pi] (the wind from 090 blows towards 270).
 * Returns 0 when calm (below 0.05 m/s): the panel shows the speed and no arrow. */
int tsv_hud_wind(const ts_sample *s, double *speed, double *towards);

/* The scale bar and the north arrow alone (compare mode). */
void tsv_hud_compass(tsv_scene *sc, double grid, int aviation_units, double x_true_bearing);

/* A card in the free area of the layout (between the panels): lines[0] large, the rest below it;
 * centred, or at the top or bottom of the free area when that keeps it off the aircraft's box;
 * smaller text, then fewer lines, when it does not fit. Returns 1 when drawn. */
int tsv_hud_card(tsv_scene *sc, const char (*lines)[TSV_TEXT_BYTES], int n);

/* A caption banner at the top (or bottom) centre of the free area, cut to its width. */
void tsv_hud_caption(tsv_scene *sc, const char *text, int bottom);

/* Runway condition line of the HUD, e.g. "runway wet  RWYCC 5" or "... mu 0.30 (set)". */
const char *tsv_hud_runway_text(char *buf, size_t cap, const ts_model *m);

#endif

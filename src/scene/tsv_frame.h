/* tsv_frame.h: composes the scene of each video frame from a trajectory: ground (built once),
 * trail, aircraft, gear vectors, HUD. Reads the trajectory and the model's constant data only. */
#ifndef TSV_FRAME_H
#define TSV_FRAME_H

#include "ts_camera.h"
#include "ts_model.h"
#include "ts_outline.h"
#include "ts_trajectory.h"
#include "tsv_aircraft.h"
#include "tsv_charts.h"
#include "tsv_ground.h"
#include "tsv_scene.h"

/* What to draw and how; zero fields take the defaults shown. */
typedef struct tsv_view {
  int width, height;          /* [px] 1280 x 720 */
  ts_camera_mode camera;      /* follow (heading-up) */
  double view_width;          /* [m] follow cameras: metres across the frame, 120 */
  int apron;                  /* 0: grass around the runway, 1: apron */
  double runway_length;       /* [m] 3000 */
  double runway_heading;      /* [rad] runway bearing */
  double x_true_bearing;      /* [rad] true bearing of the sim's X axis ([location] heading); 0: X is north */
  double threshold_behind;    /* [m] threshold distance behind the initial position */
  const char *title;          /* scenario name for the HUD */
  double speed;               /* playback speed shown in the HUD when not 1 (slow motion < 1); 0 = 1 */
  int aviation_units;         /* display: 0 SI (m/s, m), 1 aviation (kt, ft); data stay SI */
  int ncharts;                /* strip charts down the right side, 0 = none */
  tsv_channel charts[TSV_CHART_MAX];
  double chart_t0, chart_t1;  /* [s] the rendered window, marked on the charts' axis (the whole run);
                                 0, 0 = no window marked */
  int ncompare;               /* compare mode: these cases at once (2..TSV_CHART_CASES); 0 = off */
  const ts_trajectory *const *compare_traj;
  const ts_model *const *compare_model;
  const ts_outline *const *compare_outline;  /* each case's silhouette */
  const char *const *compare_name;
  int compare_grid;           /* compare mode: 0 overlaid in one view, 1 each case in its own tile of a
                                 near-square grid (small multiples): one clock, one scale, one scale bar */
  int ncaptions;              /* captions: caption_text[i] shown for caption_seconds from caption_t[i] */
  const double *caption_t;    /* [s] simulated time, increasing */
  const char (*caption_text)[TSV_TEXT_BYTES]; /* UTF-8 */
  double caption_seconds;     /* [s] simulated time; 0 = 3 */
  int ntitle;                 /* title card lines (the first is the heading), shown while t < title_until */
  const char (*title_lines)[TSV_TEXT_BYTES];
  double title_until;         /* [s] simulated time */
  int nend;                   /* end card lines, shown from t >= end_from */
  const char (*end_lines)[TSV_TEXT_BYTES];
  double end_from;            /* [s] simulated time */
  int hold;                   /* 1: frames before hold_until show the instant hold_until (frames before
                                 the window, under a title card) */
  double hold_until;          /* [s] */
  int stop;                   /* 1: the aircraft comes to rest at stop_t: the stop point is marked */
  double stop_t;              /* [s] */
  double stop_distance;       /* [m] along the path from the start (the summary's stop.distance_m) */
} tsv_view;

typedef struct tsv_frames {
  tsv_view view;
  const ts_model *model;
  const ts_outline *outline;
  const ts_trajectory *traj;
  tsv_runway runway;
  tsv_vector_scales scales;
  double grid;                /* [m] */
  tsv_camera overview;        /* the fixed camera of the overview mode */
  double mpp;                 /* [m/px] of the camera in use */
  tsv_charts charts;
  int brakes;                 /* the run brakes or reverses (brake lines in the HUD) */
  double free[4];             /* [px] x0, y0, x1, y1: the free area the cameras frame the aircraft in */
  int ntiles;                 /* compare grid: one tile a case, 0 = none */
  double tile[TSV_TILES_MAX][4];  /* [px] x0, y0, x1, y1 of each tile, its label band at its top */
  tsv_camera tile_cam[TSV_TILES_MAX]; /* each framing its case's whole path below the label; one mpp */
} tsv_frames;

/* Colour of case i in compare mode. */
tsv_rgba tsv_compare_color(int i);

/* Prepares scales, runway and cameras for a trajectory (at least one sample). In compare mode
 * (view->ncompare > 0), m and tr are those of the first case. */
void tsv_frames_init(tsv_frames *f, const ts_model *m, const ts_outline *o, const ts_trajectory *tr,
                     const tsv_view *view);

/* The height of a grid tile's label band [px] at the frame's text size fs. */
double tsv_frames_tile_label_px(double fs);

/* The camera at sample s: the follow cameras put the CG at the centre of the free area. */
tsv_camera tsv_frames_camera(const tsv_frames *f, const ts_sample *s);

/* Fills sc with the frame at time t (the ground only on the first call). Returns 0, or -1 when
 * out of memory. */
int tsv_frames_build(tsv_frames *f, double t, tsv_scene *sc);

#endif

/* tsv_aircraft.h: the aircraft at one sample, drawn to scale in world metres: silhouette, gears
 * (nose wheel turned by delta), and at each gear the wheel heading, the contact point's velocity,
 * the slip angle between them as a labelled arc, and the lateral tyre force as an arrow. */
#ifndef TSV_AIRCRAFT_H
#define TSV_AIRCRAFT_H

#include "ts_model.h"
#include "ts_outline.h"
#include "ts_trajectory.h"
#include "tsv_scene.h"

typedef struct tsv_vector_scales {
  double travel_s;     /* [s] velocity arrows show the distance travelled in this time */
  double n_per_m;      /* [N/m] lateral-force arrows: this many newtons per metre of arrow (with
                          aviation units a round number of N per foot, as the legend says) */
} tsv_vector_scales;

/* Geometry of gear g at sample s, in earth axes. All angles are bearings (clockwise from north). */
typedef struct tsv_gear_geom {
  double north, east;        /* [m] contact point */
  double wheel_bearing;      /* [rad] wheel heading */
  double vel_bearing;        /* [rad] direction of the contact point's velocity */
  double speed;              /* [m/s] */
  double arc_from, arc_to;   /* [rad] slip arc: from the velocity direction to the wheel heading */
  double force_bearing;      /* [rad] direction of the lateral force arrow */
  double force_len;          /* [m] */
  double vel_len;            /* [m] */
} tsv_gear_geom;

void tsv_gear_geometry(const ts_model *m, const ts_sample *s, ts_gear_id g, const tsv_vector_scales *vs,
                       tsv_gear_geom *out);

/* Body point (x forward of the CG, y right) to earth (north, east) at sample s. */
void tsv_body_to_earth(const ts_sample *s, double xb, double yb, double *north, double *east);

/* 1 when part p is an engine (shade engine) on a side whose engine has failed at sample s (the
 * sample's engine_out_left for a part left of the centre line, engine_out_right right of it). */
int tsv_engine_failed(const ts_sample *s, const ts_outline_part *p);

/* Silhouette and gears into l; a failed engine (tsv_engine_failed) filled TSV_COLOR_FAILED and
 * crossed, in the natural and the tinted drawing alike. */
void tsv_aircraft_draw(tsv_layer *l, const ts_model *m, const ts_outline *o, const ts_sample *s);

/* The same in one colour (RGB of tint, alpha a), for several aircraft at once. */
void tsv_aircraft_draw_tinted(tsv_layer *l, const ts_model *m, const ts_outline *o, const ts_sample *s, tsv_rgba tint);

/* Gear vectors into l, slip labels (pixels of size label_px) into sc. At each gear a ring of
 * radius 1.1 label_px whose arc is the friction use |F| / (mu Fz) (full circle = 1, coloured by
 * tsv_use_color) and, at a braking main gear, the brake force as an arrow aft along the wheel,
 * 4 ring radii long at a brake force equal to the gear's load. The slip labels go through the
 * scene's layout: clear of panels, cards and each other, inside the frame, or not drawn. */
void tsv_gear_vectors_draw(tsv_scene *sc, tsv_layer *l, const ts_model *m, const ts_sample *s,
                           const tsv_vector_scales *vs, double label_px);

/* The aircraft's bounding box on screen [px] (x0, y0, x1, y1) under camera c. */
void tsv_aircraft_box(const tsv_camera *c, const ts_model *m, const ts_outline *o, const ts_sample *s, double box[4]);

/* Colour of a friction use u (0 green, 0.5 yellow, 1 and above red). */
tsv_rgba tsv_use_color(double u);

/* CG trail and main-gear tracks up to the time of `now`. */
void tsv_trail_draw(tsv_layer *l, const ts_model *m, const ts_trajectory *tr, const ts_sample *now);

/* The CG trail alone, in colour c. */
void tsv_trail_draw_color(tsv_layer *l, const ts_trajectory *tr, const ts_sample *now, tsv_rgba c);

/* Colours, shared with the legend. */
#define TSV_COLOR_HEADING 0xffffffffu
#define TSV_COLOR_VELOCITY 0x22d3ffffu
#define TSV_COLOR_SLIP 0xffd83dffu
#define TSV_COLOR_FORCE 0xff4fd8ffu
#define TSV_COLOR_TRAIL 0xff9a1fffu
#define TSV_COLOR_TRACK 0x9fe6ffb0u
#define TSV_COLOR_BRAKE 0xff5a4affu
#define TSV_COLOR_STOP 0xff3b30ffu
#define TSV_COLOR_FAILED 0xff3b30ffu       /* a failed engine's nacelle */
#define TSV_COLOR_SHADOW 0x0000004cu       /* the airborne aircraft's shadow on the ground */
#define TSV_COLOR_SWEPT 0xf2f2f2a0u        /* the swept paths of the wing tips, nose and tail (an [airport]) */
/* [m of ground offset per m of height] the shadow of a sun 45 deg up in the south-west: it falls
 * north-east of the aircraft, one metre for each metre of height */
#define TSV_SHADOW_PER_M 1.0
#define TSV_COLOR_FAILED_MARK 0x5a0a06ffu  /* its rim and cross */

#endif

/* tsc_render.h: a scenario's [render] settings: how its frames are made. One validator per
 * setting, called by the scenario file reader and by command-line overrides alike, so that each
 * limit is written once (sokol style: tsc_render_defaults() gives every default). */
#ifndef TSC_RENDER_H
#define TSC_RENDER_H

#include <stddef.h>

#include "ts_camera.h"
#include "ts_fields.h"

typedef enum tsc_surroundings { TSC_SURROUND_GRASS = 0, TSC_SURROUND_APRON = 1 } tsc_surroundings;

#define TSC_MAX_CHARTS 8

/* The settings, in the order of tsc_render_keys. */
typedef enum tsc_render_key {
  TSC_R_WIDTH, TSC_R_HEIGHT, TSC_R_FPS, TSC_R_CAMERA, TSC_R_VIEW_WIDTH, TSC_R_SURROUNDINGS, TSC_R_RUNWAY_LENGTH,
  TSC_R_RUNWAY_HEADING, TSC_R_THRESHOLD_BEHIND, TSC_R_CHARTS, TSC_R_COUNT
} tsc_render_key;

typedef struct tsc_render {
  int width, height;          /* [px] 16..7680, default 1280 x 720 */
  double fps;                 /* [1/s] 1..240, default 30 */
  ts_camera_mode camera;      /* default follow */
  double view_width;          /* [m] metres across the frame for the follow cameras, 10..5000, 120 */
  tsc_surroundings surroundings;
  double runway_length;       /* [m] drawn from the threshold, 500..6000, 3000 */
  double runway_heading;      /* [rad] runway direction; default the initial heading */
  double threshold_behind;    /* [m] threshold this far behind the initial position, 0..5000, 100 */
  int ncharts;                /* strip charts down the right side: field rows (ts_fields.h) */
  ts_field_id charts[TSC_MAX_CHARTS];
  int line[TSC_R_COUNT];      /* where each setting came from: its line in the file, -1 the command
                                 line, 0 the default */
} tsc_render;

#define TSC_RENDER_MIN_SIZE 16
#define TSC_RENDER_MAX_SIZE 7680
#define TSC_RENDER_MAX_PIXELS (7680L * 4320L) /* a frame buffer is at most 133 MB (8K UHD) */
#define TSC_RENDER_MAX_FRAMES 216001L         /* an hour at 60 frames/s */

/* Key names ("width", ...), indexed by tsc_render_key, then NULL. */
extern const char *const tsc_render_keys[TSC_R_COUNT + 1];

/* Every setting at its default; the runway along initial_heading [rad]. */
void tsc_render_defaults(tsc_render *r, double initial_heading);

/* Sets `key` from text as written in a file or on the command line (degrees for the heading).
 * Returns 0, or -1 with the problem in why ("frame size out of range; allowed 16 to 7680 px"),
 * r unchanged. */
int tsc_render_set(tsc_render *r, tsc_render_key key, const char *text, char *why, size_t cap);

/* The key called name, or -1. */
int tsc_render_key_from_name(const char *name);

/* Checks that hold between settings: the pixels of a frame, and the frames of a run of
 * `frames` frames. Returns 0, or -1 with the problem in why and the key to blame in *key. */
int tsc_render_check(const tsc_render *r, double frames, char *why, size_t cap, tsc_render_key *key);

#endif

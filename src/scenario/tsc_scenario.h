/* tsc_scenario.h: a scenario file (scenarios/NAME.ini) read, validated and turned into a complete
 * ts_model. Format: docs/scenarios.md. Degrees, percent and % MAC exist only in the file; the
 * model is SI and radians. */
#ifndef TSC_SCENARIO_H
#define TSC_SCENARIO_H

#include <stddef.h>

#include "ts_model.h"
#include "tsc_aircraft.h"
#include "tsc_error.h"

typedef enum tsc_camera { TSC_CAMERA_FOLLOW = 0, TSC_CAMERA_FOLLOW_NORTH = 1, TSC_CAMERA_OVERVIEW = 2 } tsc_camera;
typedef enum tsc_surroundings { TSC_SURROUND_GRASS = 0, TSC_SURROUND_APRON = 1 } tsc_surroundings;

/* [render] settings; every key optional. Limits are also enforced on command-line overrides. */
typedef struct tsc_render {
  int width, height;          /* [px] 16..7680 */
  double fps;                 /* [1/s] 1..240 */
  tsc_camera camera;
  double view_width;          /* [m] width of the follow camera's view, 10..5000 */
  tsc_surroundings surroundings;
  double runway_length;       /* [m] drawn from the threshold, 500..6000 */
  double runway_heading;      /* [rad] runway direction; default the initial heading */
  double threshold_behind;    /* [m] threshold this far behind the initial position, 0..5000 */
  char charts[128];           /* strip chart channels, e.g. "vx,r,psi"; checked by the renderer's user */
  int charts_line;            /* its line in the file, for messages */
} tsc_render;

#define TSC_RENDER_MIN_SIZE 16
#define TSC_RENDER_MAX_SIZE 7680
#define TSC_RENDER_MIN_FPS 1.0
#define TSC_RENDER_MAX_FPS 240.0
#define TSC_RENDER_MAX_PIXELS (7680L * 4320L) /* a frame buffer is at most 133 MB (8K UHD) */
#define TSC_RENDER_MAX_FRAMES 216001L         /* an hour at 60 frames/s */
#define TSC_MAX_SAMPLES 1000000L              /* the trajectory of a run is held in memory: 240 MB */
#define TSC_MAX_CAPTIONS 64
#define TSC_CAPTION_SECONDS 3.0               /* [s] of simulated time a caption stays up */

/* Names of the cameras, indexed by tsc_camera, and the lookup; -1 for an unknown name. */
extern const char *const tsc_camera_names[];
int tsc_camera_from_name(const char *name);

typedef struct tsc_scenario {
  char name[64];              /* [scenario] name: letters, digits, '_', '-', '.' */
  int name_line;              /* its line in the file, for messages */
  char description[512];
  char aircraft_type[40];     /* [aircraft] type */
  char aircraft_path[1024];   /* the aircraft file that was used */
  tsc_aircraft_info aircraft;
  ts_model model;             /* derived, ready for ts_sim */
  tsc_render render;
  int ncaptions;              /* [captions] "t = text": shown from t for TSC_CAPTION_SECONDS */
  double caption_t[TSC_MAX_CAPTIONS];              /* [s], increasing */
  char caption_text[TSC_MAX_CAPTIONS][64];
  int has_location;           /* [location] given: where the sim's origin is on the Earth */
  double latitude, longitude; /* [deg] of the sim's origin (X = Y = 0) */
  double location_heading;    /* [rad] true bearing of the sim's X axis (a runway's direction) */
} tsc_scenario;

/* Loads path; assets_dir (may be NULL) comes first in the aircraft search path. Returns 0, or -1
 * with one message naming file, line, key, value and what is allowed. */
int tsc_scenario_load(const char *path, const char *assets_dir, tsc_scenario *sc, tsc_error *err);

/* The same for a scenario held in memory (len bytes); `name` stands for the file in messages. */
int tsc_scenario_parse(const char *name, const char *text, size_t len, const char *assets_dir, tsc_scenario *sc,
                       tsc_error *err);

#endif

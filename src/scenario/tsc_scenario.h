/* tsc_scenario.h: a scenario file (scenarios/NAME.ini) read, validated and turned into a complete
 * ts_model. Format: docs/scenarios.md. Degrees, percent and % MAC exist only in the file; the
 * model is SI and radians. */
#ifndef TSC_SCENARIO_H
#define TSC_SCENARIO_H

#include <stddef.h>

#include "ts_model.h"
#include "ts_outline.h"
#include "ts_pavement.h"
#include "ts_pilot.h"
#include "tsc_aircraft.h"
#include "tsc_error.h"
#include "tsc_ini.h"
#include "tsc_render.h"

#define TSC_MAX_SAMPLES 1000000L              /* the trajectory of a run is held in memory: 240 MB */
#define TSC_MAX_CAPTIONS 64
#define TSC_CAPTION_SECONDS 3.0               /* [s] of simulated time a caption stays up */
#define TSC_CAPTION_CHARS 63                  /* characters of a caption */
#define TSC_CAPTION_BYTES 256                 /* its UTF-8 storage (the scene's TSV_TEXT_BYTES) */

typedef struct tsc_scenario {
  char name[64];              /* [scenario] name: letters, digits, '_', '-', '.' */
  int name_line;              /* its line in the file, for messages */
  char description[512];
  char aircraft_type[40];     /* [aircraft] type */
  char aircraft_path[1024];   /* the aircraft file that was used */
  tsc_aircraft_info aircraft;
  ts_model model;             /* derived, ready for ts_sim */
  char outline_path[1024];    /* the aircraft's silhouette file (<type>_outline.ini beside it) */
  ts_outline outline;         /* for drawing */
  tsc_render render;
  int ncaptions;              /* [captions] "t = text": shown from t for TSC_CAPTION_SECONDS */
  double caption_t[TSC_MAX_CAPTIONS];              /* [s], increasing */
  char caption_text[TSC_MAX_CAPTIONS][TSC_CAPTION_BYTES]; /* UTF-8, at most TSC_CAPTION_CHARS characters */
  int has_location;           /* [location] given: where the sim's origin is on the Earth */
  double latitude, longitude; /* [deg] of the sim's origin (X = Y = 0) */
  double location_heading;    /* [rad] true bearing of the sim's X axis (a runway's direction) */
  char airport_path[1024];    /* [airport] file, resolved against the scenario's folder; "" when none */
  ts_pavement pavement;       /* its geometry, or the generated runway's rectangle without [airport]; model.pavement
                                 (or model.runway_area) points here (re-point it in a copy) */
  ts_pilot pilot;             /* [pilot]; model.pilot points here when there is one */
} tsc_scenario;

/* Loads path; assets_dir (may be NULL) comes first in the aircraft search path. Returns 0, or -1
 * with one message naming file, line, key, value and what is allowed. */
int tsc_scenario_load(const char *path, const char *assets_dir, tsc_scenario *sc, tsc_error *err);

/* The same for a scenario held in memory (len bytes); `name` stands for the file in messages. */
int tsc_scenario_parse(const char *name, const char *text, size_t len, const char *assets_dir, tsc_scenario *sc,
                       tsc_error *err);

/* 0 when [section] key is a key a scenario file may hold (any key of [captions]); else -1 with
 * the reason and the allowed sections or keys in why (tsc_schema_check_key). For a key named
 * outside a scenario: a sweep plan's [vary] line. */
int tsc_scenario_check_key(const char *section, const char *key, char *why, size_t cap);

/* The same with overrides (a sweep case): each section.key = value is set after parsing and before
 * validation (tsc_ini_set), so it is checked like a value of the file and its errors name the
 * override's file and line. */
int tsc_scenario_parse_with(const char *name, const char *text, size_t len, const char *assets_dir,
                            const tsc_override *ov, int nov, tsc_scenario *sc, tsc_error *err);

#endif

/* tsc_scenario.h: a scenario file (scenarios/NAME.ini) read, validated and turned into a complete
 * ts_model. Format: docs/scenarios.md. Degrees, percent and % MAC exist only in the file; the
 * model is SI and radians. */
#ifndef TSC_SCENARIO_H
#define TSC_SCENARIO_H

#include "ts_model.h"
#include "tsc_aircraft.h"
#include "tsc_error.h"

typedef struct tsc_scenario {
  char name[64];              /* [scenario] name: letters, digits, '_', '-', '.' */
  char description[512];
  char aircraft_type[40];     /* [aircraft] type */
  char aircraft_path[1024];   /* the aircraft file that was used */
  tsc_aircraft_info aircraft;
  ts_model model;             /* derived, ready for ts_sim */
} tsc_scenario;

/* Loads path; assets_dir (may be NULL) comes first in the aircraft search path. Returns 0, or -1
 * with one message naming file, line, key, value and what is allowed. */
int tsc_scenario_load(const char *path, const char *assets_dir, tsc_scenario *sc, tsc_error *err);

#endif

/* tsc_aircraft.h: reads an aircraft type file (assets/aircraft/<type>.ini) into a ts_aircraft.
 * Every key is required; see assets/aircraft/a319.ini for the format and the sources. */
#ifndef TSC_AIRCRAFT_H
#define TSC_AIRCRAFT_H

#include "ts_model.h"
#include "tsc_error.h"

typedef struct tsc_aircraft_info {
  char name[96];     /* display name, e.g. "Airbus A319-100" */
  char engine[64];   /* engine designation, e.g. "CFM56-5B5/P" */
} tsc_aircraft_info;

int tsc_aircraft_load(const char *path, ts_aircraft *ac, tsc_aircraft_info *info, tsc_error *err);

#endif

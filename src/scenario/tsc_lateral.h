/* tsc_lateral.h: the scenario keys of Physics III (docs/scenarios.md): [aircraft] lateral_aero,
 * [controls] rudder, tiller, pedals, engine_failure_left/right, [environment] wind_speed,
 * wind_from, gust. Read after [controls], [environment] and [location], into sc->model. */
#ifndef TSC_LATERAL_H
#define TSC_LATERAL_H

#include "tsc_ini.h"
#include "tsc_scenario.h"

/* Reads and validates them; 0, or -1 with err filled (file:line: key = value: what is allowed). */
int tsc_lateral_read(tsc_ini *ini, tsc_scenario *sc, tsc_error *err);

#endif

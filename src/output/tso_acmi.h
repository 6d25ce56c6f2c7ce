/* tso_acmi.h: a trajectory as a Tacview ACMI 2.2 text file, so that a maneuver can be replayed in
 * Tacview. The simulation's earth axes (X, Y) are placed at a reference point: X along a runway
 * of true heading `heading`, Y to its right. Positions are offsets from the reference longitude
 * and latitude (local flat-earth projection on the WGS-84 ellipsoid, exact to millimetres over a
 * few kilometres); the time frames are those given by the caller (the video's frame times). */
#ifndef TSO_ACMI_H
#define TSO_ACMI_H

#include <stdio.h>

#include "ts_model.h"
#include "ts_trajectory.h"

typedef struct tso_acmi_place {
  double latitude, longitude;   /* [deg] of the sim's origin (X = Y = 0) */
  double heading;               /* [rad] true bearing of the sim's X axis */
  double altitude;              /* [m] of the ground */
} tso_acmi_place;

/* Degrees of latitude and longitude of sim point (x, y) [m] (offsets from the reference). */
void tso_acmi_offsets(const tso_acmi_place *p, double x, double y, double *dlat, double *dlon);

/* Writes the file: header, reference point, then n time frames: frame k stamped k * stamp_dt [s]
 * (the video's clock) with the state at simulated time t0 + max(k, hold) * dt: the first `hold`
 * frames hold the state of frame `hold`, as the video does under a title card before the window.
 * Returns the fprintf result of the last write (negative on a write error). */
int tso_acmi_write(FILE *f, const tso_acmi_place *p, const char *title, const char *aircraft, const ts_trajectory *tr,
                   double t0, double dt, double stamp_dt, long n, long hold);

#endif

/* tsc_airport.h: a scenario's [airport] file (GeoJSON, WGS-84 longitude/latitude, tagged as
 * OpenStreetMap tags aerodromes) read into a ts_pavement in sim axes.
 *
 * Features: aeroway = runway | taxiway | taxilane | apron | holding_position, as Polygon or
 * MultiPolygon areas or as LineString centrelines with `width` (m; "23" or "23 m") and `ref`;
 * building (any value but "no"), obstacle or man_made as Polygon or MultiPolygon: obstacles. Other
 * features (and Point geometries, which have no extent) are skipped. Polygons with holes, a
 * centreline without width, coordinates that are not numbers in range or more than 50 km from the
 * origin: an error naming the file and the feature (its 1-based index and tags).
 *
 * Projection: WGS-84 ellipsoid, local tangent plane (east, north, up) at the [location] origin;
 * sim X = n cos(H) + e sin(H), Y = -n sin(H) + e cos(H), H the true heading of the sim X axis. */
#ifndef TSC_AIRPORT_H
#define TSC_AIRPORT_H

#include <stddef.h>

#include "ts_pavement.h"
#include "tsc_error.h"

#define TSC_AIRPORT_MAX_BYTES (64L << 20)
#define TSC_AIRPORT_MAX_KM 50.0

/* The origin and orientation of the sim axes on the Earth. */
typedef struct tsc_origin {
  double latitude, longitude;   /* [deg] */
  double heading;               /* [rad] true heading of the sim X axis */
} tsc_origin;

/* Sim axes of a WGS-84 point (lon, lat in degrees, height 0). */
void tsc_airport_project(const tsc_origin *o, double lon, double lat, double *x, double *y);

/* Parses a GeoJSON text (len bytes; `name` for messages) into pv (finished). Returns 0, or -1 with
 * err naming the file and the feature. */
int tsc_airport_parse(const char *name, const char *text, size_t len, const tsc_origin *o, ts_pavement *pv,
                      tsc_error *err);

/* Reads the file and parses it. */
int tsc_airport_load(const char *path, const tsc_origin *o, ts_pavement *pv, tsc_error *err);

#endif

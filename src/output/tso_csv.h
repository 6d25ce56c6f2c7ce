/* tso_csv.h: trajectory samples as CSV, one row per sample, a unit in every column name: the
 * columns are the CSV fields of TS_SAMPLE_FIELDS (ts_fields.h), in its order and units (angles
 * in degrees, rates in deg/s; forces per gear in wheel axes). */
#ifndef TSO_CSV_H
#define TSO_CSV_H

#include <stdio.h>

#include "ts_model.h"

/* Return a negative value on a write error. */
int tso_csv_header(FILE *f);
int tso_csv_row(FILE *f, const ts_sample *smp);

#endif

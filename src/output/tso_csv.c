#include "tso_csv.h"

#include "ts_fields.h"

/* + 0.0 turns -0.0 into 0.0, so that a symmetric run prints "0", never "-0" */
static double z(double v) { return v + 0.0; }

int tso_csv_header(FILE *f)
{
  char name[64];
  int first = 1;
  for (int k = 0; k < TS_FIELD_COUNT; k++)
    if (ts_fields[k].csv) {
      if (fprintf(f, "%s%s", first ? "" : ",", ts_field_csv_name(k, name, sizeof name)) < 0)
        return -1;
      first = 0;
    }
  return fputc('\n', f) == EOF ? -1 : 0;
}

int tso_csv_row(FILE *f, const ts_sample *p)
{
  int first = 1;
  for (int k = 0; k < TS_FIELD_COUNT; k++)
    if (ts_fields[k].csv) {
      if (fprintf(f, first ? "%.10g" : ",%.10g", z(TS_FIELD_VALUE(p, k) * ts_fields[k].scale)) < 0)
        return -1;
      first = 0;
    }
  return fputc('\n', f) == EOF ? -1 : 0;
}

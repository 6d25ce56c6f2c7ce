/* libFuzzer harness: any bytes as a sweep plan (parser, validator, case enumeration, schedule
 * shift and scale). The plan stands in sweeps/, so a base of ../scenarios/NAME.ini exists. */
#include <stddef.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "tsc_plan.h"

#ifndef FUZZ_SWEEPS
#define FUZZ_SWEEPS "sweeps"
#endif

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);
int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
  static tsc_plan p;
  tsc_error err;
  if (tsc_plan_parse(FUZZ_SWEEPS "/fuzz.ini", (const char *)data, size, &p, &err) == 0) {
    if (!(p.ncases >= 1 && p.ncases == p.ngrid * p.runs && p.nmetrics >= 1))
      abort();
    char v[TSC_PLAN_MAX_AXES][TSC_PLAN_VALUE], out[512], why[300];
    const long ks[3] = { 0, p.ncases / 2, p.ncases - 1 };
    for (int j = 0; j < 3; j++) {
      if (tsc_plan_case(&p, ks[j], v) != 0)
        abort();
      for (int i = 0; i < p.naxes; i++) {
        if (v[i][0] == '\0')
          abort();
        (void)tsc_plan_apply(&p.axes[i], "0:0, 2:0, 4:10, 9:10", v[i], out, sizeof out, why, sizeof why);
      }
    }
    if (tsc_plan_case(&p, p.ncases, v) != -1)
      abort();
  }
  tsc_plan_free(&p);
  return 0;
}

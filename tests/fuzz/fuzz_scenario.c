/* libFuzzer harness: any bytes as a scenario file (parser, validator, aircraft lookup). */
#include <stddef.h>
#include <stdint.h>
#include <stdlib.h>

#include "tsc_scenario.h"

#ifndef FUZZ_ASSETS
#define FUZZ_ASSETS "assets"
#endif

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);
int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
  static tsc_scenario sc;
  tsc_error err;
  if (tsc_scenario_parse("fuzz.ini", (const char *)data, size, FUZZ_ASSETS, &sc, &err) == 0) {
    /* a valid file must give a model the core accepts */
    if (!(sc.model.mass > 0 && sc.model.duration > 0 && sc.model.lxm > 0 && sc.model.lxn > 0))
      abort();
  }
  return 0;
}

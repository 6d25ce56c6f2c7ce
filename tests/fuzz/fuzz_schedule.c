/* libFuzzer harness: any text as a control schedule "t:value, t:value, ...". */
#include <stddef.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "tsc_value.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);
int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
  char *text = malloc(size + 1);
  if (!text)
    return 0;
  memcpy(text, data, size);
  text[size] = '\0';
  static ts_schedule s;
  char why[320];
  if (tsc_parse_schedule(text, &s, why, sizeof why) == 0) {
    /* what the parser accepts keeps its promises: 1..256 points, times >= 0, strictly increasing */
    if (s.n < 1 || s.n > TS_SCHEDULE_MAX_POINTS || s.t[0] < 0)
      abort();
    for (int i = 1; i < s.n; i++)
      if (!(s.t[i] > s.t[i - 1]))
        abort();
    (void)ts_schedule_eval(&s, s.t[s.n - 1] * 0.5);
  }
  free(text);
  return 0;
}

/* libFuzzer harness: any bytes as a PNG for taxisim diff's reader. */
#include <stddef.h>
#include <stdint.h>
#include <stdlib.h>

#include "tso_png.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);
int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
  uint8_t *rgba = NULL;
  int w = 0, h = 0;
  char err[600];
  if (tso_png_read_mem("fuzz.png", data, size, &rgba, &w, &h, err, sizeof err) == 0) {
    if (w <= 0 || h <= 0 || !rgba)
      abort();
    volatile uint8_t last = rgba[(size_t)w * h * 4 - 1]; /* the whole buffer is there */
    (void)last;
  }
  free(rgba);
  return 0;
}

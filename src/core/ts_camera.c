#include "ts_camera.h"

#include <string.h>

const char *const ts_camera_names[TS_CAMERA_COUNT + 1] = { "follow", "follow_north", "overview", NULL };

int ts_camera_from_name(const char *name)
{
  for (int i = 0; i < TS_CAMERA_COUNT; i++)
    if (strcmp(name, ts_camera_names[i]) == 0)
      return i;
  return -1;
}

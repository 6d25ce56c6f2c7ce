/* ts_camera.h: the ways a run can be looked at. The scene layer draws them; scenario files and
 * the command line name them. The list is kept in the core, beside the field table, so that every
 * layer shares one enum and one names table. */
#ifndef TS_CAMERA_H
#define TS_CAMERA_H

typedef enum ts_camera_mode {
  TS_CAMERA_FOLLOW = 0,        /* centred on the aircraft, heading up */
  TS_CAMERA_FOLLOW_NORTH = 1,  /* centred on the aircraft, north up */
  TS_CAMERA_OVERVIEW = 2,      /* fixed, framing the whole run */
  TS_CAMERA_COUNT
} ts_camera_mode;

/* "follow", "follow_north", "overview", then NULL. */
extern const char *const ts_camera_names[TS_CAMERA_COUNT + 1];

/* The mode called name, or -1. */
int ts_camera_from_name(const char *name);

#endif

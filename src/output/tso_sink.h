/* tso_sink.h: a place rendered frames go: a folder of PNG files, a video (tso_video_sink), a
 * function of the caller's (tests, benchmarks). The frame pool (tso_frames) hands every frame to
 * every sink; a new kind of output is a new sink.
 *
 * Frames are bottom-up RGBA, width x height, as GL reads them back. */
#ifndef TSO_SINK_H
#define TSO_SINK_H

#include <stddef.h>
#include <stdint.h>

typedef struct tso_sink tso_sink;

struct tso_sink {
  const char *name;   /* "PNG", "video": for progress lines */
  int ordered;        /* 1: one frame at a time, in index order, on one thread (a stream);
                         0: any order, from several threads at once */
  /* Takes frame `index` at simulated time t [s]. Returns 0, or -1 with the reason in err. */
  int (*write)(tso_sink *s, const uint8_t *rgba, long index, double t, char *err, size_t cap);
  /* Ends the sink and frees it. ok = 0 abandons it (a partial video is removed). Returns 0, -1 when
   * it failed by itself (its own words in err), -2 when it was abandoned. */
  int (*finish)(tso_sink *s, int ok, char *err, size_t cap);
};

/* DIR/frame_NNNNNN.png for frame N, `title` in each file's tEXt (Scenario), zlib level 0..9.
 * DIR must exist. */
tso_sink *tso_sink_png_folder(const char *dir, const char *title, int width, int height, int level, char *err,
                              size_t cap);

/* Calls fn(user, rgba, index, t) for each frame, in order; fn returns 0, or -1 to fail the run. */
tso_sink *tso_sink_callback(int (*fn)(void *user, const uint8_t *rgba, long index, double t), void *user);

/* Ends s without a run (ok = 0); for callers whose run never started. Safe on NULL. */
void tso_sink_abandon(tso_sink *s);

#endif

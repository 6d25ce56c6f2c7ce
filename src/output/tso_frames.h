/* tso_frames.h: the frame pipeline. The renderer fills buffers from a fixed pool; worker threads
 * encode them to DIR/frame_NNNNNN.png while the next frames render. Memory stays at `slots`
 * frames whatever the length of the run. */
#ifndef TSO_FRAMES_H
#define TSO_FRAMES_H

#include <stddef.h>
#include <stdint.h>

typedef struct tso_frames_options {
  const char *dir;          /* folder for the PNG files (must exist) */
  const char *scenario;     /* written into each PNG's tEXt */
  int width, height;
  int png_level;            /* 0..9 */
  int threads;              /* encoder threads; 0 = the number of online CPUs */
  int slots;                /* frame buffers; 0 = threads + 2 */
} tso_frames_options;

typedef struct tso_frames tso_frames;

tso_frames *tso_frames_start(const tso_frames_options *opt, char *err, size_t cap);

/* A free buffer of width*height*4 bytes to render into; waits while all are busy. NULL once an
 * encoder has failed (see tso_frames_finish). */
uint8_t *tso_frames_acquire(tso_frames *fp);

/* Queues the buffer as frame `index` at time t [s]. */
void tso_frames_submit(tso_frames *fp, uint8_t *buf, long index, double t);

/* Waits for every queued frame, stops the threads and frees everything. Returns 0, or -1 with
 * the first encoder error in err. */
int tso_frames_finish(tso_frames *fp, char *err, size_t cap);

/* Frames written so far (thread-safe). */
long tso_frames_done(tso_frames *fp);

#endif

/* tso_frames.h: the frame pool. The renderer fills buffers from a fixed pool; every buffer goes to
 * every sink: parallel sinks (PNG files) are served by a pool of worker threads, each ordered sink
 * (a video stream) by a writer thread of its own that takes the frames in index order, while the
 * next frames render. One rendering feeds all; memory stays at `slots` frames whatever the length
 * of the run. The sinks stay the caller's (finish them after tso_frames_finish). */
#ifndef TSO_FRAMES_H
#define TSO_FRAMES_H

#include <stddef.h>
#include <stdint.h>

#include "tso_sink.h"

#define TSO_FRAMES_MAX_SINKS 8

typedef struct tso_frames_options {
  int width, height;
  int threads;              /* worker threads for the parallel sinks; 0 = the number of online CPUs */
  int slots;                /* frame buffers; 0 = threads + 2, + 1 per ordered sink */
  int nsinks;
  tso_sink *sinks[TSO_FRAMES_MAX_SINKS];
} tso_frames_options;

typedef struct tso_frames tso_frames;

tso_frames *tso_frames_start(const tso_frames_options *opt, char *err, size_t cap);

/* A free buffer of width*height*4 bytes to render into; waits while all are busy. NULL once a
 * sink has failed (see tso_frames_finish). */
uint8_t *tso_frames_acquire(tso_frames *fp);

/* Queues the buffer as frame `index` at time t [s]. Frames must be submitted in index order. */
void tso_frames_submit(tso_frames *fp, uint8_t *buf, long index, double t);

/* Waits for every queued frame, stops the threads and frees the pool (not the sinks). Returns 0,
 * or -1 with the first failure in err and *failed_sink set to its index (when not NULL). */
int tso_frames_finish(tso_frames *fp, char *err, size_t cap, int *failed_sink);

/* Frames each sink has taken so far (thread-safe); done[] has nsinks entries. */
void tso_frames_progress(tso_frames *fp, long *done);

#endif

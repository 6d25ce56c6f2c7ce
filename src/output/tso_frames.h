/* tso_frames.h: the frame pipeline. The renderer fills buffers from a fixed pool; encoder threads
 * write them to DIR/frame_NNNNNN.png and, in frame order, a writer thread streams them to the
 * video encoder, while the next frames render. One rendering feeds both; memory stays at `slots`
 * frames whatever the length of the run. */
#ifndef TSO_FRAMES_H
#define TSO_FRAMES_H

#include <stddef.h>
#include <stdint.h>

#include "tso_video.h"

typedef struct tso_frames_options {
  const char *dir;          /* folder for the PNG files (must exist); NULL = no PNG files */
  const char *scenario;     /* written into each PNG's tEXt */
  int width, height;
  int png_level;            /* 0..9 */
  int threads;              /* PNG encoder threads; 0 = the number of online CPUs */
  int slots;                /* frame buffers; 0 = threads + 2 */
  tso_video *video;         /* stream every frame to this video too; NULL = none */
} tso_frames_options;

typedef struct tso_frames tso_frames;

tso_frames *tso_frames_start(const tso_frames_options *opt, char *err, size_t cap);

/* A free buffer of width*height*4 bytes to render into; waits while all are busy. NULL once a
 * consumer has failed (see tso_frames_finish). */
uint8_t *tso_frames_acquire(tso_frames *fp);

/* Queues the buffer as frame `index` at time t [s]. Frames must be submitted in index order. */
void tso_frames_submit(tso_frames *fp, uint8_t *buf, long index, double t);

/* Waits for every queued frame, stops the threads and frees everything (not the video). Returns
 * 0, or -1 with the first error in err. */
int tso_frames_finish(tso_frames *fp, char *err, size_t cap);

/* Frames written as PNG and to the video so far (thread-safe). */
void tso_frames_progress(tso_frames *fp, long *png_done, long *video_done);

#endif

/* tso_video.h: a video encoded by the ffmpeg command-line tool from raw RGBA frames on its stdin.
 * ffmpeg is started with posix_spawn and an argument vector (never a shell), inherits no file
 * descriptor but the pipe and its log, writes to a temporary name that is renamed when it has
 * finished successfully, and is always waited for. Its stderr goes to a log file. */
#ifndef TSO_VIDEO_H
#define TSO_VIDEO_H

#include <stddef.h>
#include <stdint.h>

#include "tso_sink.h"

typedef enum tso_codec { TSO_CODEC_H264 = 0, TSO_CODEC_VP9 = 1 } tso_codec;

typedef struct tso_video_options {
  const char *ffmpeg;       /* path of the ffmpeg binary (tso_video_find_ffmpeg) */
  const char *path;         /* final file, .mp4 (h264) or .webm (vp9) */
  const char *log_path;     /* ffmpeg's stderr; removed after a clean run if empty */
  int width, height;        /* even */
  double fps;
  tso_codec codec;
  int crf;                  /* < 0: the codec's default (h264 20, vp9 32) */
  const char *preset;       /* x264 preset; NULL = "veryfast" */
  int threads;              /* encoder threads, pinned for reproducible output; 0 = 2 */
} tso_video_options;

typedef struct tso_video tso_video;

/* ffmpeg from $TAXISIM_FFMPEG, else the first executable `ffmpeg` on PATH. Returns 0, or -1
 * with a message saying how to install it. */
int tso_video_find_ffmpeg(char *out, size_t cap, char *err, size_t ecap);

/* The argument vector for options o writing to `output` (for tests and benchmarks): argv[] of at
 * most 64 entries, NULL-terminated, strings in buf. */
int tso_video_args(const tso_video_options *o, const char *output, char *buf, size_t cap, char **argv);

tso_video *tso_video_start(const tso_video_options *o, char *err, size_t cap);

/* Writes one bottom-up RGBA frame (ffmpeg flips it). Returns 0, or -1 once ffmpeg has gone away. */
int tso_video_write(tso_video *v, const uint8_t *rgba);

/* Abandons the video: ffmpeg is stopped (SIGTERM) unless it has already failed by itself. Call it
 * from the controlling thread once no writer is running (after tso_frames_finish). */
void tso_video_kill(tso_video *v);

/* Closes the pipe, waits for ffmpeg and, if it succeeded (exit status 0 and nothing in its log:
 * it runs with -loglevel error), renames the video into place. Otherwise
 * removes the partial video and returns -1 when ffmpeg failed (its last stderr lines in err), or
 * -2 when it was stopped by tso_video_kill. Frees v. */
int tso_video_finish(tso_video *v, char *err, size_t cap);

/* The video as a frame sink (tso_sink.h): starts ffmpeg now; finish(ok) is tso_video_finish, after
 * tso_video_kill when ok = 0. */
tso_sink *tso_video_sink(const tso_video_options *o, char *err, size_t cap);

#endif

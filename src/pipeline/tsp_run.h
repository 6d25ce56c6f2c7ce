/* tsp_run.h: `taxisim run` as a library call: a scenario simulated and rendered to its folder
 *
 *   DIR/NAME/trajectory.csv, summary.json, frames/frame_NNNNNN.png, NAME.mp4 (or .webm), NAME.acmi
 *
 * several at once in child processes, or several in one video (compare mode). A run first removes
 * what an earlier run left in its folder, so that afterwards the folder holds exactly this run's
 * outputs (files taxisim never makes are left alone). */
#ifndef TSP_RUN_H
#define TSP_RUN_H

#include <stddef.h>

#include "tso_video.h"
#include "tsp_render.h"
#include "tsp_show.h"

/* One scenario of tsp_run_parallel, as its child last reported it. */
typedef struct tsp_case_progress {
  enum { TSP_CASE_WAITING, TSP_CASE_RUNNING, TSP_CASE_DONE, TSP_CASE_FAILED } state;
  long done, total;           /* frames the slowest output has taken, of the timeline's; 0, 0 before the first report */
  double elapsed_s;           /* [s] since that case's first frame */
} tsp_case_progress;

/* What to make and how. Start from tsp_run_defaults() and change what differs. */
typedef struct tsp_run_options {
  const char *out_dir;        /* "out" */
  int no_frames;              /* 1: no PNG files (the fast path) */
  int no_video;               /* 1: no video */
  int acmi;                   /* 1: also NAME.acmi for Tacview (needs the scenario's [location]) */
  int png_level;              /* zlib level 0..9; 1 */
  double start, end;          /* [s] the window; 0, NAN = the scenario's duration */
  double speed;               /* playback speed; 1 */
  tsp_look look;              /* title card 2 s, no end card, SI units */
  const char *ffmpeg;         /* path of ffmpeg (tso_video_find_ffmpeg), required with video */
  tso_codec codec;            /* h264 */
  int crf;                    /* -1: the codec's default */
  const char *preset;         /* x264 preset, NULL = veryfast */
  tsp_render_options render;  /* backend, msaa, threads, callbacks: zero = defaults */
  /* told of what a run's summary warns about (linear tyres past the friction bound); may be NULL */
  void (*warn)(void *user, const char *scenario, const char *warning);
  /* tsp_run_parallel only: every case's progress, in the parent, about every 0.25 s and once
   * more (final = 1) when all have ended; render.user is passed. May be NULL. */
  void (*cases_progress)(void *user, const tsp_case_progress *cases, int n, int final);
} tsp_run_options;

tsp_run_options tsp_run_defaults(void);

/* The timeline of sc under o: from o->start to o->end (or the duration), at sc's frame rate. */
tsp_timeline tsp_run_timeline(const tsc_scenario *sc, const tsp_run_options *o);

/* The output folder of a scenario: DIR/NAME into buf. Returns 0, or -1 when it does not fit. */
int tsp_run_folder(const tsp_run_options *o, const char *name, char *buf, size_t cap, char *err, size_t ecap);

/* One scenario to its folder. Returns 0, -1 with the reason in err, -2 interrupted. */
int tsp_run_one(const tsc_scenario *sc, const tsp_run_options *o, char *err, size_t cap);

/* n scenarios (2 .. TSP_MAX_CASES) in one video, DIR/compare/compare.mp4 and its frames; each
 * case's trajectory and summary in its own folder. The longest case sets the frame count. */
int tsp_run_compare(const tsc_scenario *sc, int n, const tsp_run_options *o, char *err, size_t cap);

/* n scenarios, up to `jobs` at once, each in a child process (own GL context). done(user, i, rc,
 * err) is called in the child after scenario i ran. The children report their progress to the
 * parent through shared memory; o->cases_progress shows it. Interrupting (interrupted() turning true in
 * the parent) stops the children (SIGTERM) and no new ones start. Returns the number of scenarios
 * that failed, or -1 when interrupted. Call it before this process has made a GL context: a
 * child forked from a process with renderer threads could inherit a lock held by one. */
int tsp_run_parallel(const tsc_scenario *sc, int n, int jobs, const tsp_run_options *o,
                     void (*done)(void *user, int i, int rc, const char *err), void *user);

/* mkdir -p of path (made with 0777 & ~umask). Returns 0, or -1 with "PATH: cannot create the
 * folder: reason" in err. */
int tsp_make_dir(const char *path, char *err, size_t cap);

#endif

/* tsp_render.h: a show rendered frame by frame into a list of sinks (PNG folder, video, a
 * function). The loop of MuJoCo's record.cc: build the scene of frame k, draw it, read it back into
 * a pooled buffer, hand it to every sink, while earlier frames are still being encoded. */
#ifndef TSP_RENDER_H
#define TSP_RENDER_H

#include <stddef.h>

#include "tso_sink.h"
#include "tsp_show.h"
#include "tsr_context.h"

#define TSP_MAX_SINKS 8

typedef struct tsp_progress {
  long rendered, total;       /* frames drawn so far, of the timeline's */
  int nsinks;
  long done[TSP_MAX_SINKS];   /* frames each sink has taken */
  const char *sink_name[TSP_MAX_SINKS];
  double elapsed_s;           /* [s] wall time since the first frame */
  int final;                  /* 1 on the last call, after every sink finished */
} tsp_progress;

typedef struct tsp_render_options {
  tsr_backend backend;        /* default osmesa */
  int msaa;                   /* GL samples, 0 = shader anti-aliasing (default) */
  int threads;                /* encoder threads for parallel sinks; 0 = the number of CPUs */
  void (*progress)(void *user, const tsp_progress *p); /* about every 0.25 s; may be NULL */
  int (*interrupted)(void *user);                      /* polled once a frame; may be NULL */
  void (*info)(void *user, const char *gl_renderer);   /* once, the GL renderer in use; may be NULL */
  void *user;
} tsp_render_options;

/* Renders every frame of show->timeline into every sink, then finishes every sink: on success
 * normally, on failure or interrupt abandoning them (no partial video is kept). Takes ownership of
 * the sinks. Returns 0, -1 with the reason in err (a sink's own words first), or -2 interrupted. */
int tsp_render(const tsp_show *show, const tsp_render_options *o, tso_sink *const *sinks, int nsinks, char *err,
               size_t cap);

#endif

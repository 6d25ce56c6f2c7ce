/* tsp_timeline.h: which simulated times the frames of a video show. Frame k shows
 * t = start + (k - lead frames) * speed / fps, up to `end`: speed < 1 is slow motion (more frames
 * for the same simulated time), fps is the video's frame rate. `lead` seconds of video come before
 * the window (the title card under --start): their times are before `start`, and the scene holds
 * the window's first instant on them (tsv_view.hold_until). */
#ifndef TSP_TIMELINE_H
#define TSP_TIMELINE_H

typedef struct tsp_timeline {
  double start, end;   /* [s] simulated time of the first and (at most) the last frame */
  double fps;          /* [1/s] video frames per second of playback */
  double speed;        /* simulated seconds per second of playback; 0 = 1 */
  double lead;         /* [s of video] frames before the window, 0 = none */
} tsp_timeline;

/* The frames before the window: round(lead * fps). */
long tsp_timeline_lead_frames(const tsp_timeline *t);

/* The lead frames and floor((end - start) / speed * fps) + 1 frames. */
long tsp_timeline_frames(const tsp_timeline *t);

/* The simulated time [s] of frame k. */
double tsp_timeline_time(const tsp_timeline *t, long k);

/* Simulated seconds per video second (speed, or 1 when unset). */
double tsp_timeline_speed(const tsp_timeline *t);

#endif

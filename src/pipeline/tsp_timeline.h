/* tsp_timeline.h: which simulated times the frames of a video show. Frame k shows
 * t = start + k * speed / fps, up to `end`: speed < 1 is slow motion (more frames for the same
 * simulated time), fps is the video's frame rate. */
#ifndef TSP_TIMELINE_H
#define TSP_TIMELINE_H

typedef struct tsp_timeline {
  double start, end;   /* [s] simulated time of the first and (at most) the last frame */
  double fps;          /* [1/s] video frames per second of playback */
  double speed;        /* simulated seconds per second of playback; 0 = 1 */
} tsp_timeline;

/* floor((end - start) / speed * fps) + 1 frames. */
long tsp_timeline_frames(const tsp_timeline *t);

/* The simulated time [s] of frame k. */
double tsp_timeline_time(const tsp_timeline *t, long k);

/* Simulated seconds per video second (speed, or 1 when unset). */
double tsp_timeline_speed(const tsp_timeline *t);

#endif

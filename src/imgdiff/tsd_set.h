/* tsd_set.h: comparing sets of images: two PNG files, two folders of frames (paired by file name)
 * or two videos (decoded frame by frame), through one frame-source interface; a worker pool for
 * sources that can be listed ahead; a report struct with its text and JSON forms. */
#ifndef TSD_SET_H
#define TSD_SET_H

#include <stddef.h>
#include <stdint.h>
#include <stdio.h>

#include "tsd_diff.h"

typedef enum tsd_status {
  TSD_COMPARED = 0,   /* both present, compared */
  TSD_MISSING = 1,    /* only in A: missing in B */
  TSD_EXTRA = 2,      /* only in B: extra */
  TSD_ERROR = -1      /* could not be compared (unreadable, sizes differ, ...) */
} tsd_status;

typedef struct tsd_pair {
  char *name;         /* "frame_000012.png", "frame_000012" (videos), "A vs B" (two files) */
  tsd_status status;
  char *err;          /* TSD_ERROR: why */
  int w, h;
  tsd_result r;
  int pass;           /* within the tolerance */
} tsd_pair;

/* Start from tsd_set_defaults(). */
typedef struct tsd_set_options {
  tsd_options cmp;
  long max_pixels;    /* a pair passes with at most this many differing pixels; < 0: no limit */
  double max_ratio;   /* ... and at most this fraction; < 0: no limit */
  const char *diff_out; /* two files: the diff image's path; folders and videos: a folder for one
                           image per differing pair; NULL: none */
  int threads;        /* workers for folders; 0 = the number of CPUs */
  void (*progress)(void *user, long done, long total); /* total < 0 while unknown (videos) */
  void *user;
} tsd_set_options;

/* The defaults: tsd_options_defaults(), no differing pixel allowed, no ratio rule, no diff image. */
tsd_set_options tsd_set_defaults(void);

typedef struct tsd_report {
  const char *kind;   /* "images", "folders", "videos" */
  const char *a, *b;
  double threshold;
  tsd_pair *pairs;
  int n;
  int different, missing, extra, errors;
  char failure[1024]; /* a failure of the whole comparison (a folder unreadable, a video cut short) */
} tsd_report;

/* Compares a and b, whatever they are (two PNG files, two folders, two videos by their file
 * names). Returns the exit status: 0 all pairs within tolerance, 1 different (or frames missing or
 * extra), 2 error (the report's failure, or a pair's error). The report is filled either way. */
int tsd_set_compare(const char *a, const char *b, const tsd_set_options *o, tsd_report *rep);

/* The report as text lines (one per pair unless quiet, then the summary) on f; errors on err_f. */
void tsd_report_print(const tsd_report *rep, const tsd_set_options *o, int quiet, FILE *f, FILE *err_f);

/* The report as JSON (a newly allocated string), or NULL when out of memory. */
char *tsd_report_json(const tsd_report *rep, int status);

void tsd_report_free(tsd_report *rep);

#endif

/* cli_progress.h: the one progress line on a terminal (stderr), cut to the terminal's width so it
 * never wraps, and what it says for one run, for -j runs and for diff. */
#ifndef CLI_PROGRESS_H
#define CLI_PROGRESS_H

#include "tsp_render.h"
#include "tsp_run.h"

/* Columns of the terminal on stderr (TIOCGWINSZ), else $COLUMNS, else 80. */
int cli_terminal_width(void);

/* Writes "\r" text "\033[K" to stderr, text cut to width - 1 columns (text is ASCII or UTF-8;
 * cut between characters); a newline after it when final. */
void cli_progress_line(const char *text, int final);

/* The seconds left, or "" while too little has been seen to say (less than 1 s or no frame). */
void cli_progress_eta(char *buf, size_t cap, long done, long total, double elapsed_s);

/* "name: rendered 12/40, 10 frames, 12 video  24.0 frames/s  1 s left" */
void cli_progress_run(char *buf, size_t cap, const char *name, const tsp_progress *p);

/* "2/5 done, 1 failed; a 40%, b 12%  9 s left": the scenarios of a -j run, the running ones by name */
void cli_progress_cases(char *buf, size_t cap, const tsp_case_progress *c, const char *const *names, int n);

#endif

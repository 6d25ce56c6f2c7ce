/* tsp_results.h: a sweep's results.csv (tsp_sweep_merge) read back as a table of text cells, for
 * figures: RFC 4180 fields (quoted ones may hold commas, doubled quotes and newlines), every row
 * as wide as the header, columns found by name with or without their unit suffix. */
#ifndef TSP_RESULTS_H
#define TSP_RESULTS_H

#include <stddef.h>

typedef struct tsp_results {
  char *text;                 /* the file, cut into fields in place */
  char **cell;                /* rows x cols pointers into text; row 0 the header */
  long rows;                  /* the header included */
  int cols;
} tsp_results;

/* Reads path (at most 256 MiB). Returns 0; -2 for bad input (cannot open, a ragged row, no
 * header), -1 when out of memory; the reason in err. Free it with tsp_results_free either way. */
int tsp_results_read(tsp_results *t, const char *path, char *err, size_t cap);
void tsp_results_free(tsp_results *t);

/* The column named key, or key plus a unit suffix ("aircraft.mass" finds "aircraft.mass_kg")
 * when exactly one column has it; else -1 and "OPTION KEY: no such column in PATH; its columns:
 * ..." in err. */
int tsp_results_column(const tsp_results *t, const char *key, const char *path, const char *option, char *err,
                       size_t cap);

/* The cell of row r (1 = the first case) and column c. */
static inline const char *tsp_results_cell(const tsp_results *t, long r, int c) { return t->cell[r * t->cols + c]; }

#endif

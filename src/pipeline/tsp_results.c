#include "tsp_results.h"

#include <errno.h>
#include <stdio.h>
#include <string.h>

#include "ts_alloc.h"
#include "tsc_ini.h"

#define MAX_BYTES ((size_t)256 << 20) /* a million cases of a dozen columns fit with room to spare */

void tsp_results_free(tsp_results *t)
{
  ts_free(t->text);
  ts_free(t->cell);
  memset(t, 0, sizeof *t);
}

int tsp_results_read(tsp_results *t, const char *path, char *err, size_t cap)
{
  memset(t, 0, sizeof *t);
  size_t len = 0;
  tsc_read_status why;
  t->text = tsc_read_file(path, MAX_BYTES, "sweep's results.csv", &len, &why, err, cap);
  if (!t->text)
    return why == TSC_READ_NOMEM ? -1 : -2;
  size_t ncell = 0, cells_cap = 0;
  int col = 0;
  char *w = t->text, *p = t->text;
  while (*p || col > 0) { /* col > 0: a last empty field after a final comma */
    char *start = w;
    if (*p == '"') { /* quoted: copy down, undoubling quotes */
      p++;
      for (; *p; p++) {
        if (*p == '"' && p[1] != '"')
          break;
        if (*p == '"')
          p++; /* a doubled quote stands for one */
        *w++ = *p;
      }
      if (*p == '"')
        p++;
    } else {
      while (*p && *p != ',' && *p != '\n' && *p != '\r')
        *w++ = *p++;
    }
    const char end = *p;
    if (*p == '\r')
      p++;
    if (*p == ',' || *p == '\n')
      p++;
    *w++ = '\0';
    if (ncell == cells_cap) {
      cells_cap = cells_cap ? 2 * cells_cap : 1024;
      char **c = ts_realloc(t->cell, cells_cap * sizeof *c);
      if (!c) {
        snprintf(err, cap, "%s: out of memory reading the file", path);
        return -1;
      }
      t->cell = c;
    }
    t->cell[ncell++] = start;
    col++;
    if (end != ',') { /* the end of a row */
      if (t->rows == 0)
        t->cols = col;
      else if (col != t->cols) {
        snprintf(err, cap, "%s:%ld: %d fields; the header has %d", path, t->rows + 1, col, t->cols);
        return -2;
      }
      t->rows++;
      col = 0;
    }
  }
  if (t->rows < 1 || t->cols < 2) {
    snprintf(err, cap, "%s: no header row; is this a sweep's results.csv?", path);
    return -2;
  }
  return 0;
}

int tsp_results_column(const tsp_results *t, const char *key, const char *path, const char *option, char *err,
                       size_t cap)
{
  int found = -1, matches = 0;
  const size_t n = strlen(key);
  for (int c = 0; c < t->cols; c++) {
    const char *name = t->cell[c];
    if (strcmp(name, key) == 0)
      return c;
    if (strncmp(name, key, n) == 0 && name[n] == '_' && !strchr(name + n + 1, '.')) {
      found = c;
      matches++;
    }
  }
  if (matches == 1)
    return found;
  int len = snprintf(err, cap, "%s %s: %s in %s; its columns: ", option, key,
                     matches ? "more than one column starts so" : "no such column", path);
  for (int c = 1; c < t->cols && len > 0 && (size_t)len < cap; c++)
    if (strcmp(t->cell[c], "error") != 0)
      len += snprintf(err + len, cap - (size_t)len, "%s%s", c > 1 ? ", " : "", t->cell[c]);
  return -1;
}

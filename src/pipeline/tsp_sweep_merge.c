/* tsp_sweep_merge: results.csv from a sweep's case files (tsp_sweep.h). */
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <cJSON.h>

#include "ts_alloc.h"
#include "tsc_plan.h"
#include "tso_file.h"
#include "tsp_sweep.h"

static cJSON *read_json(const char *path, int *missing)
{
  size_t n;
  tsc_read_status why;
  char err[64];
  char *buf = tsc_read_file(path, TSP_SWEEP_JSON_MAX, "sweep file", &n, &why, err, sizeof err);
  *missing = why == TSC_READ_MISSING;
  cJSON *j = buf ? cJSON_Parse(buf) : NULL;
  ts_free(buf);
  return j;
}

/* an RFC 4180 field: quoted when it holds a comma, a quote or a line break */
static void put_field(FILE *f, const char *s)
{
  if (!strpbrk(s, ",\"\r\n")) {
    fputs(s, f);
    return;
  }
  fputc('"', f);
  for (; *s; s++) {
    if (*s == '"')
      fputc('"', f);
    fputc(*s, f);
  }
  fputc('"', f);
}

static const cJSON *at_path(const cJSON *root, const char *path)
{
  char part[128];
  const cJSON *j = root;
  while (j && *path) {
    const size_t n = strcspn(path, ".");
    snprintf(part, sizeof part, "%.*s", (int)n, path);
    j = cJSON_IsObject(j) ? cJSON_GetObjectItemCaseSensitive(j, part) : NULL;
    path += n + (path[n] == '.');
  }
  return j;
}

static void put_metric(FILE *f, const cJSON *v)
{
  char buf[64];
  if (cJSON_IsNumber(v)) {
    tsc_format_number(v->valuedouble == 0 ? 0.0 : v->valuedouble, buf, sizeof buf);
    fputs(buf, f);
  } else if (cJSON_IsBool(v)) {
    fputc(cJSON_IsTrue(v) ? '1' : '0', f);
  } else if (cJSON_IsString(v)) {
    put_field(f, v->valuestring);
  }
  /* null, absent, an object: an empty cell */
}

/* "3, 7-9" of the missing indices into out */
static void note_missing(char *out, size_t cap, long *run_start, long k, int flush)
{
  if (!flush && *run_start < 0) {
    *run_start = k;
    return;
  }
  if (flush && *run_start >= 0) {
    const size_t n = strlen(out);
    if (n + 40 < cap) {
      if (*run_start == k)
        snprintf(out + n, cap - n, "%s%ld", n ? ", " : "", k);
      else
        snprintf(out + n, cap - n, "%s%ld-%ld", n ? ", " : "", *run_start, k);
    } else if (n + 4 < cap && strcmp(out + n - 3, "...") != 0) {
      strcat(out, "...");
    }
    *run_start = -1;
  }
}

int tsp_sweep_worst(const char *dir, const char *metric, long *k, double *value, char *err, size_t cap)
{
  char path[4400];
  int missing = 0;
  snprintf(path, sizeof path, "%s/sweep.json", dir);
  cJSON *man = read_json(path, &missing);
  const cJSON *ncases = at_path(man, "cases");
  if (!cJSON_IsNumber(ncases)) {
    snprintf(err, cap, "%s: %s", path, missing ? "no such file: run the sweep first" : "not a sweep's manifest");
    cJSON_Delete(man);
    return -1;
  }
  const long n = (long)ncases->valuedouble;
  cJSON_Delete(man);
  *k = -1;
  for (long i = 0; i < n; i++) {
    snprintf(path, sizeof path, "%s/cases/%ld/summary.json", dir, i);
    cJSON *c = read_json(path, &missing);
    const cJSON *v = at_path(c, metric);
    if (c && !at_path(c, "sweep.error") && cJSON_IsNumber(v) && (*k < 0 || v->valuedouble > *value)) {
      *k = i;
      *value = v->valuedouble;
    }
    cJSON_Delete(c);
  }
  if (*k < 0) {
    snprintf(err, cap, "%s: no case that ran has a number at %s", dir, metric);
    return -1;
  }
  return 0;
}

int tsp_sweep_merge(const char *dir, long *rows, char *err, size_t cap)
{
  char path[4400];
  int missing = 0;
  snprintf(path, sizeof path, "%s/sweep.json", dir);
  cJSON *man = read_json(path, &missing);
  const cJSON *ncases = at_path(man, "cases"), *vals = at_path(man, "values"), *mets = at_path(man, "metrics");
  if (!man || !cJSON_IsNumber(ncases) || !cJSON_IsArray(vals) || !cJSON_IsArray(mets)) {
    snprintf(err, cap, "%s: %s", path, missing ? "no such file (is this a sweep's folder DIR/NAME?)" : "not a sweep's manifest");
    cJSON_Delete(man);
    return -1;
  }
  const long n = (long)ncases->valuedouble;
  snprintf(path, sizeof path, "%s/results.csv", dir);
  tso_file out = { 0 };
  if (tso_file_open(&out, path, err, cap) != 0) {
    cJSON_Delete(man);
    return -1;
  }
  FILE *f = out.f;
  fputs("case", f);
  const cJSON *it;
  cJSON_ArrayForEach(it, vals) { fputc(',', f); put_field(f, cJSON_IsString(it) ? it->valuestring : ""); }
  cJSON_ArrayForEach(it, mets) { fputc(',', f); put_field(f, cJSON_IsString(it) ? it->valuestring : ""); }
  fputs(",error\n", f);
  long present = 0, run = -1;
  char gone[1024] = "";
  int rc = 0;
  for (long k = 0; k < n && rc == 0; k++) {
    snprintf(path, sizeof path, "%s/cases/%ld/summary.json", dir, k);
    cJSON *c = read_json(path, &missing);
    const cJSON *sw = at_path(c, "sweep");
    if (!c || !cJSON_IsObject(sw)) {
      cJSON_Delete(c);
      if (!missing) {
        snprintf(err, cap, "%s: unreadable or not a sweep case", path);
        rc = -1;
        break;
      }
      note_missing(gone, sizeof gone, &run, k, 0);
      continue;
    }
    note_missing(gone, sizeof gone, &run, k - 1, 1);
    present++;
    fprintf(f, "%ld", k);
    const cJSON *cv = at_path(sw, "values");
    cJSON_ArrayForEach(it, vals) {
      fputc(',', f);
      const cJSON *v = cJSON_IsString(it) && cJSON_IsObject(cv) ? cJSON_GetObjectItemCaseSensitive(cv, it->valuestring) : NULL;
      if (cJSON_IsString(v))
        put_field(f, v->valuestring);
    }
    cJSON_ArrayForEach(it, mets) {
      fputc(',', f);
      if (cJSON_IsString(it))
        put_metric(f, at_path(c, it->valuestring));
    }
    fputc(',', f);
    const cJSON *e = at_path(sw, "error");
    if (cJSON_IsString(e))
      put_field(f, e->valuestring);
    fputc('\n', f);
    cJSON_Delete(c);
  }
  note_missing(gone, sizeof gone, &run, n - 1, 1);
  cJSON_Delete(man);
  if (rc != 0) {
    tso_file_abort(&out);
    return -1;
  }
  if (tso_file_commit(&out, err, cap) != 0)
    return -1;
  if (rows)
    *rows = present;
  if (present < n) {
    snprintf(err, cap, "%ld of %ld cases missing: %s", n - present, n, gone);
    return 1;
  }
  return 0;
}

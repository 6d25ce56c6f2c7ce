#include "tsp_sweep.h"

#include <errno.h>
#include <pthread.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cJSON.h>

#include "ts_alloc.h"
#include "tsc_scenario.h"
#include "tso_file.h"
#include "tso_summary.h"
#include "tsp_run.h"
#include "tsp_simulate.h"

/* base with the one override (or none) through the scenario reader */
static int check_one(const tsp_sweep *s, const char *assets, const tsc_override *ov, int n, char *err, size_t cap)
{
  tsc_scenario *sc = ts_malloc(sizeof *sc);
  if (!sc) {
    snprintf(err, cap, "out of memory");
    return -1;
  }
  tsc_error e;
  const int rc = tsc_scenario_parse_with(s->plan.base, s->base_text, s->base_len, assets, ov, n, sc, &e);
  ts_free(sc);
  if (rc != 0)
    snprintf(err, cap, "%s", e.msg);
  return rc;
}

#define TEXT_CAP (TSC_INI_MAX_VALUE + 1)

/* The override of axis i with case value v, its text in buf (TEXT_CAP bytes). */
static int override_of(const tsp_sweep *s, int i, const char *v, char *buf, tsc_override *ov, char *err, size_t cap)
{
  const tsc_axis *a = &s->plan.axes[i];
  char why[300];
  if (tsc_plan_apply(a, s->base_value[i], v, buf, TEXT_CAP, why, sizeof why) != 0) {
    snprintf(err, cap, "%s:%d: [vary] %s.%s: %s", s->plan.path, a->line, a->section, a->key, why);
    return -1;
  }
  *ov = (tsc_override){ a->section, a->key, buf, s->plan.path, a->line };
  return 0;
}

/* The overrides of case k; texts in buf (naxes x TEXT_CAP bytes). */
static int case_overrides(const tsp_sweep *s, char values[][TSC_PLAN_VALUE], char *buf, tsc_override *ov, char *err,
                          size_t cap)
{
  for (int i = 0; i < s->plan.naxes; i++)
    if (override_of(s, i, values[i], buf + (size_t)i * TEXT_CAP, &ov[i], err, cap) != 0)
      return -1;
  return 0;
}

int tsp_sweep_check_metric(const tsp_sweep *s, const char *metric, char *why, size_t cap)
{
  /* a case's summary.json: the run's summary and "sweep": {case, values: {column: text}, error} */
  if (strncmp(metric, "sweep.", 6) != 0 && strcmp(metric, "sweep") != 0)
    return tso_summary_check_path(metric, why, cap);
  const char *m = metric + 6;
  if (strcmp(metric, "sweep") == 0 || strcmp(m, "values") == 0) {
    snprintf(why, cap, "%s is a group of values; give one of its members", metric);
    return -2;
  }
  if (strcmp(m, "case") == 0 || strcmp(m, "error") == 0)
    return 0;
  for (int i = 0; i < s->plan.naxes; i++)
    if (strncmp(m, "values.", 7) == 0 && strcmp(m + 7, s->plan.axes[i].column) == 0)
      return 0;
  char cols[1024] = "";
  for (int i = 0; i < s->plan.naxes; i++) {
    const size_t n = strlen(cols);
    snprintf(cols + n, sizeof cols - n, "%ssweep.values.%s", ", ", s->plan.axes[i].column);
  }
  snprintf(why, cap, "summary.json has no %s; sweep has sweep.case, sweep.error%s", metric, cols);
  return -1;
}

/* every metric of the plan one that a case's summary can have (one absent from some runs, a stop
 * distance say, is an empty cell: it does not apply; a typo would be an empty column) */
static int check_metrics(const tsp_sweep *s, char *err, size_t cap)
{
  for (int i = 0; i < s->plan.nmetrics; i++) {
    char why[1200];
    const int rc = tsp_sweep_check_metric(s, s->plan.metrics[i], why, sizeof why);
    if (rc != 0) {
      snprintf(err, cap, "%s:%d: [sweep] metrics: %s %s: %s (docs/sweeps.md)", s->plan.path, s->plan.metrics_line,
               rc == -1 ? "unknown metric" : "metric", s->plan.metrics[i], why);
      return -1;
    }
  }
  return 0;
}

int tsp_sweep_open(tsp_sweep *s, const char *plan_path, const tsp_sweep_options *o, char *err, size_t cap)
{
  memset(s, 0, sizeof *s);
  tsc_error e;
  if (tsc_plan_load(plan_path, &s->plan, &e) != 0) {
    snprintf(err, cap, "%s", e.msg);
    return -1;
  }
  if (check_metrics(s, err, cap) != 0)
    return -1;
  s->base_text = tsc_read_file(s->plan.base, TSC_INI_MAX_BYTES, "scenario file", &s->base_len, NULL, err, cap);
  if (!s->base_text || check_one(s, o->assets, NULL, 0, err, cap) != 0)
    return -1;
  int ops = 0;
  for (int i = 0; i < s->plan.naxes; i++)
    ops |= s->plan.axes[i].op != TSC_OP_SET;
  if (ops) {   /* the base's values that shifts and scales start from */
    tsc_ini ini;
    if (tsc_ini_parse(&ini, s->plan.base, s->base_text, s->base_len, &e) != 0) {
      snprintf(err, cap, "%s", e.msg);
      tsc_ini_free(&ini);
      return -1;
    }
    for (int i = 0; i < s->plan.naxes; i++) {
      const tsc_axis *a = &s->plan.axes[i];
      tsc_entry *be = a->op != TSC_OP_SET ? tsc_ini_find(&ini, a->section, a->key) : NULL;
      if (be && !(s->base_value[i] = ts_malloc(strlen(be->value) + 1))) {
        tsc_ini_free(&ini);
        snprintf(err, cap, "out of memory");
        return -1;
      }
      if (be)
        strcpy(s->base_value[i], be->value);
      else if (a->op != TSC_OP_SET) {
        snprintf(err, cap, "%s:%d: [vary] %s.%s: a %s needs the key in the base scenario %s", s->plan.path, a->line,
                 a->section, a->key, a->op == TSC_OP_SHIFT ? "shift" : "scale", s->plan.base);
        tsc_ini_free(&ini);
        return -1;
      }
    }
    tsc_ini_free(&ini);
  }
  char *text = ts_malloc(TEXT_CAP);
  if (!text) {
    snprintf(err, cap, "out of memory");
    return -1;
  }
  for (int i = 0; i < s->plan.naxes; i++) {
    const tsc_axis *a = &s->plan.axes[i];
    for (long j = 0; j < a->n; j++) {
      char v[TSC_PLAN_VALUE];
      if (a->kind == TSC_AXIS_LIST) {
        snprintf(v, sizeof v, "%s", a->item[j]);
      } else {
        if (j != 0 && j != a->n - 1)
          continue;
        tsc_format_number(j == 0 ? a->p[0] : a->p[0] + (double)j * a->p[1], v, sizeof v);
      }
      tsc_override ov;
      if (override_of(s, i, v, text, &ov, err, cap) != 0 || check_one(s, o->assets, &ov, 1, err, cap) != 0) {
        ts_free(text);
        return -1;
      }
    }
  }
  ts_free(text);
  const char *out = o->out_dir ? o->out_dir : "out";
  if (snprintf(s->dir, sizeof s->dir, "%s/%s", out, s->plan.name) >= (int)sizeof s->dir) {
    snprintf(err, cap, "%.200s...: path too long", out);
    return -1;
  }
  return 0;
}

void tsp_sweep_close(tsp_sweep *s)
{
  for (int i = 0; i < s->plan.naxes; i++) {
    ts_free(s->base_value[i]);
    s->base_value[i] = NULL;
  }
  tsc_plan_free(&s->plan);
  ts_free(s->base_text);
  s->base_text = NULL;
}

static char *manifest(const tsp_sweep *s)
{
  cJSON *root = cJSON_CreateObject();
  cJSON_AddStringToObject(root, "name", s->plan.name);
  cJSON_AddNumberToObject(root, "cases", (double)s->plan.ncases);
  cJSON_AddNumberToObject(root, "runs", (double)s->plan.runs);
  char seed[32];
  snprintf(seed, sizeof seed, "%llu", (unsigned long long)s->plan.seed);
  cJSON_AddStringToObject(root, "seed", seed);
  cJSON *cols = cJSON_AddArrayToObject(root, "values");
  for (int i = 0; i < s->plan.naxes; i++)
    cJSON_AddItemToArray(cols, cJSON_CreateString(s->plan.axes[i].column));
  cJSON *met = cJSON_AddArrayToObject(root, "metrics");
  for (int i = 0; i < s->plan.nmetrics; i++)
    cJSON_AddItemToArray(met, cJSON_CreateString(s->plan.metrics[i]));
  char *txt = cJSON_Print(root);
  cJSON_Delete(root);
  return txt;
}

static int write_text(const char *path, const char *text, char *err, size_t cap)
{
  tso_file f = { 0 };
  if (tso_file_open(&f, path, err, cap) != 0)
    return -1;
  if (fputs(text, f.f) < 0 || fputc('\n', f.f) < 0) {
    snprintf(err, cap, "%s: write failed: %s", path, strerror(errno));
    tso_file_abort(&f);
    return -1;
  }
  return tso_file_commit(&f, err, cap);
}

int tsp_sweep_prepare(tsp_sweep *s, const tsp_sweep_options *o, char *err, size_t cap)
{
  char path[4200];
  snprintf(path, sizeof path, "%s/cases", s->dir);
  if (tsp_make_dir(path, err, cap) != 0)
    return -1;
  char *txt = manifest(s);
  if (!txt) {
    snprintf(err, cap, "out of memory");
    return -1;
  }
  snprintf(path, sizeof path, "%s/sweep.json", s->dir);
  size_t n = 0;
  char why[64];
  char *old = access(path, F_OK) == 0 ? tsc_read_file(path, TSP_SWEEP_JSON_MAX, "sweep's sweep.json", &n, NULL, why, sizeof why)
                                      : NULL;
  int rc = 0;
  if (old && !o->force && (n != strlen(txt) + 1 || memcmp(old, txt, n - 1) != 0)) {
    snprintf(err, cap, "%s: the folder holds another plan's sweep (cases, values or metrics differ); use --force to "
             "replace its results, or another -o", path);
    rc = -2;
  } else if (!old || o->force) {
    rc = write_text(path, txt, err, cap);
  }
  ts_free(old);
  cJSON_free(txt);
  return rc;
}

static cJSON *sweep_object(const tsp_sweep *s, long k, char values[][TSC_PLAN_VALUE])
{
  cJSON *sw = cJSON_CreateObject();
  cJSON_AddNumberToObject(sw, "case", (double)k);
  cJSON *vals = cJSON_AddObjectToObject(sw, "values");
  for (int i = 0; i < s->plan.naxes; i++)
    cJSON_AddStringToObject(vals, s->plan.axes[i].column, values[i]);
  return sw;
}

char *tsp_sweep_case_json(const tsp_sweep *s, long k, const char *assets, const char *csv,
                          int (*interrupted)(void *user), void *user, int *failed)
{
  char values[TSC_PLAN_MAX_AXES][TSC_PLAN_VALUE];
  tsc_override ov[TSC_PLAN_MAX_AXES];
  *failed = 0;
  if (tsc_plan_case(&s->plan, k, values) != 0)
    return NULL;
  tsc_scenario *sc = ts_malloc(sizeof *sc);
  char *buf = ts_malloc((size_t)(s->plan.naxes > 0 ? s->plan.naxes : 1) * TEXT_CAP);
  if (!sc || !buf) {
    ts_free(sc);
    ts_free(buf);
    return NULL;
  }
  char msg[1200] = "";
  tsc_error e;
  char *summary = NULL;    /* the run's summary.json text; cJSON_Parse is not used here: it writes a global */
  if (case_overrides(s, values, buf, ov, msg, sizeof msg) != 0) {
    /* msg holds the reason */
  } else if (tsc_scenario_parse_with(s->plan.base, s->base_text, s->base_len, assets, ov, s->plan.naxes, sc, &e) != 0) {
    snprintf(msg, sizeof msg, "%s", e.msg);
  } else {
    ts_stats st;
    const tsp_sim_files files = { csv, NULL };
    const int r = tsp_simulate(sc, csv ? &files : NULL, NULL, &st, interrupted, user, msg, sizeof msg);
    if (r == -2) {
      ts_free(sc);
      ts_free(buf);
      *failed = -2;
      return NULL;
    }
    if (r == 0) {
      const tso_summary_meta meta = tsp_summary_meta(sc);
      summary = tso_summary_json(&meta, &sc->model, &st);
      if (!summary) {
        ts_free(sc);
        ts_free(buf);
        return NULL;
      }
    }
  }
  ts_free(sc);
  ts_free(buf);
  cJSON *sw = sweep_object(s, k, values);
  if (!summary) {
    *failed = 1;
    cJSON_AddStringToObject(sw, "error", msg);
  }
  char *stxt = cJSON_Print(sw);
  cJSON_Delete(sw);
  if (!stxt) {
    ts_free(summary);
    return NULL;
  }
  /* the summary's object with "sweep" as its last member, indented one level as cJSON would */
  size_t head = 0;
  if (summary) {
    const char *close = strrchr(summary, '}');   /* the root's: "...\n}\n" -> "..." */
    head = close ? (size_t)(close - summary) : 0;
    while (head > 0 && summary[head - 1] == '\n')
      head--;
  }
  size_t lines = 0;
  for (const char *c = stxt; *c; c++)
    lines += *c == '\n';
  const size_t n = strlen(stxt);
  char *out = ts_malloc(head + n + lines + 32);
  if (out) {
    size_t w = 0;
    if (summary) {
      memcpy(out, summary, head);
      w = head;
      memcpy(out + w, ",\n", 2);
      w += 2;
    } else {
      memcpy(out, "{\n", 2);
      w = 2;
    }
    memcpy(out + w, "\t\"sweep\":\t", 10);
    w += 10;
    for (const char *c = stxt; *c; c++) {
      out[w++] = *c;
      if (*c == '\n')
        out[w++] = '\t';
    }
    memcpy(out + w, "\n}", 3);
    w += 3;
    out[w] = '\0';
  }
  cJSON_free(stxt);
  ts_free(summary);
  return out;
}

int tsp_sweep_scenario(const tsp_sweep *s, long k, const char *assets, tsc_scenario *sc, char *err, size_t cap)
{
  char values[TSC_PLAN_MAX_AXES][TSC_PLAN_VALUE];
  tsc_override ov[TSC_PLAN_MAX_AXES];
  if (tsc_plan_case(&s->plan, k, values) != 0) {
    snprintf(err, cap, "case %ld: not a case of this plan; cases are 0 to %ld", k, s->plan.ncases - 1);
    return -1;
  }
  char *buf = ts_malloc((size_t)(s->plan.naxes > 0 ? s->plan.naxes : 1) * TEXT_CAP);
  if (!buf) {
    snprintf(err, cap, "out of memory");
    return -1;
  }
  tsc_error e;
  int rc = case_overrides(s, values, buf, ov, err, cap);
  if (rc == 0 && tsc_scenario_parse_with(s->plan.base, s->base_text, s->base_len, assets, ov, s->plan.naxes, sc, &e) != 0) {
    snprintf(err, cap, "%s", e.msg);
    rc = -1;
  }
  ts_free(buf);
  if (rc != 0)
    return -1;
  snprintf(sc->name, sizeof sc->name, "case_%ld", k);
  return 0;
}

typedef struct pool {
  tsp_sweep *s;
  const tsp_sweep_options *o;
  pthread_mutex_t lock;
  long next, last;
  tsp_sweep_counts counts;
  int rc;                     /* 0, or the first failure: -1 write, -2 interrupted */
  char err[1200];
} pool;

static int run_case(pool *p, long k, int *status, char *err, size_t cap)
{
  char dir[4300], path[4400];
  snprintf(dir, sizeof dir, "%s/cases/%ld", p->s->dir, k);
  snprintf(path, sizeof path, "%s/summary.json", dir);
  if (!p->o->force && access(path, F_OK) == 0) {
    *status = 2;
    return 0;
  }
  char csv[4400];
  snprintf(csv, sizeof csv, "%s/trajectory.csv", dir);
  if (tsp_make_dir(dir, err, cap) != 0)
    return -1;
  int failed = 0;
  char *txt = tsp_sweep_case_json(p->s, k, p->o->assets, p->o->csv ? csv : NULL, p->o->interrupted, p->o->user, &failed);
  if (failed == -2) {
    snprintf(err, cap, "interrupted");
    return -2;
  }
  if (!txt) {
    snprintf(err, cap, "case %ld: out of memory", k);
    return -1;
  }
  const int rc = write_text(path, txt, err, cap);
  ts_free(txt);
  *status = failed;
  return rc;
}

static void *worker(void *arg)
{
  pool *p = arg;
  for (;;) {
    pthread_mutex_lock(&p->lock);
    const long k = p->rc == 0 && p->next <= p->last ? p->next++ : -1;
    pthread_mutex_unlock(&p->lock);
    if (k < 0)
      return NULL;
    int status = 0;
    char err[1200] = "";
    const int rc = run_case(p, k, &status, err, sizeof err);
    pthread_mutex_lock(&p->lock);
    if (rc != 0) {
      if (p->rc == 0) {
        p->rc = rc;
        snprintf(p->err, sizeof p->err, "%s", err);
      }
    } else {
      if (status == 2)
        p->counts.skipped++;
      else if (status == 1)
        p->counts.failed++;
      else
        p->counts.ran++;
      if (p->o->done)
        p->o->done(p->o->user, k, status, NULL);
    }
    pthread_mutex_unlock(&p->lock);
  }
}

int tsp_sweep_run(tsp_sweep *s, long first, long last, const tsp_sweep_options *o, tsp_sweep_counts *c, char *err,
                  size_t cap)
{
  pool p = { .s = s, .o = o, .next = first, .last = last };
  pthread_mutex_init(&p.lock, NULL);
  int jobs = o->jobs > 1 ? o->jobs : 1;
  if (jobs > last - first + 1)
    jobs = (int)(last - first + 1);
  pthread_t th[256];
  int started = 0;
  if (jobs > 256)
    jobs = 256;
  for (int i = 1; i < jobs; i++)
    if (pthread_create(&th[started], NULL, worker, &p) == 0)
      started++;
  worker(&p);
  for (int i = 0; i < started; i++)
    pthread_join(th[i], NULL);
  pthread_mutex_destroy(&p.lock);
  if (c)
    *c = p.counts;
  if (p.rc != 0)
    snprintf(err, cap, "%s", p.err);
  return p.rc;
}

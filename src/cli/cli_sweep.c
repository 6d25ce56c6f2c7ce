/* taxisim sweep: a plan's cases on N threads or one per call for a scheduler, and their merge. */
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cli.h"
#include "ts_alloc.h"
#include "tso_video.h"
#include "tsp_run.h"
#include "tsp_sweep.h"

typedef struct sweep_values {
  const char *out, *index, *assets, *render, *metric;
  double jobs;
  int list, force, quiet, csv;
} sweep_values;

#define V(m) offsetof(sweep_values, m)
static const cli_option options[] = {
  { "--output", 'o', CLI_PATH, "DIR", V(out), 0, 0, NULL, NULL, "output folder (default out): results in DIR/NAME/" },
  { "--jobs", 'j', CLI_WHOLE, "N", V(jobs), 1, 256, NULL, "the number of threads", "run N cases at once on threads of this process (default 1)" },
  { "--list", 0, CLI_FLAG, NULL, V(list), 0, 0, NULL, NULL, "print the case count and each case's values (CSV); run nothing" },
  { "--index", 0, CLI_TEXT, "K|env", V(index), 0, 0, NULL, NULL,
    "run case K only (0-based); env: K from $SLURM_ARRAY_TASK_ID, else\n$JOB_COMPLETION_INDEX (Kubernetes), else $PARALLEL_SEQ - 1 (GNU parallel)" },
  { "--force", 0, CLI_FLAG, NULL, V(force), 0, 0, NULL, NULL, "run cases that have a result already (default: skip them)" },
  { "--csv", 0, CLI_FLAG, NULL, V(csv), 0, 0, NULL, NULL, "also write each case's samples: DIR/NAME/cases/K/trajectory.csv" },
  { "--assets", 0, CLI_PATH, "DIR", V(assets), 0, 0, NULL, NULL, "look for aircraft files in DIR/aircraft/ first" },
  { "--render", 0, CLI_TEXT, "K|worst", V(render), 0, 0, NULL, NULL,
    "render case K, or the worst finished case (the largest --metric), as `run`\ndoes: DIR/NAME/render/case_K/ (frames, video); runs no other case" },
  { "--metric", 0, CLI_TEXT, "NAME", V(metric), 0, 0, NULL, NULL, "with --render worst: the metric (default the plan's first)" },
  { "--quiet", 'q', CLI_FLAG, NULL, V(quiet), 0, 0, NULL, NULL, "no report line (the one option of merge too)" },
};
#undef V

const cli_command cli_sweep_command = {
  "sweep", "PLAN | merge DIR/NAME", 1, 2,
  "Runs the cases of a sweep plan (an INI file, docs/sweeps.md): a grid of scenario values and\n"
  "Monte Carlo draws over a base scenario, summary only:\n"
  "  DIR/NAME/sweep.json, DIR/NAME/cases/K/summary.json\n"
  "`taxisim sweep merge DIR/NAME [-q]` gathers them into DIR/NAME/results.csv, one row per case:\n"
  "  case, each varied value (its unit in the name), each metric, error",
  options, (int)(sizeof options / sizeof options[0]),
  "Case K draws from the plan's seed and K alone: the same case on any machine, thread or order.\n"
  "Each result is written under a temporary name and renamed; a re-run skips finished cases.\n"
  "A case that fails (its values out of the aircraft's limits, say) is a result with an error.\n"
  "Exit status: 0 every case has a result (failed ones included), 1 runtime failure (merge:\n"
  "cases missing; results.csv holds the others), 2 bad usage or bad plan, 130/143 interrupted."
};

static int interrupted(void *user)
{
  (void)user;
  return cli_interrupted();
}

/* merge DIR/NAME [-q]: its own arguments (of the sweep's options only --quiet applies) */
static int merge(int argc, char **argv)
{
  const char *dir = NULL;
  int quiet = 0, options_done = 0;
  for (int i = 1; i < argc; i++) {
    const char *a = argv[i];
    if (!options_done && (strcmp(a, "-h") == 0 || strcmp(a, "--help") == 0)) {
      printf("usage: taxisim sweep merge DIR/NAME [-q]\n\nWrites DIR/NAME/results.csv from DIR/NAME/sweep.json and the "
             "case files; names the missing cases.\n\noptions:\n  -q, --quiet            no report line\n\n"
             "Exit status: 0 every case there, 1 cases missing or a failure, 2 bad usage.\n");
      return CLI_OK;
    }
    if (!options_done && strcmp(a, "--") == 0) {
      options_done = 1;
    } else if (!options_done && (strcmp(a, "-q") == 0 || strcmp(a, "--quiet") == 0)) {
      quiet = 1;
    } else if (!options_done && a[0] == '-' && a[1]) {
      fprintf(stderr, "taxisim sweep merge: %s does not apply to merge; it takes DIR/NAME and -q only\n", a);
      return CLI_USAGE;
    } else if (dir) {
      fprintf(stderr, "taxisim sweep merge: one operand, the sweep's folder DIR/NAME ('%s' is extra)\n", a);
      return CLI_USAGE;
    } else {
      dir = a;
    }
  }
  if (!dir || !dir[0]) {
    fprintf(stderr, "taxisim sweep merge: one operand, the sweep's folder DIR/NAME\n");
    return CLI_USAGE;
  }
  char err[1400];
  long rows = 0;
  const int rc = tsp_sweep_merge(dir, &rows, err, sizeof err);
  if (rc < 0) {
    fprintf(stderr, "taxisim sweep merge: %s\n", err);
    return CLI_RUNTIME;
  }
  if (rc > 0) /* missing cases are said even with -q: the exit status alone would not say which */
    fprintf(stderr, "taxisim sweep merge: %s/results.csv: %ld rows; %s\n", dir, rows, err);
  else if (!quiet) /* the report line, as the sweep's own, on stderr: stdout stays empty */
    fprintf(stderr, "taxisim sweep merge: %s/results.csv: %ld rows, every case\n", dir, rows);
  return rc == 0 ? CLI_OK : CLI_RUNTIME;
}

/* --index K or env: the case number, or -1 after a message */
static long pick_index(const char *option, const char *text, long ncases)
{
  const char *from = NULL;
  char buf[64];
  long offset = 0;
  if (strcmp(text, "env") == 0) {
    static const char *const vars[] = { "SLURM_ARRAY_TASK_ID", "JOB_COMPLETION_INDEX", "PARALLEL_SEQ" };
    for (int i = 0; i < 3 && !from; i++) {
      const char *v = getenv(vars[i]);
      if (v && v[0]) {
        from = vars[i];
        snprintf(buf, sizeof buf, "%s", v);
        offset = i == 2 ? 1 : 0;   /* GNU parallel counts from 1 */
      }
    }
    if (!from) {
      fprintf(stderr, "taxisim sweep: %s env: none of SLURM_ARRAY_TASK_ID, JOB_COMPLETION_INDEX, PARALLEL_SEQ "
                      "is set\n", option);
      return -1;
    }
    text = buf;
  }
  char *end = NULL;
  errno = 0;
  const long k = strtol(text, &end, 10) - offset;
  if (!text[0] || strspn(text, "0123456789") != strlen(text) || errno == ERANGE || k < 0 || k >= ncases) {
    fprintf(stderr, "taxisim sweep: %s %s%s%s: not a case of this plan; cases are 0 to %ld%s\n", option, text,
            from ? " from " : "", from ? from : "", ncases - 1,
            from && offset ? " ($PARALLEL_SEQ counts from 1)" : "");
    return -1;
  }
  if (from)
    fprintf(stderr, "taxisim sweep: case %ld from %s=%s\n", k, from, text);
  return k;
}

/* --render K|worst: case K simulated and rendered to DIR/NAME/render/case_K as `run` does */
static int render_case(tsp_sweep *s, const sweep_values *v)
{
  char err[4600];
  long k = -1;
  if (strcmp(v->render, "worst") == 0) {
    const char *metric = v->metric ? v->metric : s->plan.metrics[0];
    double value = 0;
    if (v->metric && tsp_sweep_check_metric(s, v->metric, err, sizeof err) != 0) {
      fprintf(stderr, "taxisim sweep: --metric %s: %s\n", v->metric, err);
      return CLI_USAGE;
    }
    if (tsp_sweep_worst(s->dir, metric, &k, &value, err, sizeof err) != 0) {
      fprintf(stderr, "taxisim sweep: --render worst: %s\n", err);
      return CLI_RUNTIME;
    }
    char num[40];
    tsc_format_number(value, num, sizeof num);
    fprintf(stderr, "taxisim sweep: the worst case by %s is %ld (%s)\n", metric, k, num);
  } else if ((k = pick_index("--render", v->render, s->plan.ncases)) < 0) {
    return CLI_USAGE;
  }
  tsc_scenario *sc = ts_malloc(sizeof *sc);
  if (!sc) {
    fprintf(stderr, "taxisim: out of memory\n");
    return CLI_RUNTIME;
  }
  int rc = CLI_OK;
  tsp_run_options o = tsp_run_defaults();
  char dir[4300];
  snprintf(dir, sizeof dir, "%s/render", s->dir);
  o.out_dir = dir;
  tsr_backend backend;
  static char ffmpeg[4096];
  if (tsp_sweep_scenario(s, k, v->assets, sc, err, sizeof err) != 0) {
    fprintf(stderr, "taxisim sweep: case %ld: %s\n", k, err);
    rc = CLI_RUNTIME;
  } else if (tsr_backend_default(&backend, err, sizeof err) != 0 || tso_video_find_ffmpeg(ffmpeg, sizeof ffmpeg, err, sizeof err) != 0) {
    fprintf(stderr, "taxisim sweep: %s\n", err);
    rc = CLI_RUNTIME;
  } else {
    o.ffmpeg = ffmpeg;
    o.render = (tsp_render_options){ .backend = backend, .interrupted = interrupted };
    const int r = tsp_run_one(sc, &o, err, sizeof err);
    if (r != 0) {
      fprintf(stderr, "taxisim sweep: case %ld: %s\n", k, err);
      rc = r == -2 ? 128 + cli_interrupted() : CLI_RUNTIME;
    } else if (!v->quiet) {
      fprintf(stderr, "taxisim sweep: case %ld rendered to %s/case_%ld/\n", k, dir, k);
    }
  }
  ts_free(sc);
  return rc;
}

static void list_cases(const tsc_plan *p)
{
  printf("# %s: %ld cases (%ld grid points x %ld run%s), seed %llu\ncase", p->name, p->ncases, p->ngrid, p->runs, p->runs == 1 ? "" : "s",
         (unsigned long long)p->seed);
  for (int i = 0; i < p->naxes; i++)
    printf(",%s", p->axes[i].column);
  putchar('\n');
  char v[TSC_PLAN_MAX_AXES][TSC_PLAN_VALUE];
  for (long k = 0; k < p->ncases; k++) {
    tsc_plan_case(p, k, v);
    printf("%ld", k);
    for (int i = 0; i < p->naxes; i++)
      printf(",%s", v[i]);
    putchar('\n');
  }
}

int cli_sweep(int argc, char **argv)
{
  if (argc >= 2 && strcmp(argv[1], "merge") == 0)
    return merge(argc - 1, argv + 1);
  sweep_values v = { .jobs = 1 };
  const char *ops[2] = { NULL, NULL };
  int n = 0;
  const int pr = cli_parse(&cli_sweep_command, argc, argv, &v, ops, &n);
  if (pr != 0)
    return pr > 0 ? CLI_OK : CLI_USAGE;
  if (n != 1) {
    fprintf(stderr, "taxisim sweep: one plan at a time ('%s' is extra)\n", ops[1]);
    return CLI_USAGE;
  }
  if (v.render && (v.list || v.index || v.force || v.jobs != 1)) {
    fprintf(stderr, "taxisim sweep: --render renders one case; it does not go with --list, --index, --force or -j\n");
    return CLI_USAGE;
  }
  if (v.metric && !(v.render && strcmp(v.render, "worst") == 0)) {
    fprintf(stderr, "taxisim sweep: --metric goes with --render worst\n");
    return CLI_USAGE;
  }
  if (v.list && (v.index || v.force)) {
    fprintf(stderr, "taxisim sweep: --list runs nothing; it does not go with %s\n", v.index ? "--index" : "--force");
    return CLI_USAGE;
  }
  if (cli_check_folder("sweep", "--assets", v.assets) != 0)
    return CLI_USAGE;
  tsp_sweep *s = ts_malloc(sizeof *s);
  if (!s) {
    fprintf(stderr, "taxisim: out of memory\n");
    return CLI_RUNTIME;
  }
  cli_install_signals();
  tsp_sweep_options o = { .out_dir = v.out, .assets = v.assets, .jobs = (int)v.jobs, .force = v.force,
                          .csv = v.csv, .interrupted = interrupted };
  char err[1400];
  int rc = CLI_OK;
  long first = 0, last = 0;
  if (tsp_sweep_open(s, ops[0], &o, err, sizeof err) != 0) {
    fprintf(stderr, "taxisim sweep: %s\n", err);
    rc = CLI_USAGE;
    goto done;
  }
  if (v.list) {
    list_cases(&s->plan);
    goto done;
  }
  if (v.render) {
    rc = render_case(s, &v);
    goto done;
  }
  first = 0;
  last = s->plan.ncases - 1;
  if (v.index) {
    if ((first = last = pick_index("--index", v.index, s->plan.ncases)) < 0) {
      rc = CLI_USAGE;
      goto done;
    }
  }
  const int prc = tsp_sweep_prepare(s, &o, err, sizeof err);
  if (prc != 0) {
    fprintf(stderr, "taxisim sweep: %s\n", err);
    rc = prc == -2 ? CLI_USAGE : CLI_RUNTIME;
    goto done;
  }
  tsp_sweep_counts c = { 0 };
  const int r = tsp_sweep_run(s, first, last, &o, &c, err, sizeof err);
  if (r == -2) {
    fprintf(stderr, "taxisim sweep: interrupted; %ld cases done, the rest run on the next call\n", c.ran + c.failed);
    rc = 128 + cli_interrupted();
  } else if (r != 0) {
    fprintf(stderr, "taxisim sweep: %s\n", err);
    rc = CLI_RUNTIME;
  } else if (!v.quiet) {
    fprintf(stderr, "taxisim sweep: %s: %ld case%s: %ld ran, %ld failed (an error in their row), %ld already done\n",
            s->dir, last - first + 1, last > first ? "s" : "", c.ran, c.failed, c.skipped);
  }
done:
  tsp_sweep_close(s);
  ts_free(s);
  return rc;
}

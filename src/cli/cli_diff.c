/* taxisim diff: the options; the comparison and its report are the tsd layer's (tsd_set). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <unistd.h>

#include "cli.h"
#include "cli_progress.h"
#include "ts_alloc.h"
#include "tsd_set.h"

typedef struct diff_values {
  const char *diff_out;
  double threshold, max_pixels, max_ratio, threads;
  int ignore_aa, json, quiet;
} diff_values;

#define V(m) offsetof(diff_values, m)
static const cli_option options[] = {
  { "--threshold", 0, CLI_NUMBER, "T", V(threshold), 0, 1, NULL, "the threshold", "0-1, the colour distance that counts as different (default 0.1)" },
  { "--ignore-aa", 0, CLI_FLAG, NULL, V(ignore_aa), 0, 0, NULL, NULL, "differences on anti-aliased edges do not count (shown yellow)" },
  { "--max-diff-pixels", 0, CLI_WHOLE, "N", V(max_pixels), 0, 1e15, NULL, "the pixel count", "a pair passes with at most N differing pixels (default 0)" },
  { "--max-diff-ratio", 0, CLI_NUMBER, "R", V(max_ratio), 0, 1, NULL, "the ratio", "a pair passes with at most this fraction of its pixels differing" },
  { "--diff-out", 0, CLI_PATH, "PATH", V(diff_out), 0, 0, NULL, NULL, "diff image: a file for two images, a folder for folders and videos\n(one image per differing pair); the reference in grey, differences\nred, anti-aliasing yellow, the bounding box outlined" },
  { "--json", 0, CLI_FLAG, NULL, V(json), 0, 0, NULL, NULL, "the report as JSON on standard output" },
  { "--threads", 0, CLI_WHOLE, "N", V(threads), 1, 64, NULL, "the thread count", "worker threads for folders (default: the number of CPUs)" },
  { "--quiet", 'q', CLI_FLAG, NULL, V(quiet), 0, 0, NULL, NULL, "only the summary line" },
};
#undef V

const cli_command cli_diff_command = {
  "diff", "A B", 2, 2,
  "Compares decoded pixels (never file bytes) of two PNG files, two folders of PNG frames\n"
  "(paired by file name; missing and extra frames are reported) or two videos (decoded\n"
  "frame by frame by ffmpeg). A pixel differs when its perceptual colour distance (YIQ, as\n"
  "in pixelmatch) exceeds the threshold.",
  options, (int)(sizeof options / sizeof options[0]),
  "Reported per pair: differing pixels (count and %), the largest distance, PSNR, and the\n"
  "bounding box of the difference. Exit status: 0 within tolerance, 1 different (or frames\n"
  "missing or extra), 2 errors (unreadable file, not a PNG, different sizes, empty folder, a\n"
  "video cut short, an output that cannot be written)."
};

static void show_progress(void *user, long done, long total)
{
  (void)user;
  char line[96];
  if (total > 0)
    snprintf(line, sizeof line, "diff: %ld/%ld pairs", done, total);
  else
    snprintf(line, sizeof line, "diff: %ld frames", done);
  cli_progress_line(line, 0);
}

int cli_diff(int argc, char **argv)
{
  diff_values v = { .threshold = NAN, .max_pixels = NAN, .max_ratio = NAN, .threads = NAN };
  const char *ab[2];
  int n = 0;
  const int pr = cli_parse(&cli_diff_command, argc, argv, &v, ab, &n);
  if (pr != 0)
    return pr > 0 ? CLI_OK : CLI_USAGE;
  /* a diff image (or folder of them) written over A or B would replace what is compared */
  const cli_input in[] = { { ab[0], "A" }, { ab[1], "B" } };
  char label[4200];
  snprintf(label, sizeof label, "--diff-out %s", v.diff_out ? v.diff_out : "");
  if (cli_check_output("diff", label, v.diff_out, in, 2) != 0)
    return CLI_USAGE;
  tsd_set_options o = tsd_set_defaults();
  if (!isnan(v.threshold))
    o.cmp.threshold = v.threshold;
  o.cmp.ignore_aa = v.ignore_aa;
  /* with only a ratio given, the pixel count is not limited */
  o.max_pixels = !isnan(v.max_pixels) ? (long)v.max_pixels : !isnan(v.max_ratio) ? -1 : 0;
  if (!isnan(v.max_ratio))
    o.max_ratio = v.max_ratio;
  o.diff_out = v.diff_out;
  o.threads = isnan(v.threads) ? 0 : (int)v.threads;
  o.progress = !v.quiet && !v.json && isatty(STDERR_FILENO) ? show_progress : NULL;
  tsd_report rep;
  const int status = tsd_set_compare(ab[0], ab[1], &o, &rep);
  if (o.progress)
    fprintf(stderr, "\r\033[K");
  if (v.json) {
    char *txt = tsd_report_json(&rep, status);
    if (txt)
      printf("%s\n", txt);
    ts_free(txt);
    if (rep.failure[0])
      fprintf(stderr, "taxisim diff: %s\n", rep.failure);
  } else {
    tsd_report_print(&rep, &o, v.quiet, stdout, stderr);
  }
  tsd_report_free(&rep);
  return status;
}

#include "cli_progress.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/ioctl.h>
#include <unistd.h>

int cli_terminal_width(void)
{
  struct winsize w;
  if (ioctl(STDERR_FILENO, TIOCGWINSZ, &w) == 0 && w.ws_col > 0)
    return w.ws_col;
  const char *c = getenv("COLUMNS");
  const int n = c ? atoi(c) : 0;
  return n > 0 ? n : 80;
}

void cli_progress_line(const char *text, int final)
{
  const int width = cli_terminal_width();
  /* one column spare: a line that fills the last column wraps on some terminals */
  const int room = width > 1 ? width - 1 : 1;
  int cols = 0;
  size_t n = 0;
  for (; text[n]; n++) {
    if (((unsigned char)text[n] & 0xc0) == 0x80)
      continue; /* a continuation byte: same column */
    if (cols == room)
      break;
    cols++;
  }
  fprintf(stderr, "\r%.*s\033[K%s", (int)n, text, final ? "\n" : "");
  fflush(stderr);
}

void cli_progress_eta(char *buf, size_t cap, long done, long total, double elapsed_s)
{
  buf[0] = '\0';
  if (done <= 0 || elapsed_s < 1.0 || total <= done)
    return;
  const double left = (double)(total - done) * elapsed_s / (double)done;
  snprintf(buf, cap, "  %.0f s left", left < 1 ? 1 : left);
}

void cli_progress_run(char *buf, size_t cap, const char *name, const tsp_progress *p)
{
  long slowest = p->nsinks ? p->done[0] : p->rendered;
  char outs[160] = "";
  for (int i = 0; i < p->nsinks; i++) {
    if (p->done[i] < slowest)
      slowest = p->done[i];
    const size_t n = strlen(outs);
    snprintf(outs + n, sizeof outs - n, ", %ld %s", p->done[i], p->sink_name[i]);
  }
  char rate[48] = "", eta[48];
  if (p->elapsed_s > 0 && slowest > 0)
    snprintf(rate, sizeof rate, "  %.1f frames/s", (double)slowest / p->elapsed_s);
  cli_progress_eta(eta, sizeof eta, slowest, p->total, p->elapsed_s);
  snprintf(buf, cap, "%s: rendered %ld/%ld%s%s%s", name, p->rendered, p->total, outs, rate, p->final ? "" : eta);
}

void cli_progress_cases(char *buf, size_t cap, const tsp_case_progress *c, const char *const *names, int n)
{
  int ended = 0, failed = 0;
  double worst = 0;
  char eta[48] = "", running[512] = "";
  for (int i = 0; i < n; i++) {
    ended += c[i].state == TSP_CASE_DONE || c[i].state == TSP_CASE_FAILED;
    failed += c[i].state == TSP_CASE_FAILED;
    if (c[i].state != TSP_CASE_RUNNING)
      continue;
    const size_t len = strlen(running);
    if (c[i].total > 0)
      snprintf(running + len, sizeof running - len, "%s%s %ld%%", len ? ", " : "; ", names[i],
               100 * c[i].done / c[i].total);
    else
      snprintf(running + len, sizeof running - len, "%s%s starting", len ? ", " : "; ", names[i]);
    char e[48];
    cli_progress_eta(e, sizeof e, c[i].done, c[i].total, c[i].elapsed_s);
    const double left = e[0] ? atof(e) : 0;
    if (e[0] && left >= worst) {
      worst = left;
      snprintf(eta, sizeof eta, "%s", e);
    }
  }
  char fail[32] = "";
  if (failed)
    snprintf(fail, sizeof fail, ", %d failed", failed);
  /* the slowest running case sets the estimate; cases still waiting are not counted in it */
  snprintf(buf, cap, "%d/%d done%s%s%s", ended, n, fail, running, ended < n ? eta : "");
}

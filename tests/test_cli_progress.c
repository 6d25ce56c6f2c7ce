#include "tt.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "cli_progress.h"

static void no_estimate_before_one_is_known(void **st)
{
  (void)st;
  char eta[48];
  cli_progress_eta(eta, sizeof eta, 0, 100, 5.0); /* no frame yet */
  assert_string_equal(eta, "");
  cli_progress_eta(eta, sizeof eta, 10, 100, 0.5); /* under a second seen */
  assert_string_equal(eta, "");
  cli_progress_eta(eta, sizeof eta, 100, 100, 9.0); /* finished */
  assert_string_equal(eta, "");
  cli_progress_eta(eta, sizeof eta, 25, 100, 2.0); /* 25 frames in 2 s: 75 more take 6 s */
  assert_string_equal(eta, "  6 s left");
  cli_progress_eta(eta, sizeof eta, 999, 1000, 10.0); /* never "0 s left" */
  assert_string_equal(eta, "  1 s left");
}

static void run_line_says_frames_and_rate(void **st)
{
  (void)st;
  tsp_progress p = { .rendered = 30, .total = 121, .nsinks = 2, .done = { 20, 10 }, .sink_name = { "frames", "video" },
                     .elapsed_s = 2.0 };
  char line[256];
  cli_progress_run(line, sizeof line, "lane", &p);
  /* the slowest output (video, 10 frames in 2 s) sets the rate and the estimate: 111 frames, 22 s */
  assert_string_equal(line, "lane: rendered 30/121, 20 frames, 10 video  5.0 frames/s  22 s left");
  p = (tsp_progress){ .rendered = 0, .total = 121, .elapsed_s = 0.1 };
  cli_progress_run(line, sizeof line, "lane", &p);
  assert_string_equal(line, "lane: rendered 0/121");
}

static void cases_line_names_the_running_ones(void **st)
{
  (void)st;
  const tsp_case_progress c[4] = { { TSP_CASE_DONE, 10, 10, 3.0 }, { TSP_CASE_RUNNING, 10, 40, 2.0 },
                                   { TSP_CASE_RUNNING, 0, 0, 0.0 }, { TSP_CASE_WAITING, 0, 0, 0.0 } };
  const char *const names[4] = { "a", "b", "c", "d" };
  char line[256];
  cli_progress_cases(line, sizeof line, c, names, 4);
  /* b: 10 of 40 in 2 s, 30 more in 6 s */
  assert_string_equal(line, "1/4 done; b 25%, c starting  6 s left");
  const tsp_case_progress end[2] = { { TSP_CASE_DONE, 5, 5, 1.0 }, { TSP_CASE_FAILED, 2, 5, 1.0 } };
  cli_progress_cases(line, sizeof line, end, names, 2);
  assert_string_equal(line, "2/2 done, 1 failed");
}

/* the line is cut to the terminal's width less one column, between characters, never wrapped */
static void line_fits_the_terminal(void **st)
{
  (void)st;
  char path[] = "/tmp/taxisim-progress-XXXXXX";
  const int fd = mkstemp(path);
  assert_true(fd >= 0);
  fflush(stderr);
  const int saved = dup(STDERR_FILENO);
  assert_int_equal(dup2(fd, STDERR_FILENO), STDERR_FILENO);
  setenv("COLUMNS", "12", 1); /* stderr is a file here, not a terminal */
  cli_progress_line("0123456789abcdef", 0);
  cli_progress_line("\xce\xb4\xce\xb4\xce\xb4\xce\xb4\xce\xb4\xce\xb4\xce\xb4\xce\xb4\xce\xb4\xce\xb4\xce\xb4\xce\xb4", 1);
  fflush(stderr);
  dup2(saved, STDERR_FILENO);
  close(saved);
  unsetenv("COLUMNS");
  char got[128] = "";
  FILE *f = fopen(path, "r");
  assert_non_null(f);
  const size_t n = fread(got, 1, sizeof got - 1, f);
  got[n] = '\0';
  fclose(f);
  close(fd);
  unlink(path);
  assert_string_equal(got, "\r0123456789a\033[K\r\xce\xb4\xce\xb4\xce\xb4\xce\xb4\xce\xb4\xce\xb4\xce\xb4\xce\xb4\xce\xb4\xce\xb4\xce\xb4\033[K\n");
}

int main(void)
{
  const struct CMUnitTest tests[] = {
    cmocka_unit_test(no_estimate_before_one_is_known),
    cmocka_unit_test(run_line_says_frames_and_rate),
    cmocka_unit_test(cases_line_names_the_running_ones),
    cmocka_unit_test(line_fits_the_terminal),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}

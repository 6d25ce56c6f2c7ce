/* A sweep's results.csv read back: RFC 4180 quoting, ragged rows refused, columns by name with or
 * without their unit. */
#include "tt.h"

#include <stdio.h>
#include <string.h>

#include "tsp_results.h"

static void fields_as_rfc_4180_quotes_them(void **st)
{
  (void)st;
  /* a quoted field with a comma, doubled quotes and a newline; an empty last field; CRLF rows */
  const char *p = tt_write("q.csv", "case,a_m,error\r\n0,1,\"x, \"\"y\"\"\nz\"\r\n1,2,\r\n2,3,");
  tsp_results t;
  char err[600];
  assert_int_equal(tsp_results_read(&t, p, err, sizeof err), 0);
  assert_int_equal(t.rows, 4);
  assert_int_equal(t.cols, 3);
  assert_string_equal(tsp_results_cell(&t, 1, 2), "x, \"y\"\nz");
  assert_string_equal(tsp_results_cell(&t, 2, 1), "2");
  assert_string_equal(tsp_results_cell(&t, 2, 2), "");
  assert_string_equal(tsp_results_cell(&t, 3, 2), ""); /* the empty field after a final comma */
  tsp_results_free(&t);
}

static void ragged_rows_and_empty_files_are_refused(void **st)
{
  (void)st;
  tsp_results t;
  char err[600];
  assert_int_equal(tsp_results_read(&t, tt_write("r.csv", "case,a,error\n0,1,\n1,2\n"), err, sizeof err), -2);
  assert_non_null(strstr(err, "r.csv:3: 2 fields; the header has 3"));
  tsp_results_free(&t);
  assert_int_equal(tsp_results_read(&t, tt_write("e.csv", ""), err, sizeof err), -2);
  assert_non_null(strstr(err, "no header row"));
  tsp_results_free(&t);
  assert_int_equal(tsp_results_read(&t, "/nonexistent/r.csv", err, sizeof err), -2);
  assert_non_null(strstr(err, "cannot open: No such file or directory"));
  tsp_results_free(&t);
}

static void columns_by_name_with_or_without_unit(void **st)
{
  (void)st;
  const char *p = tt_write("c.csv", "case,aircraft.mass_kg,aircraft.cg_pct_mac,environment.wind_speed,peaks.abs_r,"
                                     "peaks.abs_r_x,error\n0,1,2,3,4,5,\n");
  tsp_results t;
  char err[800];
  assert_int_equal(tsp_results_read(&t, p, err, sizeof err), 0);
  assert_int_equal(tsp_results_column(&t, "aircraft.mass", p, "--x", err, sizeof err), 1);
  assert_int_equal(tsp_results_column(&t, "aircraft.cg", p, "--x", err, sizeof err), 2);
  assert_int_equal(tsp_results_column(&t, "environment.wind_speed", p, "--x", err, sizeof err), 3);
  assert_int_equal(tsp_results_column(&t, "peaks.abs_r", p, "--metric", err, sizeof err), 4); /* exact first */
  assert_int_equal(tsp_results_column(&t, "aircraft", p, "--x", err, sizeof err), -1);
  assert_non_null(strstr(err, "--x aircraft: no such column in "));
  assert_non_null(strstr(err, "its columns: aircraft.mass_kg, aircraft.cg_pct_mac, environment.wind_speed"));
  assert_null(strstr(err, "error")); /* the error column is not offered */
  tsp_results_free(&t);
}

int main(void)
{
  const struct CMUnitTest tests[] = {
    cmocka_unit_test(fields_as_rfc_4180_quotes_them),
    cmocka_unit_test(ragged_rows_and_empty_files_are_refused),
    cmocka_unit_test(columns_by_name_with_or_without_unit),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}

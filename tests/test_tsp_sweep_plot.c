/* Sweep figures: results.csv read back with its quoting, columns found with or without their
 * unit, and the spread at each value computed by hand. */
#include "tt.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "tsp_sweep_plot.h"

static const char csv[] =
  "case,aircraft.mass_kg,aircraft.cg_pct_mac,final.y_m,final.at_rest,error\r\n"
  "0,50000,20,3,1,\r\n"
  "1,50000,20,1,0,\r\n"
  "2,50000,30,2,1,\r\n"
  "3,60000,20,10,1,\r\n"
  "4,60000,30,,1,\"x.ini:3: [a] b = 1, 2: \"\"bad\"\"\"\r\n"
  "5,60000,30,20,1,\r\n";

static void reads_quoted_fields_and_crlf(void **st)
{
  (void)st;
  tsp_table t;
  char err[256];
  assert_int_equal(tsp_table_load(tt_write("r.csv", csv), &t, err, sizeof err), 0);
  assert_int_equal(t.ncols, 6);
  assert_int_equal(t.nrows, 6);
  assert_string_equal(t.head[5], "error");
  assert_string_equal(t.cell[4 * 6 + 5], "x.ini:3: [a] b = 1, 2: \"bad\"");
  assert_string_equal(t.cell[4 * 6 + 3], "");
  assert_string_equal(t.cell[5 * 6 + 3], "20");
  assert_int_equal(tsp_table_column(&t, "aircraft.mass"), 1);
  assert_int_equal(tsp_table_column(&t, "aircraft.cg_pct_mac"), 2);
  assert_int_equal(tsp_table_column(&t, "final.y_m"), 3);
  assert_int_equal(tsp_table_column(&t, "final.y"), 3);
  assert_int_equal(tsp_table_column(&t, "aircraft"), -1);
  tsp_table_free(&t);
  assert_int_equal(tsp_table_load(tt_write("bad.csv", "a,b\n1\n"), &t, err, sizeof err), -1);
  assert_non_null(strstr(err, "not a sweep's results.csv"));
}

static void spread_at_each_value(void **st)
{
  (void)st;
  tsp_table t;
  char err[256];
  assert_int_equal(tsp_table_load(tt_write("r.csv", csv), &t, err, sizeof err), 0);
  double x[8], lo[8], mid[8], hi[8];
  int flag = -1;
  long most = 0;
  /* mass 50000: y = 3, 1, 2 -> min 1, median 2, max 3; 60000: 10, 20 (case 4 failed) -> 10, 15, 20 */
  assert_int_equal(tsp_sweep_spread(&t, 1, 3, x, lo, mid, hi, NULL, NULL, 8, &flag, &most), 2);
  assert_false(flag);
  assert_near(x[0], 50000, 0); assert_near(lo[0], 1, 0); assert_near(mid[0], 2, 0); assert_near(hi[0], 3, 0);
  assert_near(x[1], 60000, 0); assert_near(lo[1], 10, 0); assert_near(mid[1], 15, 0); assert_near(hi[1], 20, 0);
  /* a flag: its mean; at 50000 two of three are 1 */
  assert_int_equal(tsp_sweep_spread(&t, 1, 4, x, lo, mid, hi, NULL, NULL, 8, &flag, &most), 2);
  assert_true(flag);
  assert_near(mid[0], 2.0 / 3.0, 1e-15);
  assert_near(mid[1], 1.0, 0);   /* case 4 failed: left out */
  assert_int_equal(most, 3);
  tsp_table_free(&t);
}

/* percentiles of 1 .. 21 at one value: h = 20 p, so the 5th is 2 and the 95th 20; of 1 .. 10
 * (h = 9 p): 1.45 and 9.55 */
static void percentiles_between_order_statistics(void **st)
{
  (void)st;
  char text[2048] = "case,a.b_m,m,error\n";
  for (int i = 1; i <= 21; i++)
    snprintf(text + strlen(text), sizeof text - strlen(text), "%d,1,%d,\n", i, 22 - i);
  for (int i = 1; i <= 10; i++)
    snprintf(text + strlen(text), sizeof text - strlen(text), "%d,2,%d,\n", 21 + i, i);
  tsp_table t;
  char err[256];
  assert_int_equal(tsp_table_load(tt_write("p.csv", text), &t, err, sizeof err), 0);
  double x[4], lo[4], mid[4], hi[4], p05[4], p95[4];
  int flag = -1;
  long most = 0;
  assert_int_equal(tsp_sweep_spread(&t, 1, 2, x, lo, mid, hi, p05, p95, 4, &flag, &most), 2);
  assert_int_equal(most, 21);
  assert_near(p05[0], 2.0, 1e-12);
  assert_near(p95[0], 20.0, 1e-12);
  assert_near(mid[0], 11.0, 0);
  assert_near(p05[1], 1.45, 1e-12);
  assert_near(p95[1], 9.55, 1e-12);
  assert_near(mid[1], 5.5, 0);
  tsp_table_free(&t);
}

int main(void)
{
  const struct CMUnitTest tests[] = { cmocka_unit_test(reads_quoted_fields_and_crlf),
                                      cmocka_unit_test(spread_at_each_value),
                                      cmocka_unit_test(percentiles_between_order_statistics) };
  return cmocka_run_group_tests(tests, NULL, NULL);
}

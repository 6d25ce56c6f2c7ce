#include "tt.h"

#include <stdio.h>
#include <string.h>

#include "tso_csv.h"

static void header_is_exact(void **st)
{
  (void)st;
  char buf[1024] = "";
  FILE *f = fmemopen(buf, sizeof buf, "w");
  tso_csv_header(f);
  fclose(f);
  assert_string_equal(buf,
                      "t_s,x_m,y_m,psi_deg,vx_mps,vy_mps,r_degps,delta_deg,alpha_n_deg,alpha_l_deg,alpha_r_deg,"
                      "fx_n_N,fx_l_N,fx_r_N,fy_n_N,fy_l_N,fy_r_N,fz_n_N,fz_l_N,fz_r_N,drag_N,lift_N,thrust_l_N,thrust_r_N\n");
}

static void row_converts_to_degrees_and_never_prints_minus_zero(void **st)
{
  (void)st;
  ts_sample s = { 0 };
  s.s.t = 1.5;
  s.s.psi = TS_PI / 2;
  s.s.r = -TS_PI / 180;
  s.s.vy = -0.0;
  s.delta = 10 * TT_DEG;
  s.fz[0] = 90400;
  char buf[2048] = "";
  FILE *f = fmemopen(buf, sizeof buf, "w");
  tso_csv_row(f, &s);
  fclose(f);
  assert_string_equal(buf, "1.5,0,0,90,0,0,-1,10,0,0,0,0,0,0,0,0,0,90400,0,0,0,0,0,0\n");
  int commas = 0;
  for (char *p = buf; *p; p++)
    commas += *p == ',';
  assert_int_equal(commas, 23);
}

int main(void)
{
  const struct CMUnitTest tests[] = {
    cmocka_unit_test(header_is_exact),
    cmocka_unit_test(row_converts_to_degrees_and_never_prints_minus_zero),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}

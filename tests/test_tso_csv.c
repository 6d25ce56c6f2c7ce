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
                      "fx_n_N,fx_l_N,fx_r_N,fy_n_N,fy_l_N,fy_r_N,fz_n_N,fz_l_N,fz_r_N,drag_N,lift_N,thrust_l_N,thrust_r_N,"
                      "brake_l_N,brake_r_N,brake_cmd_l_N,brake_cmd_r_N,slip_l_ratio,slip_r_ratio,use_n_ratio,use_l_ratio,"
                      "use_r_ratio,flim_n_N,flim_l_N,flim_r_N,thrust_rev_N,drag_rwy_N,decel_mps2,autobrake_on,"
                      "rudder_deg,beta_deg,airspeed_mps,delta_cmd_deg,ydev_m,wind_head_mps,wind_cross_mps,aero_y_N,"
                      "aero_n_Nm,h_m,theta_deg,gamma_deg,margin_n_m,margin_l_m,margin_r_m,clear_wl_m,clear_wr_m,"
                      "clear_nose_m,clear_tail_m,xtrack_nose_m,xtrack_main_m\n");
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
  s.brake[2] = 81000;
  s.slip[1] = 0.13;
  s.use[0] = -0.0;
  s.thrust_reverse = 48945;
  s.decel = 3.0;
  s.autobrake = 1;
  char buf[2048] = "";
  FILE *f = fmemopen(buf, sizeof buf, "w");
  tso_csv_row(f, &s);
  fclose(f);
  assert_string_equal(buf, "1.5,0,0,90,0,0,-1,10,0,0,0,0,0,0,0,0,0,90400,0,0,0,0,0,0,"
                           "0,81000,0,0,0.13,0,0,0,0,0,0,0,48945,0,3,1,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0\n");
  int commas = 0;
  for (char *p = buf; *p; p++)
    commas += *p == ',';
  assert_int_equal(commas, 60);
}

int main(void)
{
  const struct CMUnitTest tests[] = {
    cmocka_unit_test(header_is_exact),
    cmocka_unit_test(row_converts_to_degrees_and_never_prints_minus_zero),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}

/* tso_csv.h: trajectory samples as CSV, one row per sample, a unit in every column name.
 * Angles in degrees and rates in deg/s at this edge; forces per gear in wheel axes.
 * The first 24 columns are the paper model's; the brake, friction and runway columns follow
 * (docs/model.md, "Outputs"); dimensionless ones end in _ratio, flags in _on. */
#ifndef TSO_CSV_H
#define TSO_CSV_H

#include <stdio.h>

#include "ts_model.h"

#define TSO_CSV_HEADER_PAPER \
  "t_s,x_m,y_m,psi_deg,vx_mps,vy_mps,r_degps,delta_deg,alpha_n_deg,alpha_l_deg,alpha_r_deg," \
  "fx_n_N,fx_l_N,fx_r_N,fy_n_N,fy_l_N,fy_r_N,fz_n_N,fz_l_N,fz_r_N,drag_N,lift_N,thrust_l_N,thrust_r_N"
#define TSO_CSV_HEADER_BRAKES \
  "brake_l_N,brake_r_N,brake_cmd_l_N,brake_cmd_r_N,slip_l_ratio,slip_r_ratio,use_n_ratio,use_l_ratio,use_r_ratio," \
  "flim_n_N,flim_l_N,flim_r_N,thrust_rev_N,drag_rwy_N,decel_mps2,autobrake_on"
#define TSO_CSV_HEADER TSO_CSV_HEADER_PAPER "," TSO_CSV_HEADER_BRAKES

/* Return the fprintf result: negative on a write error. */
int tso_csv_header(FILE *f);
int tso_csv_row(FILE *f, const ts_sample *smp);

#endif

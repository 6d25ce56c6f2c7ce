/* tso_csv.h: trajectory samples as CSV, one row per sample, a unit in every column name.
 * Angles in degrees and rates in deg/s at this edge; forces per gear in wheel axes. */
#ifndef TSO_CSV_H
#define TSO_CSV_H

#include <stdio.h>

#include "ts_model.h"

#define TSO_CSV_HEADER \
  "t_s,x_m,y_m,psi_deg,vx_mps,vy_mps,r_degps,delta_deg,alpha_n_deg,alpha_l_deg,alpha_r_deg," \
  "fx_n_N,fx_l_N,fx_r_N,fy_n_N,fy_l_N,fy_r_N,fz_n_N,fz_l_N,fz_r_N,drag_N,lift_N,thrust_l_N,thrust_r_N"

/* Return the fprintf result: negative on a write error. */
int tso_csv_header(FILE *f);
int tso_csv_row(FILE *f, const ts_sample *smp);

#endif

/* ts_loads.h: normal loads with longitudinal and lateral load transfer (physics-notes-2 7.2, 7.3;
 * docs/model.md, L1-L3). Rigid airframe, no pitch or roll acceleration: the loads balance the
 * pitch and roll moments about the CG of every force that acts away from the CG's height. */
#ifndef TS_LOADS_H
#define TS_LOADS_H

#include "ts_model.h"

/* Loads [N] on nose, left and right gear for weight minus lift, engine thrust `thrust` [N] (+
 * forward, reverse included) on a line thrust_height above the ground, and the ground forces gx,
 * gy [N] (body axes, summed over the tyres and the contaminant drag) acting at ground level:
 *
 *   FzN = [(W - L) lxM - h_cg gx - (h_cg - h_T) T] / l,   FzL + FzR = W - L - FzN,
 *   FzL - FzR = h_cg gy / lyM.
 *
 * No load goes negative (a lifted wheel passes its share to the others; the sum stays W - L).
 * With gx = gy = T = 0 these are the static loads of ts_gear_loads. */
void ts_loads_transfer(const ts_model *m, double lift, double thrust, double gx, double gy, double fz[TS_GEAR_COUNT]);

#endif

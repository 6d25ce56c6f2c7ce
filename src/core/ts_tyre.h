/* ts_tyre.h: tyre forces of one gear (all its tyres together), in wheel axes.
 * Slip angle alpha [rad] is positive when the wheel's velocity points left of its heading, so a
 * positive alpha gives a force to the wheel's right (Fy = +C alpha): a restoring, understeering
 * sign (docs/model.md, correction of the paper's eq. 4). */
#ifndef TS_TYRE_H
#define TS_TYRE_H

#include "ts_model.h"

/* Cornering stiffness dFy/dalpha at alpha = 0 [N/rad] of one tyre carrying fz_tyre [N]. */
double ts_tyre_stiffness(const ts_tyre_fit *fit, double fz_tyre);

/* Lateral force [N] of a gear with n tyres carrying fz_gear [N] in total, at slip alpha [rad]. */
double ts_tyre_lateral(ts_tyre_law law, const ts_tyre_fit *fit, int n, double fz_gear, double alpha);

/* Rolling resistance [N] along the wheel heading for rolling speed u [m/s]: -muR Fz sign(u),
 * faded linearly to zero inside |u| < eps so that a stopping aircraft does not chatter. */
double ts_tyre_rolling(double mu_r, double fz_gear, double u, double eps);

#endif

/* ts_turning.h: no-slip turning geometry (physics-notes-2 section 8.2): for a nose-wheel angle delta
 * the turn centre lies on the main-gear axle line at Rc = l / tan(delta) from the centre line, and
 * every point turns on its distance from that centre. Points are given relative to the main-gear
 * axle (x forward, y right), as in notes-2 section 8.1. These are the swept-path (AviPLAN-style)
 * kinematics that the dynamics, with tyre slip, can be compared against (docs/validation.md). */
#ifndef TS_TURNING_H
#define TS_TURNING_H

typedef struct ts_turn_geometry {
  double wheelbase;          /* [m] l, nose gear to main-gear axle */
  double main_outer;         /* [m] outer main-gear tyre edge from the centre line (4.475 on the A319) */
  double nose_outer;         /* [m] outer nose-tyre edge from the centre line (0.5) */
  double wingtip_x, wingtip_y; /* [m] wing tip: aft (negative x) and half-span */
  double nose_x;             /* [m] nose tip ahead of the main axle */
  double tail_x, tail_y;     /* [m] horizontal-tail tip (x negative) and its half-span */
} ts_turn_geometry;

typedef struct ts_turn_radii {
  double rc;                 /* [m] turn centre from the centre line, on the axle line */
  double inner_main;         /* R1 = Rc - main_outer (inner tyre edge; negative: centre between the gears) */
  double outer_main;         /* R2 = Rc + main_outer */
  double nose_gear;          /* R3 = l / sin(delta) */
  double wingtip;            /* R4 = sqrt(x^2 + (Rc + y)^2), the outer wing tip */
  double nose;               /* R5 = sqrt(x^2 + Rc^2) */
  double tail;               /* R6, the outer horizontal-tail tip */
  double w180;               /* minimum pavement width for a 180 deg turn, R2 + R3 + nose_outer */
} ts_turn_radii;

/* Radii at nose-wheel angle delta [rad], 0 < delta < pi/2. */
ts_turn_radii ts_turning_radii(const ts_turn_geometry *g, double delta);

/* Radius [m] of the circle through three points (x, y pairs); 0 when they are collinear. */
double ts_circle_radius(const double p[6]);

#endif

/* The aircraft scene against the model's geometry: gear positions in world space, the slip arc
 * equal to the sample's alpha, vectors to their stated scales, silhouette to scale. */
#include "tt.h"

#include <math.h>
#include <stdlib.h>

#include "tsv_aircraft.h"

static ts_model m;
static ts_sample s;

static void known_state(void)
{
  tt_a319(&m, 62400, 21);
  s = (ts_sample){ 0 };
  s.s = (ts_state){ 3.0, 100.0, 20.0, 30 * TT_DEG, 10.0, -0.3, 0.15 };
  s.delta = 10 * TT_DEG;
  s.alpha[TS_GEAR_NOSE] = 3.7 * TT_DEG;
  s.alpha[TS_GEAR_LEFT] = 2.4 * TT_DEG;
  s.alpha[TS_GEAR_RIGHT] = 2.6 * TT_DEG;
  s.fy[TS_GEAR_NOSE] = 20e3;
  s.fy[TS_GEAR_LEFT] = -50e3;
  s.fy[TS_GEAR_RIGHT] = 60e3;
  /* the contact-point velocities the core puts in every sample: v_cg + r x p */
  for (int g = 0; g < 3; g++) {
    const double px = g == 0 ? m.lxn : -m.lxm, py = g == 0 ? 0 : g == 1 ? -m.lym : m.lym;
    s.gear_u[g] = s.s.vx - s.s.r * py;
    s.gear_v[g] = s.s.vy + s.s.r * px;
  }
}

static void gears_sit_at_their_body_positions(void **st)
{
  (void)st;
  known_state();
  const tsv_vector_scales vs = { 0.5, 10e3 };
  const double c = cos(s.s.psi), sn = sin(s.s.psi);
  const double body[3][2] = { { m.lxn, 0 }, { -m.lxm, -m.lym }, { -m.lxm, m.lym } };
  for (int g = 0; g < 3; g++) {
    tsv_gear_geom q;
    tsv_gear_geometry(&m, &s, (ts_gear_id)g, &vs, &q);
    assert_near(q.north, 100.0 + body[g][0] * c - body[g][1] * sn, 1e-12);
    assert_near(q.east, 20.0 + body[g][0] * sn + body[g][1] * c, 1e-12);
  }
  /* nose gear ahead of the CG by lxN along the heading; mains lyM either side */
  tsv_gear_geom n, l, r;
  tsv_gear_geometry(&m, &s, TS_GEAR_NOSE, &vs, &n);
  tsv_gear_geometry(&m, &s, TS_GEAR_LEFT, &vs, &l);
  tsv_gear_geometry(&m, &s, TS_GEAR_RIGHT, &vs, &r);
  assert_near(hypot(l.north - r.north, l.east - r.east), 7.59, 1e-12);
  assert_near(hypot(n.north - 0.5 * (l.north + r.north), n.east - 0.5 * (l.east + r.east)), 11.04, 1e-12);
}

static void vectors_follow_the_sample(void **st)
{
  (void)st;
  known_state();
  const tsv_vector_scales vs = { 0.5, 10e3 };
  for (int g = 0; g < 3; g++) {
    tsv_gear_geom q;
    tsv_gear_geometry(&m, &s, (ts_gear_id)g, &vs, &q);
    /* the slip arc spans exactly the sample's alpha, ending on the wheel heading */
    assert_near(q.arc_to - q.arc_from, s.alpha[g], 1e-12);
    assert_near(q.arc_to, s.s.psi + (g == 0 ? s.delta : 0.0), 1e-12);
    /* the velocity arrow: contact-point speed times the travel time */
    const double px = g == 0 ? m.lxn : -m.lxm, py = g == 0 ? 0 : g == 1 ? -m.lym : m.lym;
    const double u = s.s.vx - s.s.r * py, v = s.s.vy + s.s.r * px;
    assert_near(q.speed, hypot(u, v), 1e-12);
    assert_near(q.vel_len, 0.5 * hypot(u, v), 1e-12);
    assert_near(q.vel_bearing, s.s.psi + atan2(v, u), 1e-12);
    /* the force arrow: |Fy| / (N per m), perpendicular to the wheel, to its right for Fy > 0 */
    assert_near(q.force_len, fabs(s.fy[g]) / 10e3, 1e-12);
    assert_near(q.force_bearing - q.arc_to, s.fy[g] > 0 ? TS_PI / 2 : -TS_PI / 2, 1e-12);
  }
}

static void silhouette_is_to_scale(void **st)
{
  (void)st;
  ts_outline o;
  tt_outline(&o);
  double length, span;
  ts_outline_extent(&o, &length, &span);
  assert_near(length, 33.84, 1e-9);   /* paper Table I */
  assert_near(span, 34.10, 1e-9);
  /* drawn: the extent of the silhouette's vertices in body axes equals the same numbers */
  known_state();
  s.s.psi = 0.0;
  tsv_layer l = { 0 };
  l.unit_per_px = 0.05;
  tsv_aircraft_draw(&l, &m, &o, &s);
  double n0 = 1e9, n1 = -1e9, e0 = 1e9, e1 = -1e9;
  for (size_t i = 0; i < l.n; i++)
    if (l.v[i].hw >= TSV_FILL) {   /* the fills, not the 1 px outline strokes */
      n0 = fmin(n0, l.v[i].y); n1 = fmax(n1, l.v[i].y);
      e0 = fmin(e0, l.v[i].x); e1 = fmax(e1, l.v[i].x);
    }
  assert_near(n1 - n0, 33.84, 1e-4);
  assert_near(e1 - e0, 34.10, 1e-4);
  /* the main gear is drawn where the model puts it: 2.52 m aft of the LEMAC */
  assert_near(o.lemac_from_nose + m.ac.mlg_aft_lemac - (o.lemac_from_nose + m.cg * m.ac.mac), m.lxm, 1e-12);
  free(l.v);
}

static void trail_ends_at_the_aircraft(void **st)
{
  (void)st;
  tt_a319(&m, 62400, 21);
  ts_trajectory tr = { 0 };
  for (int i = 0; i <= 100; i++) {
    ts_sample p = { 0 };
    p.s.t = i * 0.1;
    p.s.x = i * 1.0;
    ts_trajectory_push(&tr, &p);
  }
  ts_sample now;
  ts_trajectory_at(&tr, 5.05, &now);
  tsv_layer l = { 0 };
  l.unit_per_px = 0.1;
  tsv_trail_draw(&l, &m, &tr, &now);
  double nmax = -1e9;
  for (size_t i = 0; i < l.n; i++)
    if (l.v[i].rgba[0] == 0xff && l.v[i].rgba[1] == 0x9a) /* trail colour */
      nmax = fmax(nmax, l.v[i].y);
  assert_near(nmax, 50.5, 1e-4);
  /* no [airport]: no swept paths */
  for (size_t i = 0; i < l.n; i++)
    assert_false(l.v[i].rgba[0] == 0xf2 && l.v[i].rgba[3] == 0xa0);
  /* on an airport's pavement the wing tips', nose's and tail's paths come too: the wing tips'
   * half a span either side of the CG's straight path, the nose's ahead of it */
  static const char pavement_stand_in = 0; /* the trail only asks whether there is one */
  m.pavement = (const struct ts_pavement *)(const void *)&pavement_stand_in;
  l.n = 0;
  tsv_trail_draw(&l, &m, &tr, &now);
  double emin = 1e9, emax = -1e9, nfar = -1e9;
  for (size_t i = 0; i < l.n; i++)
    if (l.v[i].rgba[0] == 0xf2 && l.v[i].rgba[3] == 0xa0) {
      emin = fmin(emin, l.v[i].x);
      emax = fmax(emax, l.v[i].x);
      nfar = fmax(nfar, l.v[i].y);
    }
  assert_near(emax - emin, m.ac.span, 0.5); /* plus the strokes' width, a pixel or two at 0.1 m/px */
  assert_near(nfar, 50.5 + m.lxn + m.ac.nose_ahead_nlg, 0.3);
  m.pavement = NULL;
  free(l.v);
  ts_trajectory_free(&tr);
}

/* the friction-use colour: green at 0, yellow at 0.5, red at the limit and beyond */
static void friction_use_colours(void **st)
{
  (void)st;
  assert_int_equal(tsv_use_color(0.0), 0x3ddc84ffu);
  assert_int_equal(tsv_use_color(0.5), 0xffd83dffu);
  assert_int_equal(tsv_use_color(1.0), 0xff3b30ffu);
  assert_int_equal(tsv_use_color(1.7), 0xff3b30ffu);
  assert_int_equal(tsv_use_color(-1.0), 0x3ddc84ffu);
}


/* the extent (east, relative to the CG) of the fills drawn in colour c; 0 when there are none */
static int fill_extent(const tsv_layer *l, tsv_rgba c, double cg_east, double *e0, double *e1)
{
  int k = 0;
  *e0 = 1e9;
  *e1 = -1e9;
  for (size_t i = 0; i < l->n; i++) {
    const tsv_vertex *v = &l->v[i];
    const tsv_rgba vc = (tsv_rgba)v->rgba[0] << 24 | (tsv_rgba)v->rgba[1] << 16 | (tsv_rgba)v->rgba[2] << 8 | v->rgba[3];
    if (v->hw >= TSV_FILL && vc == c) {
      *e0 = fmin(*e0, v->x - cg_east);
      *e1 = fmax(*e1, v->x - cg_east);
      k++;
    }
  }
  return k;
}

/* a failed engine is drawn red, on its own side: the A319's nacelles are 2.2 m wide about the
 * engine arm lyE = 5.75 m (the outline file), so heading north the left one spans east -6.85 to
 * -4.65 m of the centre line and the right one +4.65 to +6.85; nothing is red before a failure */
static void failed_engine_is_marked_on_its_side(void **st)
{
  (void)st;
  ts_outline o;
  tt_outline(&o);
  known_state();
  s.s.psi = 0.0;
  double e0, e1;
  for (int side = -1; side <= 1; side++) {
    s.engine_out_left = side < 0;
    s.engine_out_right = side > 0;
    for (int tinted = 0; tinted < 2; tinted++) {
      tsv_layer l = { 0 };
      l.unit_per_px = 0.05;
      if (tinted)
        tsv_aircraft_draw_tinted(&l, &m, &o, &s, 0x3d8bffa0u);
      else
        tsv_aircraft_draw(&l, &m, &o, &s);
      const int k = fill_extent(&l, TSV_COLOR_FAILED, s.s.y, &e0, &e1);
      if (side == 0) {
        assert_int_equal(k, 0);
      } else {
        assert_true(k > 0);
        assert_near(side < 0 ? -e1 : e0, 4.65, 1e-4);
        assert_near(side < 0 ? -e0 : e1, 6.85, 1e-4);
      }
      free(l.v);
    }
  }
  /* the engine test itself: only engine parts, by the side of the centre line they lie on */
  s.engine_out_left = 1;
  s.engine_out_right = 0;
  int engines = 0;
  for (int p = 0; p < o.nparts; p++) {
    const int f = tsv_engine_failed(&s, &o.part[p]);
    if (o.part[p].shade != TS_SHADE_ENGINE)
      assert_int_equal(f, 0);
    else {
      engines++;
      assert_int_equal(f, o.part[p].y[0] < 0);
    }
  }
  assert_int_equal(engines, 2);
}

/* after lift-off the shadow falls on the ground north-east of the aircraft, as far as it is high */
static void airborne_aircraft_casts_its_shadow(void **st)
{
  (void)st;
  ts_outline o;
  tt_outline(&o);
  known_state();
  tsv_layer l = { 0 };
  l.unit_per_px = 0.05;
  tsv_aircraft_draw(&l, &m, &o, &s); /* on the ground: no shadow */
  for (size_t i = 0; i < l.n; i++)
    assert_false(l.v[i].rgba[3] == (TSV_COLOR_SHADOW & 255u) && l.v[i].rgba[0] == 0 && l.v[i].rgba[1] == 0);
  double n0 = 1e9, e0 = 1e9; /* the silhouette's south-west corner, on the ground */
  for (size_t i = 0; i < l.n; i++)
    if (l.v[i].hw >= TSV_FILL) {
      n0 = fmin(n0, l.v[i].y);
      e0 = fmin(e0, l.v[i].x);
    }
  l.n = 0;
  s.height = 12.0;
  tsv_aircraft_draw(&l, &m, &o, &s);
  double sn0 = 1e9, se0 = 1e9;
  int shadow = 0;
  for (size_t i = 0; i < l.n; i++)
    if (l.v[i].rgba[0] == 0 && l.v[i].rgba[1] == 0 && l.v[i].rgba[2] == 0 && l.v[i].rgba[3] == (TSV_COLOR_SHADOW & 255u)) {
      shadow++;
      sn0 = fmin(sn0, l.v[i].y);
      se0 = fmin(se0, l.v[i].x);
    }
  assert_true(shadow > 0);
  /* 12 m up: the shadow's corner 12 / sqrt(2) m north and east of the silhouette's */
  assert_near(sn0 - n0, 12.0 / sqrt(2.0), 1e-4); /* vertices are floats */
  assert_near(se0 - e0, 12.0 / sqrt(2.0), 1e-4);
  free(l.v);
  /* and the gears' arrows, slip arcs and labels are gone: nothing touches the ground */
  tsv_scene sc;
  tsv_scene_init(&sc);
  sc.cam = (tsv_camera){ s.s.x, s.s.y, 0, 0.05, 1280, 720 };
  sc.world.unit_per_px = 0.05;
  const tsv_vector_scales vs = { 0.2, 2e3 };
  s.airborne = 1;
  tsv_gear_vectors_draw(&sc, &sc.world, &m, &s, &vs, 12.0);
  assert_int_equal(sc.world.n, 0);
  assert_int_equal(sc.ntexts, 0);
  s.airborne = 0;
  tsv_gear_vectors_draw(&sc, &sc.world, &m, &s, &vs, 12.0);
  assert_true(sc.world.n > 0 && sc.ntexts > 0);
  tsv_scene_free(&sc);
}

int main(void)
{
  const struct CMUnitTest tests[] = {
    cmocka_unit_test(gears_sit_at_their_body_positions),
    cmocka_unit_test(vectors_follow_the_sample),
    cmocka_unit_test(silhouette_is_to_scale),
    cmocka_unit_test(trail_ends_at_the_aircraft),
    cmocka_unit_test(friction_use_colours),
    cmocka_unit_test(failed_engine_is_marked_on_its_side),
    cmocka_unit_test(airborne_aircraft_casts_its_shadow),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}

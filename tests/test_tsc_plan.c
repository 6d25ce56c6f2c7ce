/* Sweep plans: grids multiply in file order, ranges include their end, draws are a function of
 * (seed, case) alone, and every bad input names the plan's file, line, key and value. */
#include "tt.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "ts_rng.h"
#include "tsc_plan.h"
#include "tsc_scenario.h"

static tsc_plan plan;

static const char *write_plan(const char *text)
{
  static char body[4096];
  snprintf(body, sizeof body, "%s", text);
  return tt_write("plan.ini", body);
}

static int load(const char *text, tsc_error *err)
{
  tsc_plan_free(&plan);
  tt_write("base.ini", "[scenario]\nname = b\nduration = 1\n");
  return tsc_plan_load(write_plan(text), &plan, err);
}

static void grid_multiplies_first_axis_slowest(void **st)
{
  (void)st;
  tsc_error err;
  assert_int_equal(load("[sweep]\nname = g\nbase = base.ini\n"
                        "[vary]\naircraft.mass = 50000, 60000, 70000\naircraft.cg = 20:5:30\n"
                        "environment.runway_condition = dry, wet\n", &err), 0);
  assert_int_equal(plan.ncases, 3 * 3 * 2);
  assert_int_equal(plan.runs, 1);
  assert_string_equal(plan.axes[0].column, "aircraft.mass_kg");
  assert_string_equal(plan.axes[1].column, "aircraft.cg_pct_mac");
  assert_string_equal(plan.axes[2].column, "environment.runway_condition");
  char v[TSC_PLAN_MAX_AXES][TSC_PLAN_VALUE];
  /* case k = 6 i_mass + 2 i_cg + i_rwy */
  assert_int_equal(tsc_plan_case(&plan, 0, v), 0);
  assert_string_equal(v[0], "50000"); assert_string_equal(v[1], "20"); assert_string_equal(v[2], "dry");
  assert_int_equal(tsc_plan_case(&plan, 1, v), 0);
  assert_string_equal(v[0], "50000"); assert_string_equal(v[1], "20"); assert_string_equal(v[2], "wet");
  assert_int_equal(tsc_plan_case(&plan, 6 * 2 + 2 * 1 + 1, v), 0);
  assert_string_equal(v[0], "70000"); assert_string_equal(v[1], "25"); assert_string_equal(v[2], "wet");
  assert_int_equal(tsc_plan_case(&plan, 17, v), 0);
  assert_string_equal(v[1], "30");
  assert_int_equal(tsc_plan_case(&plan, 18, v), -1);
  assert_int_equal(tsc_plan_case(&plan, -1, v), -1);
  /* the metrics by default */
  assert_true(plan.nmetrics > 0);
  assert_string_equal(plan.metrics[0], tsc_plan_default_metrics[0]);
}

/* a range ends at b as written; 0.1 steps give the decimal texts (shortest round trip) */
static void range_includes_its_end(void **st)
{
  (void)st;
  tsc_error err;
  assert_int_equal(load("[sweep]\nname = r\nbase = base.ini\n[vary]\ninitial.vx = 0:0.1:0.3\n", &err), 0);
  assert_int_equal(plan.ncases, 4);
  char v[TSC_PLAN_MAX_AXES][TSC_PLAN_VALUE];
  tsc_plan_case(&plan, 1, v);
  assert_string_equal(v[0], "0.1");
  tsc_plan_case(&plan, 3, v);
  assert_string_equal(v[0], "0.3");
  assert_true(strtod(v[0], NULL) == 0.3);
  /* descending */
  assert_int_equal(load("[sweep]\nname = r\nbase = base.ini\n[vary]\ninitial.vx = 10:-5:0\n", &err), 0);
  assert_int_equal(plan.ncases, 3);
  tsc_plan_case(&plan, 2, v);
  assert_string_equal(v[0], "0");
}

/* draws: the generator's values for (seed, case, stream), per run, the same for the same seed */
static void draws_from_seed_and_case(void **st)
{
  (void)st;
  tsc_error err;
  assert_int_equal(load("[sweep]\nname = mc\nbase = base.ini\nseed = 42\nruns = 100\n"
                        "[vary]\naircraft.mass = 50000, 60000\ninitial.vx = normal(10, 2)\n"
                        "aircraft.cg = uniform(20, 30)\ncontrols.steering = triangular(-2, 0, 5)\n", &err), 0);
  assert_int_equal(plan.ncases, 200);
  char v[TSC_PLAN_MAX_AXES][TSC_PLAN_VALUE], w[TSC_PLAN_MAX_AXES][TSC_PLAN_VALUE];
  for (long k = 0; k < plan.ncases; k++) {
    assert_int_equal(tsc_plan_case(&plan, k, v), 0);
    assert_string_equal(v[0], k < 100 ? "50000" : "60000");   /* runs are innermost */
    assert_true(strtod(v[1], NULL) == ts_rng_normal(42, (uint64_t)k, 1, 10, 2));
    const double cg = strtod(v[2], NULL), d = strtod(v[3], NULL);
    assert_true(cg == ts_rng_uniform(42, (uint64_t)k, 2, 20, 30) && cg > 20 && cg < 30);
    assert_true(d == ts_rng_triangular(42, (uint64_t)k, 3, -2, 0, 5) && d >= -2 && d <= 5);
  }
  tsc_plan_case(&plan, 7, v);
  tsc_plan_case(&plan, 7, w);
  assert_string_equal(v[1], w[1]);
  tsc_plan_case(&plan, 8, w);
  assert_string_not_equal(v[1], w[1]);
  /* another seed, other draws */
  assert_int_equal(load("[sweep]\nname = mc\nbase = base.ini\nseed = 43\nruns = 100\n"
                        "[vary]\naircraft.mass = 50000, 60000\ninitial.vx = normal(10, 2)\n", &err), 0);
  tsc_plan_case(&plan, 7, w);
  assert_string_not_equal(v[1], w[1]);
}

static void rejects(const char *text, const char *needle)
{
  tsc_error err;
  if (load(text, &err) == 0)
    fail_msg("accepted: %s", text);
  if (!strstr(err.msg, needle))
    fail_msg("message '%s' lacks '%s'", err.msg, needle);
}

static void bad_plans_name_the_line(void **st)
{
  (void)st;
  const char *h = "[sweep]\nname = x\nbase = base.ini\n[vary]\n";  /* [vary] lines start at 5 */
  char t[1024];
#define BAD(vary, needle) (snprintf(t, sizeof t, "%s%s\n", h, vary), rejects(t, needle))
  BAD("mass = 1, 2", "plan.ini:5: [vary] mass = 1, 2: a [vary] key is a scenario key written section.key");
  BAD("a.b.c = 1", "plan.ini:5: [vary] a.b.c = 1: a [vary] key");
  BAD("initial.vx = 0:0:10", "plan.ini:5: [vary] initial.vx = 0:0:10: the step must be non-zero");
  BAD("initial.vx = 10:1:0", "the step must be non-zero and go from a towards b");
  BAD("initial.vx = 0:1", "a range is three numbers a:step:b");
  BAD("initial.vx = 0:1:1e9", "values; at most 1000000 on one axis");
  BAD("initial.vx = 1, , 2", "empty list value");
  BAD("initial.vx = normal(1, 0)\n", "the standard deviation must be more than 0");
  BAD("initial.vx = normal(1)\n", "normal takes 2 numbers: normal(mean, sd)");
  BAD("initial.vx = uniform(2, 1)", "uniform(a, b) needs a < b");
  BAD("initial.vx = triangular(0, 3, 2)", "triangular(a, mode, b) needs a <= mode <= b");
  BAD("initial.vx = lognormal(0, 1)", "unknown distribution");
  /* a key the scenario cannot hold: the plan's file, line and key, with what is allowed (it was
   * the base's path with the plan's line number, and a distribution on it failed every case) */
  BAD("aircraf.cg = 15:5:40", "plan.ini:5: [vary] aircraf.cg = 15:5:40: unknown section [aircraf] (a typo?); "
                              "allowed: [scenario], [aircraft], [initial]");
  BAD("aircraft.cgg = normal(25, 2)", "plan.ini:5: [vary] aircraft.cgg = normal(25, 2): [aircraft] cgg: unknown key "
                                      "(a typo?); keys of [aircraft]: type, mass, cg");
  /* a draw needs a seed */
  rejects("[sweep]\nname = x\nbase = base.ini\n[vary]\ninitial.vx = normal(1, 1)\n",
          "plan.ini:1: [sweep] seed: required key missing");
  rejects("[sweep]\nbase = base.ini\n", "plan.ini:1: [sweep] name: required key missing");
  rejects("[sweep]\nname = a/b\nbase = base.ini\n", "plan.ini:2: [sweep] name = a/b: a name is 1 to 63");
  rejects("[sweep]\nname = x\n", "[sweep] base: required key missing");
  rejects("[sweep]\nname = x\nbase = nothere.ini\n", "plan.ini:3: [sweep] base = nothere.ini: ");
  rejects("[sweep]\nname = x\nbase = base.ini\nseed = -1\n", "plan.ini:4: [sweep] seed = -1: a seed is a whole number");
  rejects("[sweep]\nname = x\nbase = base.ini\nseed = 18446744073709551616\n", "a seed is a whole number");
  rejects("[sweep]\nname = x\nbase = base.ini\nruns = 0\n", "plan.ini:4: [sweep] runs = 0: ");
  rejects("[sweep]\nname = x\nbase = base.ini\nseed = 1\nruns = 1.5\n[vary]\ninitial.vx = normal(1, 1)\n",
          "a whole number of runs");
  rejects("[sweep]\nname = x\nbase = base.ini\nruns = 5\n", "runs > 1 repeat the same case");
  rejects("[sweep]\nname = x\nbase = base.ini\nmetrics = peaks..x\n", "plan.ini:4: [sweep] metrics = peaks..x: metrics are");
  rejects("[sweep]\nname = x\nbase = base.ini\nmetrics = a, a\n", "metric a given twice");
  rejects("[sweep]\nname = x\nbase = base.ini\nmass = 1\n", "plan.ini:4: [sweep] mass: unknown key");
  rejects("[sweep]\nname = x\nbase = base.ini\n[grid]\n", "plan.ini:4: unknown section [grid]");
#undef BAD
}

/* a plan's values reach the scenario reader as overrides: a valid one changes the model, a bad
 * one fails with the plan's line and the scenario's words */
static void overrides_validated_like_the_file(void **st)
{
  (void)st;
  tsc_error err;
  assert_int_equal(load("[sweep]\nname = o\nbase = base.ini\n[vary]\naircraft.mass = 50000, 90000\n"
                        "aircraft.cg = 25\nenvironment.runway_condition = wet, mud\n", &err), 0);
  size_t len = 0;
  char *text = NULL;
  FILE *f = fopen(tt_source("scenarios/lane_change_heavy_fwd.ini"), "rb");
  assert_non_null(f);
  fseek(f, 0, SEEK_END);
  len = (size_t)ftell(f);
  rewind(f);
  text = malloc(len);
  assert_true(fread(text, 1, len, f) == len);
  fclose(f);
  static tsc_scenario sc;
  char v[TSC_PLAN_MAX_AXES][TSC_PLAN_VALUE];
  tsc_override ov[TSC_PLAN_MAX_AXES];
  tsc_plan_case(&plan, 0, v);
  tsc_plan_overrides(&plan, v, ov);
  assert_int_equal(tsc_scenario_parse_with("base.ini", text, len, NULL, ov, plan.naxes, &sc, &err), 0);
  assert_near(sc.model.mass, 50000, 0);
  assert_near(sc.model.cg, 0.25, 1e-15);
  tsc_plan_case(&plan, 2, v);     /* mass 90000: over the A319's limit */
  tsc_plan_overrides(&plan, v, ov);
  assert_int_equal(tsc_scenario_parse_with("base.ini", text, len, NULL, ov, plan.naxes, &sc, &err), -1);
  assert_non_null(strstr(err.msg, "plan.ini:5: [aircraft] mass = 90000: "));
  tsc_plan_case(&plan, 1, v);     /* runway_condition = mud */
  tsc_plan_overrides(&plan, v, ov);
  assert_int_equal(tsc_scenario_parse_with("base.ini", text, len, NULL, ov, plan.naxes, &sc, &err), -1);
  assert_non_null(strstr(err.msg, "plan.ini:7: [environment] runway_condition = mud: "));
  free(text);
}

/* shift: s'(t) = s(t - d), so the points move by d and a point moved before 0 gives way to s(-d)
 * at 0; scale multiplies the values */
static void schedules_shift_and_scale(void **st)
{
  (void)st;
  tsc_error err;
  assert_int_equal(load("[sweep]\nname = s\nbase = base.ini\n[vary]\ncontrols.steering = shift -3, -2, 1\n"
                        "controls.thrust = scale 2\n", &err), 0);
  assert_string_equal(plan.axes[0].column, "controls.steering_shift_s");
  assert_string_equal(plan.axes[1].column, "controls.thrust_scale");
  assert_int_equal(plan.ncases, 3);
  const char *base = "0:0, 2:0, 4:10, 9:10";
  char out[256], why[256];
  assert_int_equal(tsc_plan_apply(&plan.axes[0], base, "1", out, sizeof out, why, sizeof why), 0);
  assert_string_equal(out, "1:0, 3:0, 5:10, 10:10");
  /* s(3) = 5 halfway up the 2-4 s ramp */
  assert_int_equal(tsc_plan_apply(&plan.axes[0], base, "-3", out, sizeof out, why, sizeof why), 0);
  assert_string_equal(out, "0:5, 1:10, 6:10");
  assert_int_equal(tsc_plan_apply(&plan.axes[0], base, "-2", out, sizeof out, why, sizeof why), 0);
  assert_string_equal(out, "0:0, 2:10, 7:10");
  assert_int_equal(tsc_plan_apply(&plan.axes[0], base, "-20", out, sizeof out, why, sizeof why), 0);
  assert_string_equal(out, "0:10");
  assert_int_equal(tsc_plan_apply(&plan.axes[1], base, "0.5", out, sizeof out, why, sizeof why), 0);
  assert_string_equal(out, "0:0, 2:0, 4:5, 9:5");
  assert_int_equal(tsc_plan_apply(&plan.axes[1], "18.25", "2", out, sizeof out, why, sizeof why), 0);
  assert_string_equal(out, "0:36.5");
  assert_int_equal(tsc_plan_apply(&plan.axes[1], "clean", "2", out, sizeof out, why, sizeof why), -1);
  assert_int_equal(tsc_plan_apply(&plan.axes[1], NULL, "2", out, sizeof out, why, sizeof why), -1);
  assert_non_null(strstr(why, "scale needs a schedule or a number in the base scenario (it has none)"));
  assert_int_equal(tsc_plan_apply(&plan.axes[0], base, "1", out, 12, why, sizeof why), -1);   /* too long */
  rejects("[sweep]\nname = s\nbase = base.ini\n[vary]\ncontrols.steering = shift left, 1\n",
          "plan.ini:5: [vary] controls.steering = shift left, 1: a shift takes numbers (value 1 is not one)");
}

int main(void)
{
  const struct CMUnitTest tests[] = {
    cmocka_unit_test(grid_multiplies_first_axis_slowest),
    cmocka_unit_test(range_includes_its_end),
    cmocka_unit_test(draws_from_seed_and_case),
    cmocka_unit_test(bad_plans_name_the_line),
    cmocka_unit_test(overrides_validated_like_the_file),
    cmocka_unit_test(schedules_shift_and_scale),
  };
  const int rc = cmocka_run_group_tests(tests, NULL, NULL);
  tsc_plan_free(&plan);
  return rc;
}

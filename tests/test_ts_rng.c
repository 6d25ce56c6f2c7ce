#include "tt.h"

#include <math.h>

#include "ts_rng.h"

/* SplitMix64 from state 1234567: Vigna's splitmix64.c, whose next() is the state advanced by
 * the golden gamma and then mixed; the first five outputs as published with it. */
static void splitmix64_reference_sequence(void **st)
{
  (void)st;
  static const uint64_t expect[] = { 6457827717110365317u, 3203168211198807973u, 9817491932198370423u,
                                     4593380528125082431u, 16408922859458223821u };
  uint64_t state = 1234567u;
  for (int i = 0; i < 5; i++) {
    assert_true(ts_rng_mix(state) == expect[i]);
    state += 0x9e3779b97f4a7c15u;
  }
}

/* the same (seed, case, stream) gives the same number; changing any one changes it */
static void pure_function_of_seed_case_stream(void **st)
{
  (void)st;
  const double u = ts_rng_uniform01(42, 7, 3);
  assert_true(u == ts_rng_uniform01(42, 7, 3));
  assert_true(u != ts_rng_uniform01(43, 7, 3));
  assert_true(u != ts_rng_uniform01(42, 8, 3));
  assert_true(u != ts_rng_uniform01(42, 7, 4));
  assert_true(u > 0.0 && u < 1.0);
}

/* moments over many cases against the closed forms, within 5 standard errors */
static void moments_match_the_distributions(void **st)
{
  (void)st;
  const int n = 200000;
  double su = 0, su2 = 0, sn = 0, sn2 = 0, st_ = 0, st2 = 0;
  for (int k = 0; k < n; k++) {
    const double u = ts_rng_uniform(9, (uint64_t)k, 0, 8.0, 12.0);
    const double g = ts_rng_normal(9, (uint64_t)k, 1, 3.0, 2.0);
    const double t = ts_rng_triangular(9, (uint64_t)k, 2, 0.0, 1.0, 4.0);
    assert_true(u >= 8.0 && u <= 12.0);
    assert_true(t >= 0.0 && t <= 4.0);
    su += u; su2 += u * u; sn += g; sn2 += g * g; st_ += t; st2 += t * t;
  }
  /* uniform(8, 12): mean 10, variance 16/12 */
  const double mu = su / n, vu = su2 / n - mu * mu;
  assert_near(mu, 10.0, 5.0 * sqrt(16.0 / 12.0 / n));
  assert_rel(vu, 16.0 / 12.0, 0.02);
  /* normal(3, 2): mean 3, variance 4 */
  const double mn = sn / n, vn = sn2 / n - mn * mn;
  assert_near(mn, 3.0, 5.0 * 2.0 / sqrt(n));
  assert_rel(vn, 4.0, 0.02);
  /* triangular(0, 1, 4): mean (a + b + c)/3 = 5/3, variance (a²+b²+c²-ab-ac-bc)/18 = 13/18 */
  const double mt = st_ / n, vt = st2 / n - mt * mt;
  assert_near(mt, 5.0 / 3.0, 5.0 * sqrt(13.0 / 18.0 / n));
  assert_rel(vt, 13.0 / 18.0, 0.02);
}

/* the normal's tails: P(|z| > 1.96) = 5 % */
static void normal_tail_probability(void **st)
{
  (void)st;
  const int n = 200000;
  int out = 0;
  for (int k = 0; k < n; k++)
    out += fabs(ts_rng_normal(1, (uint64_t)k, 0, 0.0, 1.0)) > 1.959964;
  assert_near((double)out / n, 0.05, 5.0 * sqrt(0.05 * 0.95 / n));
}

int main(void)
{
  const struct CMUnitTest tests[] = {
    cmocka_unit_test(splitmix64_reference_sequence),
    cmocka_unit_test(pure_function_of_seed_case_stream),
    cmocka_unit_test(moments_match_the_distributions),
    cmocka_unit_test(normal_tail_probability),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}

#include "ts_rng.h"

#include <math.h>

uint64_t ts_rng_mix(uint64_t z)
{
  z += 0x9e3779b97f4a7c15u;
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9u;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebu;
  return z ^ (z >> 31);
}

uint64_t ts_rng_key(uint64_t seed, uint64_t index, uint64_t stream)
{
  return ts_rng_mix(ts_rng_mix(ts_rng_mix(seed) ^ index) ^ stream);
}

double ts_rng_uniform01(uint64_t seed, uint64_t index, uint64_t stream)
{
  return ((double)(ts_rng_key(seed, index, stream) >> 11) + 0.5) * 0x1p-53;
}

double ts_rng_uniform(uint64_t seed, uint64_t index, uint64_t s, double a, double b)
{
  return a + (b - a) * ts_rng_uniform01(seed, index, 2 * s);
}

double ts_rng_normal(uint64_t seed, uint64_t index, uint64_t s, double mean, double sd)
{
  const double u1 = ts_rng_uniform01(seed, index, 2 * s), u2 = ts_rng_uniform01(seed, index, 2 * s + 1);
  return mean + sd * sqrt(-2.0 * log(u1)) * cos(6.283185307179586476925 * u2);
}

double ts_rng_triangular(uint64_t seed, uint64_t index, uint64_t s, double a, double c, double b)
{
  const double u = ts_rng_uniform01(seed, index, 2 * s);
  if (b <= a)
    return a;
  const double fc = (c - a) / (b - a);
  if (u < fc)
    return a + sqrt(u * (b - a) * (c - a));
  return b - sqrt((1.0 - u) * (b - a) * (b - c));
}

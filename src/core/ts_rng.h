/* ts_rng.h: counter-based random numbers for sweeps. A draw is a pure function of (seed, case,
 * stream): no generator state, so case K draws the same values whichever thread, process or
 * machine runs it, and in whatever order.
 *
 *   mix(z)  = SplitMix64's output function (Steele, Lea & Flood 2014; Vigna's splitmix64.c):
 *             z += 0x9e3779b97f4a7c15; z = (z ^ z >> 30) * 0xbf58476d1ce4e5b9;
 *             z = (z ^ z >> 27) * 0x94d049bb133111eb; z ^= z >> 31
 *   key     = mix(mix(mix(seed) ^ case) ^ stream)
 *   uniform = ((key >> 11) + 0.5) / 2^53, in (0, 1), never 0 or 1
 *
 * A sweep gives each varied key two streams (2 axis and 2 axis + 1; a normal draw needs both). */
#ifndef TS_RNG_H
#define TS_RNG_H

#include <stdint.h>

/* SplitMix64's output function of z (one step of its generator from state z). */
uint64_t ts_rng_mix(uint64_t z);

/* The 64-bit key of (seed, case, stream). */
uint64_t ts_rng_key(uint64_t seed, uint64_t index, uint64_t stream);

/* A uniform number in (0, 1) from (seed, case, stream). */
double ts_rng_uniform01(uint64_t seed, uint64_t index, uint64_t stream);

/* Draws from (seed, case) using streams 2 s and 2 s + 1: */
double ts_rng_uniform(uint64_t seed, uint64_t index, uint64_t s, double a, double b); /* a + (b - a) u */
double ts_rng_normal(uint64_t seed, uint64_t index, uint64_t s, double mean, double sd); /* Box-Muller */
/* triangular on [a, b] with mode c (a <= c <= b), by the inverse of its distribution function */
double ts_rng_triangular(uint64_t seed, uint64_t index, uint64_t s, double a, double c, double b);

#endif

#include "tsd_diff.h"

#include <math.h>
#include <string.h>

/* YIQ from RGB (pixelmatch; Kotsarenko & Ramos, "Measuring perceived color difference using YIQ
 * NTSC transmission color space in mobile applications") */
static double rgb2y(double r, double g, double b) { return r * 0.29889531 + g * 0.58662247 + b * 0.11448223; }
static double rgb2i(double r, double g, double b) { return r * 0.59597799 - g * 0.27417610 - b * 0.32180189; }
static double rgb2q(double r, double g, double b) { return r * 0.21147017 - g * 0.52261711 + b * 0.31114694; }

#define MAX_YIQ 35215.0 /* the largest possible delta, black against white */

static double blend(double c, double a) { return 255.0 + (c - 255.0) * a; } /* onto white */

/* Signed squared YIQ distance between pixel k of img1 and pixel m of img2 (brightness only if y_only). */
static double color_delta(const uint8_t *img1, const uint8_t *img2, size_t k, size_t m, int y_only)
{
  double r1 = img1[k], g1 = img1[k + 1], b1 = img1[k + 2], a1 = img1[k + 3];
  double r2 = img2[m], g2 = img2[m + 1], b2 = img2[m + 2], a2 = img2[m + 3];
  if (a1 == a2 && r1 == r2 && g1 == g2 && b1 == b2)
    return 0.0;
  if (a1 < 255) {
    a1 /= 255.0;
    r1 = blend(r1, a1); g1 = blend(g1, a1); b1 = blend(b1, a1);
  }
  if (a2 < 255) {
    a2 /= 255.0;
    r2 = blend(r2, a2); g2 = blend(g2, a2); b2 = blend(b2, a2);
  }
  const double y1 = rgb2y(r1, g1, b1), y2 = rgb2y(r2, g2, b2), y = y1 - y2;
  if (y_only)
    return y;
  const double i = rgb2i(r1, g1, b1) - rgb2i(r2, g2, b2);
  const double q = rgb2q(r1, g1, b1) - rgb2q(r2, g2, b2);
  const double delta = 0.5053 * y * y + 0.299 * i * i + 0.1957 * q * q;
  return y1 > y2 ? -delta : delta;
}

static int same_pixel(const uint8_t *img, size_t a, size_t b) { return memcmp(img + a, img + b, 4) == 0; }

/* More than two neighbours of (x1, y1) share its exact colour. */
static int has_many_siblings(const uint8_t *img, int x1, int y1, int w, int h)
{
  const int x0 = x1 > 0 ? x1 - 1 : 0, y0 = y1 > 0 ? y1 - 1 : 0;
  const int x2 = x1 < w - 1 ? x1 + 1 : w - 1, y2 = y1 < h - 1 ? y1 + 1 : h - 1;
  const size_t pos = ((size_t)y1 * w + x1) * 4;
  int zeroes = (x1 == x0 || x1 == x2 || y1 == y0 || y1 == y2) ? 1 : 0;
  for (int x = x0; x <= x2; x++)
    for (int y = y0; y <= y2; y++) {
      if (x == x1 && y == y1)
        continue;
      zeroes += same_pixel(img, pos, ((size_t)y * w + x) * 4);
      if (zeroes > 2)
        return 1;
    }
  return 0;
}

/* Vyshniauskas, "Anti-aliased pixel and intensity slope detector" (2009), as in pixelmatch:
 * the pixel lies on a brightness slope between a darkest and a brightest neighbour, and one of
 * those lies in a flat region in both images. */
static int antialiased(const uint8_t *img, int x1, int y1, int w, int h, const uint8_t *img2)
{
  const int x0 = x1 > 0 ? x1 - 1 : 0, y0 = y1 > 0 ? y1 - 1 : 0;
  const int x2 = x1 < w - 1 ? x1 + 1 : w - 1, y2 = y1 < h - 1 ? y1 + 1 : h - 1;
  const size_t pos = ((size_t)y1 * w + x1) * 4;
  int zeroes = (x1 == x0 || x1 == x2 || y1 == y0 || y1 == y2) ? 1 : 0;
  double min = 0, max = 0;
  int min_x = 0, min_y = 0, max_x = 0, max_y = 0;
  for (int x = x0; x <= x2; x++)
    for (int y = y0; y <= y2; y++) {
      if (x == x1 && y == y1)
        continue;
      const double delta = color_delta(img, img, pos, ((size_t)y * w + x) * 4, 1);
      if (delta == 0) {
        if (++zeroes > 2)
          return 0;
      } else if (delta < min) {
        min = delta;
        min_x = x;
        min_y = y;
      } else if (delta > max) {
        max = delta;
        max_x = x;
        max_y = y;
      }
    }
  if (min == 0 || max == 0)
    return 0;
  return (has_many_siblings(img, min_x, min_y, w, h) && has_many_siblings(img2, min_x, min_y, w, h))
      || (has_many_siblings(img, max_x, max_y, w, h) && has_many_siblings(img2, max_x, max_y, w, h));
}

static void put(uint8_t *out, size_t k, uint8_t r, uint8_t g, uint8_t b)
{
  out[k] = r;
  out[k + 1] = g;
  out[k + 2] = b;
  out[k + 3] = 255;
}

static void gray(const uint8_t *img, uint8_t *out, size_t k)
{
  const double a = 0.1 * img[k + 3] / 255.0; /* the reference faded to 10 % */
  const double v = blend(rgb2y(img[k], img[k + 1], img[k + 2]), a);
  const uint8_t c = (uint8_t)(v < 0 ? 0 : v > 255 ? 255 : v + 0.5);
  put(out, k, c, c, c);
}

tsd_options tsd_options_defaults(void) { return (tsd_options){ .threshold = 0.1 }; }

void tsd_compare(const uint8_t *a, const uint8_t *b, int w, int h, const tsd_options *o, tsd_result *r,
                 uint8_t *diff)
{
  const double threshold = o->threshold;
  const double max_delta = MAX_YIQ * threshold * threshold;
  memset(r, 0, sizeof *r);
  r->x0 = r->y0 = r->x1 = r->y1 = -1;
  double se = 0, worst = 0;
  for (int y = 0; y < h; y++)
    for (int x = 0; x < w; x++) {
      const size_t i = (size_t)y * w + x, k = i * 4;
      if (memcmp(a + k, b + k, 4) == 0) { /* the common case: identical pixels (one 32-bit compare) */
        if (diff)
          gray(a, diff, k);
        continue;
      }
      for (int c = 0; c < 3; c++) {
        const double d = (double)a[k + c] - b[k + c];
        se += d * d;
      }
      const double delta = fabs(color_delta(a, b, k, k, 0));
      if (delta > worst)
        worst = delta;
      if (delta <= max_delta) {
        if (diff)
          gray(a, diff, k);
        continue;
      }
      if (o->ignore_aa && (antialiased(a, x, y, w, h, b) || antialiased(b, x, y, w, h, a))) {
        r->aa_pixels++;
        if (diff)
          put(diff, k, 255, 255, 0);
        continue;
      }
      r->diff_pixels++;
      if (diff)
        put(diff, k, 255, 0, 0);
      if (r->x0 < 0 || x < r->x0) r->x0 = x;
      if (x > r->x1) r->x1 = x;
      if (r->y0 < 0 || y < r->y0) r->y0 = y;
      if (y > r->y1) r->y1 = y;
    }
  const double n = (double)w * h;
  r->diff_ratio = n > 0 ? r->diff_pixels / n : 0;
  r->max_distance = sqrt(worst / MAX_YIQ);
  const double mse = n > 0 ? se / (3.0 * n) : 0;
  r->psnr_db = mse > 0 ? 10.0 * log10(255.0 * 255.0 / mse) : 99.0;
  if (diff && r->x0 >= 0) { /* outline the box in red, one pixel outside it where possible */
    const int bx0 = r->x0 > 0 ? r->x0 - 1 : 0, by0 = r->y0 > 0 ? r->y0 - 1 : 0;
    const int bx1 = r->x1 < w - 1 ? r->x1 + 1 : w - 1, by1 = r->y1 < h - 1 ? r->y1 + 1 : h - 1;
    for (int x = bx0; x <= bx1; x++) {
      put(diff, ((size_t)by0 * w + x) * 4, 255, 0, 0);
      put(diff, ((size_t)by1 * w + x) * 4, 255, 0, 0);
    }
    for (int y = by0; y <= by1; y++) {
      put(diff, ((size_t)y * w + bx0) * 4, 255, 0, 0);
      put(diff, ((size_t)y * w + bx1) * 4, 255, 0, 0);
    }
  }
}

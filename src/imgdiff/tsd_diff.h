/* tsd_diff.h: perceptual comparison of two RGBA images of the same size, after pixelmatch
 * (mapbox/pixelmatch): a pixel differs when its YIQ colour distance exceeds threshold; with
 * ignore_aa, differences the Vyshniauskas test finds to be anti-aliasing are counted apart and
 * do not fail. Rows may be top-down or bottom-up, as long as both images agree. */
#ifndef TSD_DIFF_H
#define TSD_DIFF_H

#include <stddef.h>
#include <stdint.h>

typedef struct tsd_options {
  double threshold;         /* 0..1 of the largest YIQ distance (0 = exact colours); default 0.1 */
  int ignore_aa;            /* anti-aliased pixels do not count as differences */
} tsd_options;

/* The defaults: threshold 0.1 (pixelmatch's), anti-aliasing counted. */
tsd_options tsd_options_defaults(void);

typedef struct tsd_result {
  long diff_pixels;         /* pixels over the threshold (and not anti-aliasing, with ignore_aa) */
  long aa_pixels;           /* differing pixels classified as anti-aliasing */
  double diff_ratio;        /* diff_pixels / (w h) */
  double max_distance;      /* largest colour distance found, 0..1 on the threshold's scale */
  double psnr_db;           /* RGB PSNR; 99 for identical images */
  int x0, y0, x1, y1;       /* bounding box of the differing pixels (inclusive); x0 = -1 if none */
} tsd_result;

/* Compares a and b (w*h*4 bytes each). If diff is not NULL it receives the diff image: a faded
 * grey copy of a, differing pixels red, anti-aliasing yellow, the bounding box outlined. */
void tsd_compare(const uint8_t *a, const uint8_t *b, int w, int h, const tsd_options *o, tsd_result *r,
                 uint8_t *diff);

#endif

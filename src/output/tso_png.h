/* tso_png.h: PNG files through libpng: 8-bit RGB from a bottom-up RGBA buffer (GL readback order),
 * flipped by the row pointers and stripped of alpha by libpng, so no copy is made. Written under a
 * temporary name and renamed when complete. No time-of-day chunk: same pixels, same bytes. */
#ifndef TSO_PNG_H
#define TSO_PNG_H

#include <stddef.h>
#include <stdint.h>

typedef struct tso_png_text {
  const char *key, *value;
} tso_png_text;

/* level 0..9: zlib level; 0-2 use no row filter (fastest), 3-5 the Sub filter, 6-9 adaptive
 * filtering (smallest). Returns 0, or -1 with "PATH: reason" in err. */
int tso_png_write(const char *path, const uint8_t *rgba_bottom_up, int w, int h, int level,
                  const tso_png_text *text, int ntext, char *err, size_t cap);

/* The same for a top-down RGBA buffer (images read with tso_png_read, diff images). */
int tso_png_write_topdown(const char *path, const uint8_t *rgba, int w, int h, int level, char *err, size_t cap);

/* Reads a PNG as RGBA, rows top-down, into a malloc'd buffer. Returns 0, or -1 with err. */
int tso_png_read(const char *path, uint8_t **rgba, int *w, int *h, char *err, size_t cap);

/* The same into *buf (*buf_cap bytes, may be NULL and 0), which is replaced by a larger buffer
 * when the image needs one: for readers of many frames (taxisim diff), so that megabyte buffers
 * are reused rather than faulted in afresh. *buf stays the caller's to free. */
int tso_png_read_into(const char *path, uint8_t **buf, size_t *buf_cap, int *w, int *h, char *err, size_t cap);

/* The same for a PNG held in memory; `name` stands for the file in messages. */
int tso_png_read_mem(const char *name, const uint8_t *data, size_t len, uint8_t **rgba, int *w, int *h, char *err,
                     size_t cap);

#endif

/* tso_png.h: PNG files: 8-bit RGB from a bottom-up RGBA buffer (GL readback order). The rows are
 * flipped, packed to RGB and filtered into one buffer, compressed into a zlib stream by
 * libdeflate, and libpng writes the file around it (signature, IHDR, tEXt, IDAT and IEND chunks
 * with their CRCs). Written under a temporary name and renamed when complete. No time-of-day
 * chunk, and libdeflate is deterministic: same pixels and level, same bytes, on any CPU (for one
 * libdeflate version). */
#ifndef TSO_PNG_H
#define TSO_PNG_H

#include <stddef.h>
#include <stdint.h>

#include "tso_file.h"

typedef struct tso_png_text {
  const char *key, *value;
} tso_png_text;

/* The level of `taxisim run`'s frames, and of its --png-level default. */
#define TSO_PNG_FRAME_LEVEL 1

/* level 0..9, fast to small. 0-5: libdeflate's level of the same number (0 = stored, no
 * compression; 1 the frame default), unfiltered rows. 6-9: the
 * frame is compressed twice, unfiltered and with each row filtered adaptively (libpng's minimum-
 * sum rule), and the smaller stream is kept; libdeflate's level of the same number, and at 9 its
 * 10 (near-optimal parsing) for the filtered pass. Returns 0, or -1 with "PATH: reason" in err. */
int tso_png_write(const char *path, const uint8_t *rgba_bottom_up, int w, int h, int level,
                  const tso_png_text *text, int ntext, char *err, size_t cap);

/* The same into an output the caller opened (tso_file_open) and commits, with the others that
 * must appear together (tso_file_commit_all); on failure -1, and the caller aborts it. */
int tso_png_write_to(tso_file *out, const uint8_t *rgba_bottom_up, int w, int h, int level, char *err, size_t cap);

/* An encoder keeps its compressors and its frame-sized buffers from one frame to the
 * next: one per thread (not thread-safe), so a run's frames cost no allocation or page faults.
 * Memory: about 3 w h bytes (twice that at levels 6-9) once the first frame is written. NULL when
 * out of memory. level as for tso_png_write (clamped to 0..9). */
typedef struct tso_png_encoder tso_png_encoder;
tso_png_encoder *tso_png_encoder_create(int level);
void tso_png_encoder_free(tso_png_encoder *e);

/* tso_png_write with the encoder's level and buffers; the same bytes. */
int tso_png_encode(tso_png_encoder *e, const char *path, const uint8_t *rgba_bottom_up, int w, int h,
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

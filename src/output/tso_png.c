#include "tso_png.h"

#include <errno.h>
#include <setjmp.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <libdeflate.h>
#include <png.h>
#include <sys/mman.h>

#include "ts_alloc.h"
#include "tso_file.h"

/* IDAT chunks of at most 1 MiB: any decoder takes them, and each costs 12 bytes */
#define IDAT_MAX ((size_t)1 << 20)

typedef struct png_err {
  jmp_buf jmp;
  int out_of_memory;       /* an allocation of libpng's failed: its message may not say so */
  char msg[200];
  FILE *out;               /* writing: the file, for our own write callback */
} png_err;

/* libpng's default writer reports "Write Error" only; say what the OS said */
static void write_data(png_structp png, png_bytep data, size_t n)
{
  png_err *e = png_get_error_ptr(png);
  if (fwrite(data, 1, n, e->out) != n) {
    snprintf(e->msg, sizeof e->msg, "%s", strerror(errno));
    longjmp(e->jmp, 1);
  }
}

static void flush_data(png_structp png) { (void)png; }

/* libpng's allocations go through ts_alloc too, so that fault injection reaches them */
static png_voidp png_alloc(png_structp png, png_alloc_size_t n)
{
  png_voidp p = ts_malloc(n);
  png_err *e = png_get_mem_ptr(png);
  if (!p && e)
    e->out_of_memory = 1;
  return p;
}

static void png_release(png_structp png, png_voidp p)
{
  (void)png;
  ts_free(p);
}

static void on_error(png_structp png, png_const_charp msg)
{
  png_err *e = png_get_error_ptr(png);
  if (e->out_of_memory) /* libpng reports a failed allocation as e.g. "too many text chunks" */
    snprintf(e->msg, sizeof e->msg, "out of memory (libpng: %s)", msg);
  else
    snprintf(e->msg, sizeof e->msg, "%s", msg);
  longjmp(e->jmp, 1);
}

static void on_warning(png_structp png, png_const_charp msg)
{
  (void)png;
  (void)msg;
}

/* --png-level -> compressor and row filters. On rendered frames (flat fills, thin lines) deflate
 * does better on unfiltered rows than on filtered ones, so levels 0-5 do not filter.
 * 0-5: libdeflate's level of the same number (0 stored; 1 the frame default, TSO_PNG_FRAME_LEVEL).
 *    ISA-L's igzip was the level 1 before: 2.4 times faster, but its files were up to 7 % larger
 *    than zlib's level 1, its bytes depended on the CPU's features, and in taxisim runs under load
 *    it now and then chose another valid encoding of the same frame (1 frame of 1801, in 2 of 15
 *    runs: the same pixels, other bytes), which broke byte-identical frames. libdeflate is
 *    deterministic by design, on any CPU.
 * 6-8: libdeflate's level, and the frame also compressed with its rows filtered adaptively; the
 *    smaller stream is kept, which wins on flat 2-D content (the compare view, the plots).
 * 9: the same with libdeflate's 9 for the unfiltered rows and 10 (near-optimal parsing) for the
 *    filtered ones: that gains 3 % on filtered rows and nothing on unfiltered ones (its 11 and 12
 *    take seconds a 720p frame). */
static int plain_level(int level) { return level; }
static int filtered_level(int level) { return level <= 8 ? level : 10; }
static int both_ways(int level) { return level >= 6; }

struct tso_png_encoder {
  int level;
  struct libdeflate_compressor *z, *zf;  /* unfiltered and filtered rows (zf: levels 6-9) */
  uint8_t *raw, *raw2;        /* scanlines: a filter byte, then 3w bytes, per row (raw2: filtered) */
  uint8_t *out, *out2;        /* their compressed zlib streams */
  size_t raw_cap, out_cap;
  uint8_t *cand;              /* adaptive filtering: 4 candidate rows and the row itself, 3w bytes each */
  size_t cand_cap;
};

tso_png_encoder *tso_png_encoder_create(int level)
{
  if (level < 0)
    level = 0;
  if (level > 9)
    level = 9;
  tso_png_encoder *e = ts_calloc(1, sizeof *e);
  if (!e)
    return NULL;
  e->level = level;
  e->z = libdeflate_alloc_compressor(plain_level(level));
  if (both_ways(level))
    e->zf = libdeflate_alloc_compressor(filtered_level(level));
  if (!e->z || (both_ways(level) && !e->zf)) {
    tso_png_encoder_free(e);
    return NULL;
  }
  return e;
}

void tso_png_encoder_free(tso_png_encoder *e)
{
  if (!e)
    return;
  libdeflate_free_compressor(e->z);
  libdeflate_free_compressor(e->zf);
  ts_free(e->raw);
  ts_free(e->raw2);
  ts_free(e->out);
  ts_free(e->out2);
  ts_free(e->cand);
  ts_free(e);
}

static uint8_t *frame_alloc(size_t n);

/* Buffers for a w x h frame, kept for the next frames of that size (no page faults per frame). */
static int reserve(tso_png_encoder *e, int w, int h)
{
  const size_t row = 3 * (size_t)w, raw = (size_t)h * (row + 1);
  const size_t out = libdeflate_zlib_compress_bound(NULL, raw); /* any compressor's bound */
  const int two = both_ways(e->level);
  if (raw > e->raw_cap || out > e->out_cap || (two && !e->raw2)) {
    ts_free(e->raw);
    ts_free(e->raw2);
    ts_free(e->out);
    ts_free(e->out2);
    e->raw = frame_alloc(raw);
    e->raw2 = two ? frame_alloc(raw) : NULL;
    e->out = ts_malloc(out);
    e->out2 = two ? ts_malloc(out) : NULL;
    e->raw_cap = raw;
    e->out_cap = out;
    if (!e->raw || !e->out || (two && (!e->raw2 || !e->out2))) {
      e->raw_cap = e->out_cap = 0;
      return -1;
    }
  }
  if (two && 5 * row > e->cand_cap) {
    ts_free(e->cand);
    e->cand = ts_malloc(5 * row);
    e->cand_cap = e->cand ? 5 * row : 0;
    if (!e->cand)
      return -1;
  }
  return 0;
}

/* RGBA row -> RGB (the alpha byte dropped) */
static void pack_rgb(uint8_t *restrict dst, const uint8_t *restrict src, int w)
{
  for (int x = 0; x < w; x++, dst += 3, src += 4) {
    dst[0] = src[0];
    dst[1] = src[1];
    dst[2] = src[2];
  }
}

static int paeth(int a, int b, int c)
{
  const int p = a + b - c, pa = abs(p - a), pb = abs(p - b), pc = abs(p - c);
  return pa <= pb && pa <= pc ? a : pb <= pc ? b : c;
}

static unsigned cost(uint8_t v) { return (unsigned)abs((int)(int8_t)v); }

/* Filters the packed row `cur` (n bytes; prev = the row above or NULL) with the cheapest of the
 * five PNG filters into out[0] (type) and out[1..n]. Cheapest by libpng's rule: the smallest sum
 * of the filtered bytes read as signed. One pass computes the four candidates and their sums. */
static void filter_adaptive(uint8_t *out, const uint8_t *cur, const uint8_t *prev, size_t n, uint8_t *cand)
{
  uint8_t *c[5] = { NULL, cand, cand + n, cand + 2 * n, cand + 3 * n };
  unsigned long sum[5] = { 0, 0, 0, 0, 0 };
  for (size_t i = 0; i < n; i++) {
    const int a = i >= 3 ? cur[i - 3] : 0, b = prev ? prev[i] : 0, d = i >= 3 && prev ? prev[i - 3] : 0;
    const uint8_t x = cur[i];
    c[1][i] = (uint8_t)(x - a);
    c[2][i] = (uint8_t)(x - b);
    c[3][i] = (uint8_t)(x - ((a + b) >> 1));
    c[4][i] = (uint8_t)(x - paeth(a, b, d));
    sum[0] += cost(x);
    sum[1] += cost(c[1][i]);
    sum[2] += cost(c[2][i]);
    sum[3] += cost(c[3][i]);
    sum[4] += cost(c[4][i]);
  }
  int best = 0;
  for (int t = 1; t < 5; t++)
    if (sum[t] < sum[best])
      best = t;
  out[0] = (uint8_t)best;
  memcpy(out + 1, best ? c[best] : cur, n);
}

/* The PNG scanlines of the frame, top row first: unfiltered, or filtered row by row. The packed
 * rows of an adaptive pass are first written unfiltered into raw, then filtered in place from
 * the bottom up, so that each row still sees the unfiltered row above it. */
static void scanlines(uint8_t *raw, const uint8_t *rgba, int w, int h, int top_down, int adaptive, uint8_t *cand)
{
  const size_t row = 3 * (size_t)w;
  for (int y = 0; y < h; y++) {
    uint8_t *o = raw + (size_t)y * (row + 1);
    o[0] = 0;
    pack_rgb(o + 1, rgba + (size_t)(top_down ? y : h - 1 - y) * (size_t)w * 4, w);
  }
  if (!adaptive)
    return;
  for (int y = h - 1; y >= 0; y--) {
    uint8_t *o = raw + (size_t)y * (row + 1);
    memcpy(cand + 4 * row, o + 1, row); /* filter_adaptive writes over its input row */
    filter_adaptive(o, cand + 4 * row, y > 0 ? o - row : NULL, row, cand);
  }
}

/* The zlib stream of the unfiltered scanlines (never 0: the buffer has libdeflate's bound) */
static size_t compress_plain(tso_png_encoder *e, size_t n)
{
  return libdeflate_zlib_compress(e->z, e->raw, n, e->out, e->out_cap);
}

static int write_png(tso_png_encoder *e, const char *path, tso_file *into, const uint8_t *rgba, int w, int h,
                     int top_down, const tso_png_text *text, int ntext, char *err, size_t cap)
{
  if (reserve(e, w, h) != 0) {
    snprintf(err, cap, "%s: out of memory", path);
    return -1;
  }
  const size_t raw_n = (size_t)h * (3 * (size_t)w + 1);
  uint8_t *idat = e->out;
  scanlines(e->raw, rgba, w, h, top_down, 0, NULL);
  size_t idat_n = compress_plain(e, raw_n);
  if (both_ways(e->level)) {
    scanlines(e->raw2, rgba, w, h, top_down, 1, e->cand);
    const size_t n2 = libdeflate_zlib_compress(e->zf, e->raw2, raw_n, e->out2, e->out_cap);
    if (n2 > 0 && n2 < idat_n) {
      idat = e->out2;
      idat_n = n2;
    }
  }
  if (idat_n == 0) { /* cannot happen with a buffer of libdeflate's bound */
    snprintf(err, cap, "%s: PNG write failed: the compressed frame does not fit", path);
    return -1;
  }

  tso_file own, *out = into ? into : &own;
  if (!into && tso_file_open(out, path, err, cap) != 0)
    return -1;
  png_text *txt = ts_calloc((size_t)(ntext > 0 ? ntext : 1), sizeof *txt);
  png_err pe = { .msg = "" };
  png_structp png = png_create_write_struct_2(PNG_LIBPNG_VER_STRING, &pe, on_error, on_warning, &pe, png_alloc,
                                              png_release);
  png_infop info = png ? png_create_info_struct(png) : NULL;
  if (!txt || !png || !info) {
    snprintf(err, cap, "%s: out of memory", path);
    goto fail;
  }
  if (setjmp(pe.jmp)) {
    snprintf(err, cap, "%s: PNG write failed: %s", path, pe.msg);
    goto fail;
  }
  pe.out = out->f;
  png_set_write_fn(png, NULL, write_data, flush_data);
  png_set_IHDR(png, info, (png_uint_32)w, (png_uint_32)h, 8, PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE,
               PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  for (int i = 0; i < ntext; i++) {
    txt[i].compression = PNG_TEXT_COMPRESSION_NONE;
    txt[i].key = (png_charp)text[i].key;
    txt[i].text = (png_charp)text[i].value;
  }
  if (ntext > 0)
    png_set_text(png, info, txt, ntext);
  png_write_info(png, info); /* signature, IHDR, tEXt */
  /* the zlib stream from libdeflate, through libpng's chunk writer (length, type, CRC) */
  for (size_t off = 0; off < idat_n; off += IDAT_MAX) {
    const size_t n = idat_n - off < IDAT_MAX ? idat_n - off : IDAT_MAX;
    png_write_chunk(png, (png_const_bytep) "IDAT", idat + off, n);
  }
  png_write_chunk(png, (png_const_bytep) "IEND", NULL, 0);
  png_destroy_write_struct(&png, &info);
  ts_free(txt);
  return into ? 0 : tso_file_commit(out, err, cap);

fail:
  if (png)
    png_destroy_write_struct(&png, info ? &info : NULL);
  ts_free(txt);
  if (!into)
    tso_file_abort(out);
  return -1;
}

int tso_png_encode(tso_png_encoder *e, const char *path, const uint8_t *rgba_bottom_up, int w, int h,
                   const tso_png_text *text, int ntext, char *err, size_t cap)
{
  return write_png(e, path, NULL, rgba_bottom_up, w, h, 0, text, ntext, err, cap);
}

static int write_once(const char *path, tso_file *into, const uint8_t *rgba, int w, int h, int level, int top_down,
                      const tso_png_text *text, int ntext, char *err, size_t cap)
{
  tso_png_encoder *e = tso_png_encoder_create(level);
  if (!e) {
    snprintf(err, cap, "%s: out of memory", path);
    return -1;
  }
  const int rc = write_png(e, path, into, rgba, w, h, top_down, text, ntext, err, cap);
  tso_png_encoder_free(e);
  return rc;
}

int tso_png_write(const char *path, const uint8_t *rgba, int w, int h, int level, const tso_png_text *text,
                  int ntext, char *err, size_t cap)
{
  return write_once(path, NULL, rgba, w, h, level, 0, text, ntext, err, cap);
}

int tso_png_write_to(tso_file *out, const uint8_t *rgba, int w, int h, int level, char *err, size_t cap)
{
  return write_once(tso_file_name(out), out, rgba, w, h, level, 0, NULL, 0, err, cap);
}

int tso_png_write_topdown(const char *path, const uint8_t *rgba, int w, int h, int level, char *err, size_t cap)
{
  return write_once(path, NULL, rgba, w, h, level, 1, NULL, 0, err, cap);
}

/* A decoded frame is megabytes: ask for huge pages, so that it costs a few page faults rather than
 * thousands (Linux transparent huge pages in madvise mode; elsewhere an ordinary allocation). */
static uint8_t *frame_alloc(size_t n)
{
  void *p = NULL;
#ifdef MADV_HUGEPAGE
  const size_t huge = (size_t)2 << 20;
  if (n >= huge && posix_memalign(&p, huge, n) == 0) {
    madvise(p, n, MADV_HUGEPAGE);
    return p;
  }
#endif
  p = ts_malloc(n);
  return p;
}

typedef struct mem_in {
  const uint8_t *p;
  size_t len, pos;
} mem_in;

static void read_mem(png_structp png, png_bytep out, size_t n)
{
  mem_in *m = png_get_io_ptr(png);
  if (n > m->len - m->pos)
    png_error(png, "the file ends early (truncated?)");
  memcpy(out, m->p + m->pos, n);
  m->pos += n;
}

/* Decodes from a FILE (f) or from memory (m), after the 8 signature bytes were checked. With
 * reuse_cap not NULL, *rgba is a buffer of *reuse_cap bytes to decode into, replaced by a larger
 * one when the image needs it; otherwise a new buffer is returned in *rgba. */
static int decode(const char *path, FILE *f, mem_in *m, uint8_t **rgba, size_t *reuse_cap, int *w, int *h, char *err,
                  size_t cap)
{
  png_err pe = { .msg = "" };
  png_structp png = png_create_read_struct_2(PNG_LIBPNG_VER_STRING, &pe, on_error, on_warning, &pe, png_alloc,
                                             png_release);
  png_infop info = png ? png_create_info_struct(png) : NULL;
  uint8_t *volatile buf = NULL;
  png_bytep *volatile rows = NULL;
  if (!png || !info) {
    snprintf(err, cap, "%s: out of memory", path);
    goto fail;
  }
  if (setjmp(pe.jmp)) {
    snprintf(err, cap, "%s: %s", path, pe.msg);
    goto fail;
  }
  if (f)
    png_init_io(png, f);
  else
    png_set_read_fn(png, m, read_mem);
  png_set_sig_bytes(png, 8);
  png_read_info(png, info);
  const png_uint_32 width = png_get_image_width(png, info), height = png_get_image_height(png, info);
  if (width == 0 || height == 0 || width > 16384 || height > 16384) {
    snprintf(err, cap, "%s: %ux%u is not a frame size taxisim handles (1 to 16384)", path, (unsigned)width,
             (unsigned)height);
    goto fail;
  }
  /* any PNG to 8-bit RGBA: the row transforms are cheaper than the simplified API's conversion */
  png_set_expand(png);
  png_set_strip_16(png);
  png_set_gray_to_rgb(png);
  png_set_filler(png, 0xff, PNG_FILLER_AFTER);
  png_set_interlace_handling(png);
  png_read_update_info(png, info);
  const size_t need = (size_t)width * height * 4;
  if (reuse_cap && *reuse_cap >= need) {
    buf = *rgba;
  } else {
    buf = frame_alloc(need);
    if (buf && reuse_cap) {
      ts_free(*rgba);
      *rgba = buf;
      *reuse_cap = need;
    }
  }
  rows = ts_malloc((size_t)height * sizeof *rows);
  if (!buf || !rows) {
    snprintf(err, cap, "%s: out of memory", path);
    goto fail;
  }
  for (png_uint_32 y = 0; y < height; y++)
    rows[y] = buf + (size_t)y * width * 4;
  png_read_image(png, rows);
  png_read_end(png, NULL);
  png_destroy_read_struct(&png, &info, NULL);
  ts_free(rows);
  *w = (int)width;
  *h = (int)height;
  *rgba = buf;
  return 0;

fail:
  if (png)
    png_destroy_read_struct(&png, info ? &info : NULL, NULL);
  ts_free(rows);
  if (!reuse_cap)
    ts_free(buf); /* a reused buffer stays the caller's */
  return -1;
}

static int read_file(const char *path, uint8_t **rgba, size_t *reuse_cap, int *w, int *h, char *err, size_t cap)
{
  FILE *f = fopen(path, "rb");
  if (!f) {
    snprintf(err, cap, "%s: %s", path, strerror(errno));
    return -1;
  }
  unsigned char sig[8];
  if (fread(sig, 1, 8, f) != 8 || png_sig_cmp(sig, 0, 8) != 0) {
    fclose(f);
    snprintf(err, cap, "%s: not a PNG file", path);
    return -1;
  }
  const int rc = decode(path, f, NULL, rgba, reuse_cap, w, h, err, cap);
  fclose(f);
  return rc;
}

int tso_png_read(const char *path, uint8_t **rgba, int *w, int *h, char *err, size_t cap)
{
  *rgba = NULL;
  return read_file(path, rgba, NULL, w, h, err, cap);
}

int tso_png_read_into(const char *path, uint8_t **buf, size_t *buf_cap, int *w, int *h, char *err, size_t cap)
{
  return read_file(path, buf, buf_cap, w, h, err, cap);
}

int tso_png_read_mem(const char *name, const uint8_t *data, size_t len, uint8_t **rgba, int *w, int *h, char *err,
                     size_t cap)
{
  *rgba = NULL;
  if (len < 8 || png_sig_cmp(data, 0, 8) != 0) {
    snprintf(err, cap, "%s: not a PNG file", name);
    return -1;
  }
  mem_in m = { data, len, 8 };
  return decode(name, NULL, &m, rgba, NULL, w, h, err, cap);
}

#include "tso_png.h"

#include <errno.h>
#include <setjmp.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <png.h>
#include <sys/mman.h>

#include "ts_alloc.h"
#include "tso_file.h"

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

static int write_png(const char *path, const uint8_t *rgba, int w, int h, int level, const tso_png_text *text,
                     int ntext, int top_down, char *err, size_t cap)
{
  tso_file out;
  if (tso_file_open(&out, path, err, cap) != 0)
    return -1;
  png_bytep *rows = ts_malloc((size_t)h * sizeof *rows);
  png_text *txt = ts_calloc((size_t)(ntext > 0 ? ntext : 1), sizeof *txt);
  png_err pe = { .msg = "" };
  png_structp png = png_create_write_struct_2(PNG_LIBPNG_VER_STRING, &pe, on_error, on_warning, &pe, png_alloc,
                                              png_release);
  png_infop info = png ? png_create_info_struct(png) : NULL;
  if (!rows || !txt || !png || !info) {
    snprintf(err, cap, "%s: out of memory", path);
    goto fail;
  }
  if (setjmp(pe.jmp)) {
    snprintf(err, cap, "%s: PNG write failed: %s", path, pe.msg);
    goto fail;
  }
  pe.out = out.f;
  png_set_write_fn(png, NULL, write_data, flush_data);
  png_set_IHDR(png, info, (png_uint_32)w, (png_uint_32)h, 8, PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE,
               PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_set_compression_level(png, level);
  png_set_filter(png, 0, level <= 2 ? PNG_FILTER_NONE : level <= 5 ? PNG_FILTER_SUB : PNG_ALL_FILTERS);
  for (int i = 0; i < ntext; i++) {
    txt[i].compression = PNG_TEXT_COMPRESSION_NONE;
    txt[i].key = (png_charp)text[i].key;
    txt[i].text = (png_charp)text[i].value;
  }
  if (ntext > 0)
    png_set_text(png, info, txt, ntext);
  png_write_info(png, info);
  png_set_filler(png, 0, PNG_FILLER_AFTER); /* input is RGBA: libpng drops the alpha byte */
  for (int y = 0; y < h; y++)
    rows[y] = (png_bytep)(rgba + (size_t)(top_down ? y : h - 1 - y) * (size_t)w * 4);
  png_write_image(png, rows);
  png_write_end(png, info);
  png_destroy_write_struct(&png, &info);
  ts_free(rows);
  ts_free(txt);
  return tso_file_commit(&out, err, cap);

fail:
  if (png)
    png_destroy_write_struct(&png, info ? &info : NULL);
  ts_free(rows);
  ts_free(txt);
  tso_file_abort(&out);
  return -1;
}

int tso_png_write(const char *path, const uint8_t *rgba, int w, int h, int level, const tso_png_text *text,
                  int ntext, char *err, size_t cap)
{
  return write_png(path, rgba, w, h, level, text, ntext, 0, err, cap);
}

int tso_png_write_topdown(const char *path, const uint8_t *rgba, int w, int h, int level, char *err, size_t cap)
{
  return write_png(path, rgba, w, h, level, NULL, 0, 1, err, cap);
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

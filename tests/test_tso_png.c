#include "tt.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <zlib.h>

#include "tso_png.h"

static uint8_t img[7 * 5 * 4];

static void fill(void)
{
  for (int y = 0; y < 5; y++)
    for (int x = 0; x < 7; x++) {
      uint8_t *p = img + (y * 7 + x) * 4;
      p[0] = (uint8_t)(x * 30);
      p[1] = (uint8_t)(y * 50);
      p[2] = (uint8_t)(x + y);
      p[3] = 0x80;  /* alpha is dropped */
    }
}

static const void *find(const char *hay, size_t n, const char *needle, size_t k)
{
  for (size_t i = 0; i + k <= n; i++)
    if (memcmp(hay + i, needle, k) == 0)
      return hay + i;
  return NULL;
}

static long file_size(const char *path, char *buf, size_t cap)
{
  FILE *f = fopen(path, "rb");
  long n = (long)fread(buf, 1, cap, f);
  fclose(f);
  return n;
}

static void round_trip_flips_rows_and_drops_alpha(void **st)
{
  (void)st;
  fill();
  char path[600], err[600];
  snprintf(path, sizeof path, "%s/a.png", tt_tmpdir());
  const tso_png_text text[] = { { "Scenario", "demo" }, { "Time_s", "1.500000" } };
  for (int level = 0; level <= 9; level++) {
    assert_int_equal(tso_png_write(path, img, 7, 5, level, text, 2, err, sizeof err), 0);
    uint8_t *back;
    int w, h;
    assert_int_equal(tso_png_read(path, &back, &w, &h, err, sizeof err), 0);
    assert_int_equal(w, 7);
    assert_int_equal(h, 5);
    for (int y = 0; y < 5; y++)        /* file row y = buffer row 4 - y (GL rows are bottom-up) */
      for (int x = 0; x < 7; x++) {
        const uint8_t *a = img + ((4 - y) * 7 + x) * 4, *b = back + (y * 7 + x) * 4;
        assert_memory_equal(a, b, 3);
        assert_int_equal(b[3], 255);
      }
    free(back);
  }
  static char bytes[4096];
  const long n = file_size(path, bytes, sizeof bytes);
  assert_non_null(find(bytes, (size_t)n, "tEXtScenario\0demo", 17));
  assert_null(find(bytes, (size_t)n, "tIME", 4));  /* nothing time-of-day dependent */
}


/* A frame-like picture, bottom-up RGBA: flat fills, a gradient band, thin diagonal lines and a
 * noisy patch, so that every filter and both compression passes have something to do. */
static uint8_t *scene_like(int w, int h)
{
  uint8_t *p = malloc((size_t)w * h * 4);
  unsigned rng = 12345;
  for (int y = 0; y < h; y++)
    for (int x = 0; x < w; x++) {
      uint8_t *q = p + ((size_t)y * w + x) * 4;
      uint8_t r = 0x5d, g = 0x7b, b = 0x48;               /* grass */
      if (x > w / 3 && x < 2 * w / 3)
        r = 0x3b, g = 0x3d, b = 0x40;                     /* runway */
      if (y < h / 8)
        r = g = b = (uint8_t)(x * 255 / w);               /* gradient */
      if ((x + 2 * y) % 97 < 2)
        r = g = b = 0xef;                                 /* lines */
      if (x < w / 8 && y > h / 2) {
        rng = rng * 1103515245u + 12345u;
        r = (uint8_t)(rng >> 16), g = (uint8_t)(rng >> 8), b = (uint8_t)(rng >> 24);
      }
      q[0] = r, q[1] = g, q[2] = b, q[3] = (uint8_t)(x ^ y); /* alpha is dropped */
    }
  return p;
}

static long read_all(const char *path, uint8_t **data)
{
  FILE *f = fopen(path, "rb");
  fseek(f, 0, SEEK_END);
  const long n = ftell(f);
  fseek(f, 0, SEEK_SET);
  *data = malloc((size_t)n);
  assert_int_equal(fread(*data, 1, (size_t)n, f), (size_t)n);
  fclose(f);
  return n;
}

static uint32_t crc32_png(const uint8_t *p, size_t n)
{
  uint32_t c = 0xffffffffu;
  for (size_t i = 0; i < n; i++) {
    c ^= p[i];
    for (int k = 0; k < 8; k++)
      c = c & 1 ? 0xedb88320u ^ (c >> 1) : c >> 1;
  }
  return c ^ 0xffffffffu;
}

static uint32_t be32(const uint8_t *p) { return (uint32_t)p[0] << 24 | (uint32_t)p[1] << 16 | (uint32_t)p[2] << 8 | p[3]; }

/* The chunk types of a PNG file in order, checking each CRC; returns their count. */
static int chunks(const uint8_t *d, long n, char types[][5], int max)
{
  static const uint8_t sig[8] = { 0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n' };
  assert_memory_equal(d, sig, 8);
  int k = 0;
  for (long off = 8; off < n; k++) {
    assert_true(off + 12 <= n && k < max);
    const uint32_t len = be32(d + off);
    assert_true(off + 12 + (long)len <= n);
    memcpy(types[k], d + off + 4, 4);
    types[k][4] = 0;
    assert_int_equal(be32(d + off + 8 + len), crc32_png(d + off + 4, len + 4));
    off += 12 + (long)len;
  }
  return k;
}


static int paeth_pred(int a, int b, int c)
{
  const int p = a + b - c, pa = abs(p - a), pb = abs(p - b), pc = abs(p - c);
  return pa <= pb && pa <= pc ? a : pb <= pc ? b : c;
}

/* Bottom-up RGBA whose rows (top first) cycle: noise, then four rows that the PNG filters Sub, Up,
 * Average and Paeth turn into zeros, so that adaptive filtering uses every filter type. */
static uint8_t *filter_torture(int w, int h)
{
  const size_t n = 3 * (size_t)w;
  uint8_t *rgb = malloc(n * (size_t)h), *p = malloc((size_t)w * h * 4);
  unsigned rng = 777;
  for (int y = 0; y < h; y++) {
    uint8_t *r = rgb + (size_t)y * n;
    const uint8_t *u = y > 0 ? r - n : NULL;
    const int kind = y % 5 == 0 || !u ? 0 : y % 5;
    for (size_t i = 0; i < n; i++) {
      rng = rng * 1103515245u + 12345u;
      const int a = i >= 3 ? r[i - 3] : 0, b = u ? u[i] : 0, c = i >= 3 && u ? u[i - 3] : 0;
      const int noise = (int)(rng >> 16) & 255;
      r[i] = (uint8_t)(kind == 0 || i < 3 ? noise : kind == 1 ? a : kind == 2 ? b : kind == 3 ? (a + b) >> 1
                                                                                       : paeth_pred(a, b, c));
    }
  }
  for (int y = 0; y < h; y++)
    for (int x = 0; x < w; x++) {
      uint8_t *q = p + ((size_t)(h - 1 - y) * w + x) * 4;
      memcpy(q, rgb + (size_t)y * n + 3 * (size_t)x, 3);
      q[3] = 0;
    }
  free(rgb);
  return p;
}

/* Decodes path and compares it with the bottom-up RGBA source. */
static void assert_same_pixels(const char *path, const uint8_t *src, int w, int h)
{
  char err[600];
  uint8_t *back;
  int bw, bh;
  assert_int_equal(tso_png_read(path, &back, &bw, &bh, err, sizeof err), 0);
  assert_int_equal(bw, w);
  assert_int_equal(bh, h);
  for (int y = 0; y < h; y++)
    for (int x = 0; x < w; x++) {
      const uint8_t *a = src + ((size_t)(h - 1 - y) * w + x) * 4, *b = back + ((size_t)y * w + x) * 4;
      assert_memory_equal(a, b, 3);
    }
  free(back);
}

static void every_level_and_filter_round_trips(void **st)
{
  (void)st;
  enum { W = 97, H = 64 };
  uint8_t *pics[2] = { scene_like(W, H), filter_torture(W, H) };
  char path[600], err[600];
  snprintf(path, sizeof path, "%s/rt.png", tt_tmpdir());
  for (int k = 0; k < 2; k++)
    for (int level = 0; level <= 9; level++) {
      assert_int_equal(tso_png_write(path, pics[k], W, H, level, NULL, 0, err, sizeof err), 0);
      assert_same_pixels(path, pics[k], W, H);
    }
  free(pics[0]);
  free(pics[1]);
}

/* From level 6 the filtered stream is kept when it is the smaller. Each row here is the row above
 * plus one (bytewise), the first being noise: unfiltered, nothing repeats; with the Up filter
 * every row but the first is ones. */
static void high_levels_keep_the_smaller_stream(void **st)
{
  (void)st;
  enum { W = 160, H = 120 };
  uint8_t *pic = malloc((size_t)W * H * 4);
  unsigned rng = 99;
  for (int x = 0; x < W * 4; x++) {
    rng = rng * 1103515245u + 12345u;
    pic[(size_t)(H - 1) * W * 4 + x] = (uint8_t)(rng >> 16); /* the top row: noise */
  }
  for (int y = H - 2; y >= 0; y--)
    for (int x = 0; x < W * 4; x++)
      pic[(size_t)y * W * 4 + x] = (uint8_t)(pic[(size_t)(y + 1) * W * 4 + x] + 1);
  char path[600], err[600];
  snprintf(path, sizeof path, "%s/best.png", tt_tmpdir());
  long size[10];
  for (int level = 5; level <= 9; level++) {
    assert_int_equal(tso_png_write(path, pic, W, H, level, NULL, 0, err, sizeof err), 0);
    assert_same_pixels(path, pic, W, H);
    uint8_t *d;
    size[level] = read_all(path, &d);
    free(d);
  }
  assert_true(size[5] > (long)W * H * 3 * 9 / 10); /* no match for the unfiltered rows */
  for (int level = 6; level <= 9; level++)
    assert_true(size[level] < size[5] / 10);
  free(pic);
}


/* Noise does not compress: every level still writes it (stored blocks within the bound). */
static void noise_round_trips_at_every_level(void **st)
{
  (void)st;
  enum { W = 211, H = 97 };
  uint8_t *pic = malloc((size_t)W * H * 4);
  unsigned rng = 4242;
  for (size_t i = 0; i < (size_t)W * H * 4; i++) {
    rng = rng * 1103515245u + 12345u;
    pic[i] = (uint8_t)(rng >> 16);
  }
  char path[600], err[600];
  snprintf(path, sizeof path, "%s/noise.png", tt_tmpdir());
  for (int level = 0; level <= 9; level++) {
    assert_int_equal(tso_png_write(path, pic, W, H, level, NULL, 0, err, sizeof err), 0);
    assert_same_pixels(path, pic, W, H);
  }
  free(pic);
}

static void chunks_in_order_with_valid_crcs(void **st)
{
  (void)st;
  enum { W = 700, H = 600 };            /* stored, the IDAT data is 1.26 MB: two IDAT chunks */
  uint8_t *pic = scene_like(W, H);
  char path[600], err[600], types[16][5];
  snprintf(path, sizeof path, "%s/big.png", tt_tmpdir());
  const tso_png_text text[] = { { "Software", "taxisim" } };
  for (int level = 0; level <= 9; level += 9) {
    assert_int_equal(tso_png_write(path, pic, W, H, level, text, 1, err, sizeof err), 0);
    uint8_t *d;
    const long n = read_all(path, &d);
    const int k = chunks(d, n, types, 16);
    assert_string_equal(types[0], "IHDR");
    assert_string_equal(types[1], "tEXt");
    assert_string_equal(types[k - 1], "IEND");
    int idat = 0;
    for (int i = 2; i < k - 1; i++) {
      assert_string_equal(types[i], "IDAT");
      idat++;
    }
    if (level == 0) {
      assert_int_equal(idat, 2);
      assert_true(n > (long)H * (3 * W + 1)); /* stored: every scanline byte is there */
    } else {
      assert_int_equal(idat, 1);
    }
    assert_int_equal(d[8 + 8 + 9], 2);       /* IHDR colour type: RGB */
    free(d);
  }
  free(pic);
}

static void encoder_reuse_gives_the_same_bytes(void **st)
{
  (void)st;
  uint8_t *big = scene_like(300, 200), *small = scene_like(7, 5);
  char a[600], b[600], err[600];
  snprintf(a, sizeof a, "%s/once.png", tt_tmpdir());
  snprintf(b, sizeof b, "%s/reused.png", tt_tmpdir());
  static const int levels[] = { 0, 1, 5, 6, 9 };
  for (size_t li = 0; li < sizeof levels / sizeof *levels; li++) {
    tso_png_encoder *e = tso_png_encoder_create(levels[li]);
    assert_non_null(e);
    const uint8_t *seq[3] = { small, big, small }; /* grows, then shrinks */
    const int ws[3] = { 7, 300, 7 }, hs[3] = { 5, 200, 5 };
    for (int i = 0; i < 3; i++) {
      assert_int_equal(tso_png_write(a, seq[i], ws[i], hs[i], levels[li], NULL, 0, err, sizeof err), 0);
      assert_int_equal(tso_png_encode(e, b, seq[i], ws[i], hs[i], NULL, 0, err, sizeof err), 0);
      uint8_t *da, *db;
      const long na = read_all(a, &da), nb = read_all(b, &db);
      assert_int_equal(na, nb);
      assert_memory_equal(da, db, (size_t)na);
      free(da);
      free(db);
    }
    tso_png_encoder_free(e);
  }
  free(big);
  free(small);
}

static void levels_run_from_stored_to_small(void **st)
{
  (void)st;
  enum { W = 320, H = 180 };
  uint8_t *pic = scene_like(W, H);
  char path[600], err[600];
  snprintf(path, sizeof path, "%s/lv.png", tt_tmpdir());
  long size[10];
  for (int level = 0; level <= 9; level++) {
    assert_int_equal(tso_png_write(path, pic, W, H, level, NULL, 0, err, sizeof err), 0);
    uint8_t *d;
    size[level] = read_all(path, &d);
    free(d);
  }
  assert_true(size[0] > (long)H * (3 * W + 1));
  assert_true(size[1] < size[0] / 4);
  for (int level = 2; level <= 9; level++) /* each no larger than the fastest; 9 the smallest */
    assert_true(size[level] <= size[1]);
  for (int level = 0; level < 9; level++)
    assert_true(size[9] <= size[level]);
  free(pic);
}

static void same_pixels_same_bytes(void **st)
{
  (void)st;
  fill();
  char a[600], b[600], err[600];
  snprintf(a, sizeof a, "%s/x.png", tt_tmpdir());
  snprintf(b, sizeof b, "%s/y.png", tt_tmpdir());
  assert_int_equal(tso_png_write(a, img, 7, 5, 1, NULL, 0, err, sizeof err), 0);
  assert_int_equal(tso_png_write(b, img, 7, 5, 1, NULL, 0, err, sizeof err), 0);
  static char ba[4096], bb[4096];
  const long na = file_size(a, ba, sizeof ba), nb = file_size(b, bb, sizeof bb);
  assert_int_equal(na, nb);
  assert_memory_equal(ba, bb, (size_t)na);
}

static void errors_name_the_file(void **st)
{
  (void)st;
  char err[600];
  uint8_t *p;
  int w, h;
  assert_int_equal(tso_png_write("/nonexistent/a.png", img, 7, 5, 1, NULL, 0, err, sizeof err), -1);
  assert_non_null(strstr(err, "/nonexistent/a.png: cannot create"));
  assert_int_equal(tso_png_read(tt_write("not.png", "hello"), &p, &w, &h, err, sizeof err), -1);
  assert_non_null(strstr(err, "not.png"));
}

/* Level 4 against the encoder taxisim had before (libpng's zlib at level 1, unfiltered rows), for
 * users who need files no larger than before: no larger on real rendered frames (level 2 was,
 * until the title cards' text grew: +0.9 % on the 640x360 one), the layout goldens at 640x360, 1280x720 and 1920x1080 in
 * three views. Both streams are of the same unfiltered scanlines, so the sizes compare the two
 * deflaters alone; the PNG's own chunks are the same either way. */
static void level_4_no_larger_than_zlib_on_rendered_frames(void **st)
{
  (void)st;
  static const char *const views[] = { "follow", "overview", "compare" };
  static const char *const sizes[] = { "640x360", "1280x720", "1920x1080" };
  static const char *const times[] = { "t00", "t10", "t25" };
  int frames = 0;
  for (int v = 0; v < 3; v++)
    for (int s = 0; s < 3; s++)
      for (int t = 0; t < 3; t++) {
        char rel[200], err[600], out[600];
        snprintf(rel, sizeof rel, "tests/golden/layout/%s_%s_%s.png", views[v], sizes[s], times[t]);
        uint8_t *rgba;
        int w, h;
        if (tso_png_read(tt_source(rel), &rgba, &w, &h, err, sizeof err) != 0)
          continue; /* not every view has every time */
        /* the bytes of level 4 */
        snprintf(out, sizeof out, "%s/default.png", tt_tmpdir());
        assert_int_equal(tso_png_write_topdown(out, rgba, w, h, 4, err, sizeof err), 0);
        uint8_t *d;
        const long ours = read_all(out, &d);
        free(d);
        /* zlib level 1 on the same unfiltered scanlines, plus the PNG's fixed bytes: signature 8,
         * IHDR 25, IEND 12, and 12 per IDAT chunk of at most 1 MiB */
        const size_t row = 3 * (size_t)w, n = (size_t)h * (row + 1);
        uint8_t *raw = malloc(n);
        for (int y = 0; y < h; y++) {
          raw[(size_t)y * (row + 1)] = 0;
          for (int x = 0; x < w; x++)
            memcpy(raw + (size_t)y * (row + 1) + 1 + 3 * (size_t)x, rgba + ((size_t)y * (size_t)w + (size_t)x) * 4, 3);
        }
        uLongf zn = compressBound((uLong)n);
        uint8_t *z = malloc(zn);
        assert_int_equal(compress2(z, &zn, raw, (uLong)n, 1), Z_OK);
        const long zlib_png = (long)zn + 8 + 25 + 12 + 12 * (long)((zn + (1u << 20) - 1) >> 20);
        if (getenv("TT_PNG_SIZES"))
          printf("%s %ld %ld %+.1f%%\n", rel, ours, zlib_png, 100.0 * ours / zlib_png - 100);
        else if (ours > zlib_png)
          fail_msg("%s: level %d writes %ld bytes, zlib's level 1 %ld", rel, 4, ours, zlib_png);
        free(z);
        free(raw);
        free(rgba);
        frames++;
      }
  assert_true(frames >= 12);
}

int main(void)
{
  const struct CMUnitTest tests[] = {
    cmocka_unit_test(round_trip_flips_rows_and_drops_alpha),
    cmocka_unit_test(same_pixels_same_bytes),
    cmocka_unit_test(every_level_and_filter_round_trips),
    cmocka_unit_test(high_levels_keep_the_smaller_stream),
    cmocka_unit_test(noise_round_trips_at_every_level),
    cmocka_unit_test(chunks_in_order_with_valid_crcs),
    cmocka_unit_test(encoder_reuse_gives_the_same_bytes),
    cmocka_unit_test(levels_run_from_stored_to_small),
    cmocka_unit_test(errors_name_the_file),
    cmocka_unit_test(level_4_no_larger_than_zlib_on_rendered_frames),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}

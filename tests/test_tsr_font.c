#include "tt.h"

#include <string.h>

#include "tsr_font.h"
#include "tsv_scene.h"

static void dejavu_mono_atlas(void **st)
{
  (void)st;
  tsr_font f;
  char err[300];
  if (tsr_font_load(&f, "DejaVu Sans Mono", 20, TSR_COVER_TEXT, err, sizeof err) != 0)
    fail_msg("%s", err);
  assert_non_null(strstr(f.file, "DejaVuSansMono"));
  /* monospace: every printable glyph advances by 0.602 em (the scene layer relies on it) */
  for (unsigned c = 32; c < 127; c++)
    assert_near(tsr_font_glyph(&f, c)->advance, 0.6021 * 20, 0.6);
  assert_true(tsr_font_glyph(&f, 'M')->w > 0 && tsr_font_glyph(&f, 'M')->h > 0);
  assert_true(tsr_font_glyph(&f, 0xb0)->w > 0);                            /* the degree sign */
  assert_true(tsr_font_glyph(&f, 'g')->top < tsr_font_glyph(&f, 'g')->h);  /* a descender */
  /* what captions use beyond Latin-1: each its own glyph, of the same monospace advance */
  static const unsigned wanted[] = { 0xdc /* U umlaut */, 0x3c8 /* psi */, 0x3b4 /* delta */, 0x3b1 /* alpha */,
                                     0x2192 /* right arrow */, 0x2026 /* ellipsis */, 0x2264 /* <= */,
                                     0x436 /* Cyrillic zhe */ };
  const tsr_glyph *repl = tsr_font_glyph(&f, 0xfffd);
  for (size_t i = 0; i < sizeof wanted / sizeof wanted[0]; i++) {
    const tsr_glyph *g = tsr_font_glyph(&f, wanted[i]);
    assert_true(g != repl && g->w > 0);
    assert_near(g->advance, 0.6021 * 20, 0.6);
  }
  assert_ptr_not_equal(tsr_font_glyph(&f, 0x3c8), tsr_font_glyph(&f, 0x3b4));
  /* outside the ranges (an emoji): the replacement glyph, never nothing */
  assert_ptr_equal(tsr_font_glyph(&f, 0x1f600), repl);
  assert_true(repl->w > 0);
  tsr_font_free(&f);
}

/* the scene measures a line as TSV_MONO_ADVANCE em a character: the atlas's advance must be that at
 * every em size a frame uses (9, 17, 26, 51 px at 640x360 .. 3840x2160), not rounded to whole pixels
 * (16 px at 26, 2 % more: the compare legend's values ran past its panel at 1920x1080) */
static void advance_is_the_scene_measure_at_every_size(void **st)
{
  (void)st;
  for (int px = 7; px <= 64; px++) {
    tsr_font f;
    char err[300];
    if (tsr_font_load(&f, "DejaVu Sans Mono", px, TSR_COVER_LATIN, err, sizeof err) != 0)
      fail_msg("%s", err);
    for (unsigned c = 32; c < 127; c++) {
      const double a = tsr_font_glyph(&f, c)->advance;
      if (a > TSV_MONO_ADVANCE * px + 1e-3 || a < TSV_MONO_ADVANCE * px - 0.01)
        fail_msg("'%c' at %d px advances %.3f px, the scene measures %.3f", (int)c, px, a, TSV_MONO_ADVANCE * px);
    }
    tsr_font_free(&f);
  }
}

static void missing_family_says_what_to_install(void **st)
{
  (void)st;
  tsr_font f;
  char err[300];
  assert_int_equal(tsr_font_load(&f, "No Such Font Family", 20, TSR_COVER_TEXT, err, sizeof err), -1);
  assert_non_null(strstr(err, "install fonts-dejavu-core"));
}

int main(void)
{
  const struct CMUnitTest tests[] = {
    cmocka_unit_test(dejavu_mono_atlas),
    cmocka_unit_test(advance_is_the_scene_measure_at_every_size),
    cmocka_unit_test(missing_family_says_what_to_install),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}

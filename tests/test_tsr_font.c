#include "tt.h"

#include <string.h>

#include "tsr_font.h"

static void dejavu_mono_atlas(void **st)
{
  (void)st;
  tsr_font f;
  char err[300];
  if (tsr_font_load(&f, "DejaVu Sans Mono", 20, err, sizeof err) != 0)
    fail_msg("%s", err);
  assert_non_null(strstr(f.file, "DejaVuSansMono"));
  /* monospace: every printable glyph advances by 0.602 em (the scene layer relies on it) */
  for (int c = 32; c < 127; c++)
    assert_near(f.g[c].advance, 0.6021 * 20, 0.6);
  assert_true(f.g['M'].w > 0 && f.g['M'].h > 0);
  assert_true(f.g[0xb0].w > 0);          /* the degree sign */
  assert_true(f.g['g'].top < f.g['g'].h); /* a descender reaches below the baseline */
  tsr_font_free(&f);
}

static void missing_family_says_what_to_install(void **st)
{
  (void)st;
  tsr_font f;
  char err[300];
  assert_int_equal(tsr_font_load(&f, "No Such Font Family", 20, err, sizeof err), -1);
  assert_non_null(strstr(err, "install fonts-dejavu-core"));
}

int main(void)
{
  const struct CMUnitTest tests[] = {
    cmocka_unit_test(dejavu_mono_atlas),
    cmocka_unit_test(missing_family_says_what_to_install),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}

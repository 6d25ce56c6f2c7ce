#include "tt.h"

#include <stdlib.h>
#include <string.h>

#include "ts_utf8.h"

static void decodes_one_to_four_byte_sequences(void **st)
{
  (void)st;
  /* "A" U+0041, "é" U+00E9, "→" U+2192, "𝛿" U+1D6FF (RFC 3629 table) */
  const char *s = "A\xc3\xa9\xe2\x86\x92\xf0\x9d\x9b\xbf";
  const char *p = s;
  int bad = 0;
  assert_int_equal(ts_utf8_next(&p, &bad), 0x41);
  assert_int_equal(p - s, 1);
  assert_int_equal(ts_utf8_next(&p, &bad), 0xe9);
  assert_int_equal(p - s, 3);
  assert_int_equal(ts_utf8_next(&p, &bad), 0x2192);
  assert_int_equal(p - s, 6);
  assert_int_equal(ts_utf8_next(&p, &bad), 0x1d6ff);
  assert_int_equal(p - s, 10);
  assert_int_equal(bad, 0);
  assert_int_equal(ts_utf8_chars(s), 4);
  assert_int_equal(ts_utf8_chars(""), 0);
}

/* Latin-1 "é" alone, a cut sequence, an overlong "/", a surrogate and a code point past U+10FFFF:
 * each byte stands for itself and is reported, never skipped with the bytes after it */
static void invalid_bytes_stand_for_themselves(void **st)
{
  (void)st;
  static const struct {
    const char *s;
    unsigned first;
  } cases[] = {
    { "\xe9t\xe9", 0xe9 }, { "\xe2\x86", 0xe2 }, { "\xc0\xaf", 0xc0 }, { "\xed\xa0\x80", 0xed }, { "\xf4\x90\x80\x80", 0xf4 },
  };
  for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
    const char *p = cases[i].s;
    int bad = 0;
    assert_int_equal(ts_utf8_next(&p, &bad), cases[i].first);
    assert_int_equal(bad, 1);
    assert_ptr_equal(p, cases[i].s + 1);
    assert_int_equal(ts_utf8_invalid_at(cases[i].s, strlen(cases[i].s)), 0);
  }
  assert_int_equal(ts_utf8_chars("\xe9t\xe9"), 3);
}

static void first_invalid_byte_is_found(void **st)
{
  (void)st;
  const char ok[] = "caption = \xce\xb4 10\xc2\xb0 \xe2\x86\x92 ok\n";
  assert_int_equal(ts_utf8_invalid_at(ok, strlen(ok)), -1);
  const char latin1[] = "caption = caf\xe9\n";
  assert_int_equal(ts_utf8_invalid_at(latin1, strlen(latin1)), 13);
  /* a sequence cut by the end of the buffer is invalid, even if the bytes after it would finish it */
  const char cut[] = "ab\xe2\x86\x92";
  assert_int_equal(ts_utf8_invalid_at(cut, 4), 2);
  assert_int_equal(ts_utf8_invalid_at(cut, 5), -1);
  /* a lead byte last in an unterminated buffer: found without reading past the buffer (the fuzzer's
   * heap overflow; AddressSanitizer catches a read past the exact-size copy) */
  char *exact = malloc(3);
  assert_non_null(exact);
  memcpy(exact, "w \xec", 3);
  assert_int_equal(ts_utf8_invalid_at(exact, 3), 2);
  free(exact);
}

int main(void)
{
  const struct CMUnitTest tests[] = {
    cmocka_unit_test(decodes_one_to_four_byte_sequences),
    cmocka_unit_test(invalid_bytes_stand_for_themselves),
    cmocka_unit_test(first_invalid_byte_is_found),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}

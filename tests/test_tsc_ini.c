#include "tt.h"

#include <stdio.h>
#include <string.h>

#include "ts_alloc.h"
#include "tsc_ini.h"

static int load(const char *content, tsc_ini *ini, tsc_error *err)
{
  return tsc_ini_load(ini, tt_write("t.ini", content), err);
}

static void entries_carry_lines(void **st)
{
  (void)st;
  tsc_ini ini;
  tsc_error err;
  assert_int_equal(load("; comment\n[a]\nx = 1\n\n[b]\n# c\ny = two words ; inline\n", &ini, &err), 0);
  tsc_entry *x = tsc_ini_find(&ini, "a", "x");
  tsc_entry *y = tsc_ini_find(&ini, "b", "y");
  assert_non_null(x);
  assert_non_null(y);
  assert_int_equal(x->line, 3);
  assert_int_equal(y->line, 7);
  assert_string_equal(y->value, "two words");
  assert_int_equal(tsc_ini_section_line(&ini, "b"), 5);
  assert_null(tsc_ini_find(&ini, "a", "y"));
  tsc_ini_free(&ini);
}

static void continuation_lines_join(void **st)
{
  (void)st;
  tsc_ini ini;
  tsc_error err;
  assert_int_equal(load("[c]\ns = 0:0, 1:2,\n    3:4, 5:6\nz = 1\n", &ini, &err), 0);
  assert_string_equal(tsc_ini_find(&ini, "c", "s")->value, "0:0, 1:2, 3:4, 5:6");
  assert_string_equal(tsc_ini_find(&ini, "c", "z")->value, "1");
  tsc_ini_free(&ini);
}

static void rejects(const char *content, const char *needle)
{
  tsc_ini ini;
  tsc_error err;
  assert_int_equal(load(content, &ini, &err), -1);
  if (!strstr(err.msg, needle))
    fail_msg("message '%s' lacks '%s'", err.msg, needle);
  assert_non_null(strstr(err.msg, "t.ini"));
  tsc_ini_free(&ini);
}

static void bad_files(void **st)
{
  (void)st;
  rejects("", "empty");
  rejects("  \n\n", "empty");
  rejects("\n", "the file is empty; expected INI sections ([scenario] ... in a scenario, [sweep] and [vary] in a sweep plan)");
  rejects("[a]\nx = 1\nx = 2\n", "t.ini:3: [a] x: given twice (first at line 2)");
  rejects("x = 1\n", "t.ini:1: key 'x' is outside any [section]");
  rejects("[a]\nthis line has no equals sign\n", "t.ini:2: cannot parse");
  rejects("[a\n", "t.ini:1: cannot parse");
  static char longline[400];
  memset(longline, 'x', sizeof longline);
  memcpy(longline, "[a]\nk = ", 8);
  longline[sizeof longline - 2] = '\n';
  longline[sizeof longline - 1] = '\0';
  rejects(longline, "t.ini:2: line longer than 199 bytes (a non-ASCII character takes 2 to 4)");
}

static void binary_garbage(void **st)
{
  (void)st;
  const char *path = tt_write("bin.ini", "");
  FILE *f = fopen(path, "wb");
  const unsigned char junk[] = { 0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n', 0, 0, 0, 13, 'I', 'H' };
  fwrite(junk, 1, sizeof junk, f);
  fclose(f);
  tsc_ini ini;
  tsc_error err;
  assert_int_equal(tsc_ini_load(&ini, path, &err), -1);
  assert_non_null(strstr(err.msg, "bin.ini:3: NUL byte"));
  tsc_ini_free(&ini);
}

/* a scenario saved as Latin-1 would draw its caption garbled: refused, naming the line and column */
static void text_must_be_utf8(void **st)
{
  (void)st;
  rejects("[scenario]\nname = x\ncaption = caf\xe9\n", "t.ini:3: byte 0xE9 (column 14) is not UTF-8; save the file as UTF-8");
  tsc_ini ini;
  tsc_error err;
  assert_int_equal(load("\xef\xbb\xbf[scenario]\ncaption = \xce\xb4 10\xc2\xb0 \xe2\x86\x92 ok\n", &ini, &err), 0);
  tsc_ini_free(&ini);
}

static void missing_file(void **st)
{
  (void)st;
  tsc_ini ini;
  tsc_error err;
  assert_int_equal(tsc_ini_load(&ini, "/nonexistent/x.ini", &err), -1);
  assert_string_equal(err.msg, "/nonexistent/x.ini: cannot open: No such file or directory");
  tsc_ini_free(&ini);
}

static void schema_names_the_allowed_keys(void **st)
{
  (void)st;
  static const char *const keys[] = { "mass", "cg", NULL };
  const tsc_schema schema[] = { { "aircraft", keys, NULL } };
  tsc_ini ini;
  tsc_error err;
  assert_int_equal(load("[aircraft]\nmass = 1\nmas = 2\n", &ini, &err), 0);
  assert_int_equal(tsc_ini_check_schema(&ini, schema, 1, &err), -1);
  assert_non_null(strstr(err.msg, "t.ini:3: [aircraft] mas: unknown key"));
  assert_non_null(strstr(err.msg, "mass, cg"));
  tsc_ini_free(&ini);
  assert_int_equal(load("[aircraft]\nmass = 1\n[wind]\n", &ini, &err), 0);
  assert_int_equal(tsc_ini_check_schema(&ini, schema, 1, &err), -1);
  assert_non_null(strstr(err.msg, "t.ini:3: unknown section [wind]; allowed: [aircraft]"));
  tsc_ini_free(&ini);
}

static void numbers_with_ranges(void **st)
{
  (void)st;
  tsc_ini ini;
  tsc_error err;
  double v = -1;
  assert_int_equal(load("[s]\nd = 0\ne = 5\n", &ini, &err), 0);
  const tsc_range r = { 0, 10, 1, "s", "duration" };
  assert_int_equal(tsc_ini_number(&ini, "s", "d", 1, r, &v, &err), -1);
  assert_non_null(strstr(err.msg, "t.ini:2: [s] d = 0: duration out of range; allowed more than 0 and at most 10 s"));
  assert_int_equal(tsc_ini_number(&ini, "s", "e", 1, r, &v, &err), 1);
  assert_near(v, 5, 0);
  assert_int_equal(tsc_ini_number(&ini, "s", "f", 0, r, &v, &err), 0);
  assert_int_equal(tsc_ini_number(&ini, "s", "f", 1, r, &v, &err), -1);
  assert_non_null(strstr(err.msg, "t.ini:1: [s] f: required key missing"));
  tsc_ini_free(&ini);
}

/* an override replaces a value or adds one (and its section); errors then name its file and line */
static void set_overrides_with_their_own_line(void **st)
{
  (void)st;
  tsc_ini ini;
  tsc_error err;
  double v = -1;
  assert_int_equal(load("[s]\nd = 5\n", &ini, &err), 0);
  const tsc_range r = { 0, 10, 1, "s", "duration" };
  assert_int_equal(tsc_ini_set(&ini, &(tsc_override){ "s", "d", "12", "plan.ini", 7 }, &err), 0);
  assert_int_equal(tsc_ini_set(&ini, &(tsc_override){ "u", "k", "3", "plan.ini", 9 }, &err), 0);
  assert_int_equal(tsc_ini_number(&ini, "s", "d", 1, r, &v, &err), -1);
  assert_non_null(strstr(err.msg, "plan.ini:7: [s] d = 12: duration out of range"));
  assert_int_equal(tsc_ini_number(&ini, "u", "k", 1, r, &v, &err), 1);
  assert_near(v, 3, 0);
  assert_int_equal(tsc_ini_section_line(&ini, "u"), 9);
  assert_int_equal(ini.count, 2);
  const tsc_schema schema[] = { { "s", (const char *const[]){ "d", NULL }, NULL } };
  assert_int_equal(tsc_ini_check_schema(&ini, schema, 1, &err), -1);  /* [u] is unknown */
  /* the override's file, line and key, not the file's path with the override's line */
  assert_non_null(strstr(err.msg, "plan.ini:9: [u] k: unknown section [u]; allowed: [s]"));
  tsc_ini_set(&ini, &(tsc_override){ "s", "x", "1", "plan.ini", 11 }, &err);
  const tsc_schema schema2[] = { { "s", (const char *const[]){ "d", NULL }, NULL }, { "u", NULL, NULL } };
  assert_int_equal(tsc_ini_check_schema(&ini, schema2, 2, &err), -1);
  assert_non_null(strstr(err.msg, "plan.ini:11: [s] x: unknown key"));
  tsc_ini_free(&ini);
}

/* an indented line continues only a schedule or a text: "type = a319\n  mass = 60000" once became
 * the type "a319 mass = 60000", and the error then named the wrong key and line */
static void indented_line_continues_only_multiline_keys(void **st)
{
  (void)st;
  static const char *const keys[] = { "type", "mass", "steering", NULL };
  static const char *const multi[] = { "steering", NULL };
  const tsc_schema schema[] = { { "aircraft", keys, multi } };
  tsc_ini ini;
  tsc_error err;
  assert_int_equal(load("[aircraft]\n; a comment\n\ntype = a319\n  mass = 60000\n", &ini, &err), 0);
  assert_int_equal(tsc_ini_check_schema(&ini, schema, 1, &err), -1);
  assert_non_null(strstr(err.msg, "t.ini:5: this indented line continues [aircraft] type (line 4), which takes a single "
                                  "value; remove the indentation"));
  tsc_ini_free(&ini);
  assert_int_equal(load("[aircraft]\nsteering = 0:0,\n   5:10\nmass = 1\n", &ini, &err), 0);
  assert_int_equal(tsc_ini_check_schema(&ini, schema, 1, &err), 0);
  tsc_ini_free(&ini);
}

static void repeated_section_is_refused(void **st)
{
  (void)st;
  tsc_ini ini;
  tsc_error err;
  assert_int_equal(load("[aircraft]\ntype = a319\n[controls]\nthrust = 1\n [aircraft]\nmass = 6\n", &ini, &err), -1);
  assert_non_null(strstr(err.msg, "t.ini:5: [aircraft] is given twice (first at line 1); give each section once"));
  tsc_ini_free(&ini);
}

/* the one whole-file reader (scenarios, airports, sweeps): its content NUL-terminated, its limit,
 * and why it failed */
static void whole_files_are_read_with_their_limit(void **st)
{
  (void)st;
  char err[600];
  size_t len = 0;
  tsc_read_status why;
  char *b = tsc_read_file(tt_write("five.txt", "12345"), 5, "test file", &len, &why, err, sizeof err);
  assert_non_null(b);
  assert_int_equal(why, TSC_READ_OK);
  assert_int_equal(len, 5);
  assert_string_equal(b, "12345");
  ts_free(b);
  assert_null(tsc_read_file(tt_write("six.txt", "123456"), 5, "test file", &len, &why, err, sizeof err));
  assert_int_equal(why, TSC_READ_TOO_BIG);
  assert_non_null(strstr(err, "six.txt: file larger than 5 bytes; is this a test file?"));
  assert_null(tsc_read_file("/nonexistent/x.ini", 5, "test file", &len, &why, err, sizeof err));
  assert_int_equal(why, TSC_READ_MISSING);
  assert_non_null(strstr(err, "/nonexistent/x.ini: cannot open: No such file or directory"));
  /* past the first buffer (1 MiB): read in steps to the end */
  static char big[(1 << 20) + 3000];
  memset(big, 'a', sizeof big - 1);
  big[sizeof big - 1] = '\0';
  b = tsc_read_file(tt_write("big.txt", big), 4u << 20, "test file", &len, &why, err, sizeof err);
  assert_non_null(b);
  assert_int_equal(len, sizeof big - 1);
  assert_int_equal(b[len], '\0');
  ts_free(b);
}

int main(void)
{
  const struct CMUnitTest tests[] = {
    cmocka_unit_test(whole_files_are_read_with_their_limit),
    cmocka_unit_test(entries_carry_lines),
    cmocka_unit_test(continuation_lines_join),
    cmocka_unit_test(bad_files),
    cmocka_unit_test(binary_garbage),
    cmocka_unit_test(text_must_be_utf8),
    cmocka_unit_test(missing_file),
    cmocka_unit_test(schema_names_the_allowed_keys),
    cmocka_unit_test(numbers_with_ranges),
    cmocka_unit_test(set_overrides_with_their_own_line),
    cmocka_unit_test(indented_line_continues_only_multiline_keys),
    cmocka_unit_test(repeated_section_is_refused),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}

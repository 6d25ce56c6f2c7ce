/* Options from a table: GNU forms, limits, choices, the messages, and help generated from it. */
#include "tt.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "cli_opts.h"

typedef struct vals {
  const char *out;
  double fps, n;
  int quiet, codec;
} vals;

static const char *const codecs[] = { "h264", "vp9", NULL };
#define V(m) offsetof(vals, m)
static const cli_option opts[] = {
  { "--output", 'o', CLI_PATH, "DIR", V(out), 0, 0, NULL, NULL, "output folder" },
  { "--fps", 0, CLI_NUMBER, "F", V(fps), 1, 240, NULL, "the frame rate", "frames per second" },
  { "--jobs", 'j', CLI_WHOLE, "N", V(n), 1, 16, NULL, "the job count", "parallel jobs\nsecond line" },
  { "--quiet", 'q', CLI_FLAG, NULL, V(quiet), 0, 0, NULL, NULL, "no progress" },
  { "--codec", 0, CLI_CHOICE, "NAME", V(codec), 0, 0, codecs, "codec", "h264 or vp9" },
};
static const cli_command cmd = { "demo", "FILE...", 1, 3, "Does a demo.", opts, 5, "Exit status: 0." };

static char errbuf[4096];

/* parses a NULL-terminated argument list with stderr captured in errbuf */
static int parse(vals *v, const char **ops, int *n, ...)
{
  char *argv[32];
  int argc = 0;
  argv[argc++] = "demo";
  va_list ap;
  va_start(ap, n);
  for (char *a; (a = va_arg(ap, char *));)
    argv[argc++] = a;
  va_end(ap);
  *v = (vals){ .fps = NAN, .n = NAN, .codec = -1 };
  fflush(stderr);
  FILE *saved = stderr;
  FILE *mem = fmemopen(errbuf, sizeof errbuf, "w");
  stderr = mem;
  const int rc = cli_parse(&cmd, argc, argv, v, ops, n);
  fflush(mem);
  stderr = saved;
  fclose(mem);
  return rc;
}

static void gnu_forms(void **st)
{
  (void)st;
  vals v;
  const char *ops[3];
  int n = 0;
  assert_int_equal(parse(&v, ops, &n, "a.ini", "--fps=2", "-j", "3", "-oout", "--codec", "vp9", "-q", "--", "--b.ini",
                         (char *)NULL), 0);
  assert_int_equal(n, 2);
  assert_string_equal(ops[0], "a.ini");
  assert_string_equal(ops[1], "--b.ini"); /* after --, an operand that looks like an option */
  assert_true(v.fps == 2 && v.n == 3 && v.quiet == 1 && v.codec == 1);
  assert_string_equal(v.out, "out");
  assert_int_equal(parse(&v, ops, &n, "--output", "-", "x", (char *)NULL), 0); /* "-" is a value and an operand */
  assert_string_equal(v.out, "-");
}

static void errors_say_what_is_wrong(void **st)
{
  (void)st;
  vals v;
  const char *ops[3];
  int n = 0;
  assert_int_equal(parse(&v, ops, &n, "a", "--fsp", "2", (char *)NULL), -1);
  assert_non_null(strstr(errbuf, "unknown option '--fsp'; did you mean '--fps'?"));
  assert_int_equal(parse(&v, ops, &n, "a", "--fps", "0", (char *)NULL), -1);
  assert_non_null(strstr(errbuf, "demo: --fps 0: the frame rate must be from 1 to 240"));
  assert_int_equal(parse(&v, ops, &n, "a", "-j", "2.5", (char *)NULL), -1);
  assert_non_null(strstr(errbuf, "-j 2.5") || strstr(errbuf, "--jobs 2.5"));
  assert_non_null(strstr(errbuf, "must be a whole number from 1 to 16"));
  assert_int_equal(parse(&v, ops, &n, "a", "--fps", "x", (char *)NULL), -1);
  assert_non_null(strstr(errbuf, "--fps x: not a number"));
  assert_int_equal(parse(&v, ops, &n, "a", "--codec", "hevc", (char *)NULL), -1);
  assert_non_null(strstr(errbuf, "--codec hevc: unknown codec; use h264 or vp9"));
  assert_int_equal(parse(&v, ops, &n, "a", "--quiet=yes", (char *)NULL), -1);
  assert_non_null(strstr(errbuf, "--quiet takes no value"));
  assert_int_equal(parse(&v, ops, &n, "a", "--fps", (char *)NULL), -1);
  assert_non_null(strstr(errbuf, "option '--fps' needs a value (F)"));
  assert_int_equal(parse(&v, ops, &n, (char *)NULL), -1);
  assert_non_null(strstr(errbuf, "usage: taxisim demo FILE..."));
  assert_int_equal(parse(&v, ops, &n, "a", "b", "c", "d", (char *)NULL), -1);
  assert_non_null(strstr(errbuf, "'d' is extra"));
  /* an empty path would name "/NAME" (a folder joined with a name) or nothing: refused, named */
  assert_int_equal(parse(&v, ops, &n, "a", "-o", "", (char *)NULL), -1);
  assert_non_null(strstr(errbuf, "demo: --output (-o) is empty; give a DIR"));
  assert_int_equal(parse(&v, ops, &n, "a", "--output=", (char *)NULL), -1);
  assert_non_null(strstr(errbuf, "--output (-o) is empty"));
}

static void help_comes_from_the_table(void **st)
{
  (void)st;
  char buf[4096] = "";
  FILE *f = fmemopen(buf, sizeof buf, "w");
  cli_help(&cmd, f);
  fclose(f);
  assert_non_null(strstr(buf, "usage: taxisim demo FILE... [options]"));
  for (size_t i = 0; i < sizeof opts / sizeof opts[0]; i++) {
    assert_non_null(strstr(buf, opts[i].name));
    char first[256]; /* the help's first line */
    snprintf(first, sizeof first, "%s", opts[i].help);
    first[strcspn(first, "\n")] = '\0';
    assert_non_null(strstr(buf, first));
  }
  assert_non_null(strstr(buf, "-o, --output DIR"));
  assert_non_null(strstr(buf, "\n                         second line\n")); /* continuation lines indented */
  assert_non_null(strstr(buf, "Exit status: 0."));
  vals v;
  const char *ops[3];
  int n;
  assert_ptr_equal(cli_find(&cmd, "-j"), &opts[2]);
  assert_ptr_equal(cli_find(&cmd, "fps"), &opts[1]);
  assert_null(cli_find(&cmd, "--nope"));
  (void)v; (void)ops; (void)n;
}

int main(void)
{
  const struct CMUnitTest tests[] = {
    cmocka_unit_test(gnu_forms),
    cmocka_unit_test(errors_say_what_is_wrong),
    cmocka_unit_test(help_comes_from_the_table),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}

#include "cli_opts.h"

#include <errno.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

static const cli_option *by_long(const cli_command *c, const char *name, size_t len)
{
  for (int i = 0; i < c->noptions; i++)
    if (strlen(c->options[i].name) == len && strncmp(c->options[i].name, name, len) == 0)
      return &c->options[i];
  return NULL;
}

static const cli_option *by_alias(const cli_command *c, char a)
{
  for (int i = 0; i < c->noptions; i++)
    if (a && c->options[i].alias == a)
      return &c->options[i];
  return NULL;
}

const cli_option *cli_find(const cli_command *c, const char *name)
{
  if (name[0] == '-' && name[1] != '-' && name[1] && !name[2])
    return by_alias(c, name[1]);
  char buf[64];
  snprintf(buf, sizeof buf, "%s%s", strncmp(name, "--", 2) == 0 ? "" : "--", name);
  return by_long(c, buf, strlen(buf));
}

/* Levenshtein distance, for "did you mean" */
static int distance(const char *a, const char *b)
{
  const size_t la = strlen(a), lb = strlen(b);
  if (la > 40 || lb > 40)
    return 99;
  int d[41][41];
  for (size_t i = 0; i <= la; i++)
    d[i][0] = (int)i;
  for (size_t j = 0; j <= lb; j++)
    d[0][j] = (int)j;
  for (size_t i = 1; i <= la; i++)
    for (size_t j = 1; j <= lb; j++) {
      const int sub = d[i - 1][j - 1] + (a[i - 1] != b[j - 1]);
      const int del = d[i - 1][j] + 1, ins = d[i][j - 1] + 1;
      d[i][j] = sub < del ? (sub < ins ? sub : ins) : (del < ins ? del : ins);
    }
  return d[la][lb];
}

static void unknown(const cli_command *c, const char *arg)
{
  const char *best = NULL;
  int bd = 3;
  char name[64];
  snprintf(name, sizeof name, "%.*s", (int)strcspn(arg, "="), arg);
  for (int i = 0; i < c->noptions; i++) {
    const int d = distance(name, c->options[i].name);
    if (d < bd) {
      bd = d;
      best = c->options[i].name;
    }
  }
  if (best)
    fprintf(stderr, "taxisim %s: unknown option '%s'; did you mean '%s'? (taxisim help %s)\n", c->name, name, best,
            c->name);
  else
    fprintf(stderr, "taxisim %s: unknown option '%s'; see 'taxisim help %s'\n", c->name, name, c->name);
}

static int set_value(const cli_command *c, const cli_option *o, const char *v, void *values)
{
  char *base = values;
  switch (o->kind) {
  case CLI_FLAG:
    *(int *)(base + o->offset) = 1;
    return 0;
  case CLI_PATH:
    if (!v[0]) {
      if (o->alias)
        fprintf(stderr, "taxisim %s: %s (-%c) is empty; give a %s\n", c->name, o->name, o->alias, o->arg);
      else
        fprintf(stderr, "taxisim %s: %s is empty; give a %s\n", c->name, o->name, o->arg);
      return -1;
    }
    /* fall through */
  case CLI_TEXT:
    *(const char **)(base + o->offset) = v;
    return 0;
  case CLI_CHOICE:
    for (int i = 0; o->choices[i]; i++)
      if (strcmp(v, o->choices[i]) == 0) {
        *(int *)(base + o->offset) = i;
        return 0;
      }
    fprintf(stderr, "taxisim %s: %s %s: unknown %s; use ", c->name, o->name, v, o->what);
    for (int i = 0; o->choices[i]; i++)
      fprintf(stderr, "%s%s", i == 0 ? "" : o->choices[i + 1] ? ", " : " or ", o->choices[i]);
    fprintf(stderr, "\n");
    return -1;
  case CLI_NUMBER:
  case CLI_WHOLE: {
    char *end = NULL;
    errno = 0;
    const double x = strtod(v, &end);
    if (end == v || *end != '\0' || errno == ERANGE || !isfinite(x)) {
      fprintf(stderr, "taxisim %s: %s %s: not a number\n", c->name, o->name, v);
      return -1;
    }
    if (x < o->lo || x > o->hi || (o->kind == CLI_WHOLE && x != floor(x))) {
      fprintf(stderr, "taxisim %s: %s %s: %s must be %sfrom %g to %g\n", c->name, o->name, v, o->what,
              o->kind == CLI_WHOLE ? "a whole number " : "", o->lo, o->hi);
      return -1;
    }
    *(double *)(base + o->offset) = x;
    return 0;
  }
  }
  return -1;
}

int cli_parse(const cli_command *c, int argc, char **argv, void *values, const char **operands, int *noperands)
{
  int n = 0, options_done = 0;
  for (int i = 1; i < argc; i++) {
    const char *a = argv[i];
    if (options_done || a[0] != '-' || a[1] == '\0') { /* "-" alone is an operand (standard output) */
      if (n == c->max_operands) {
        if (c->max_operands == 1)
          fprintf(stderr, "taxisim %s: one %s at a time ('%s' is extra)\n", c->name, c->operands, a);
        else
          fprintf(stderr, "taxisim %s: at most %d operands ('%s' is extra)\n", c->name, c->max_operands, a);
        return -1;
      }
      operands[n++] = a;
      continue;
    }
    if (strcmp(a, "--") == 0) {
      options_done = 1;
      continue;
    }
    if (strcmp(a, "-h") == 0 || strcmp(a, "--help") == 0) {
      cli_help(c, stdout);
      return 1;
    }
    const cli_option *o;
    const char *value = NULL;
    if (a[1] == '-') {
      const char *eq = strchr(a, '=');
      o = by_long(c, a, eq ? (size_t)(eq - a) : strlen(a));
      if (o && eq)
        value = eq + 1;
    } else {
      o = by_alias(c, a[1]);
      if (o && a[2])
        value = a + 2; /* -ovalue */
    }
    if (!o) {
      unknown(c, a);
      return -1;
    }
    if (o->kind == CLI_FLAG) {
      if (value) {
        fprintf(stderr, "taxisim %s: %s takes no value ('%s')\n", c->name, o->name, a);
        return -1;
      }
    } else if (!value) {
      if (i + 1 >= argc) {
        fprintf(stderr, "taxisim %s: option '%s' needs a value (%s)\n", c->name, o->name, o->arg ? o->arg : "");
        return -1;
      }
      value = argv[++i];
    }
    if (set_value(c, o, value, values) != 0)
      return -1;
  }
  if (n < c->min_operands) {
    fprintf(stderr, "usage: taxisim %s %s [options]; see 'taxisim help %s'\n", c->name, c->operands, c->name);
    return -1;
  }
  *noperands = n;
  return 0;
}

void cli_help(const cli_command *c, FILE *f)
{
  fprintf(f, "usage: taxisim %s %s [options]\n\n%s\n", c->name, c->operands, c->summary);
  if (c->noptions)
    fprintf(f, "\noptions:\n");
  for (int i = 0; i < c->noptions; i++) {
    const cli_option *o = &c->options[i];
    char head[64];
    if (o->alias)
      snprintf(head, sizeof head, "-%c, %s%s%s", o->alias, o->name, o->arg ? " " : "", o->arg ? o->arg : "");
    else
      snprintf(head, sizeof head, "    %s%s%s", o->name, o->arg ? " " : "", o->arg ? o->arg : "");
    /* the help line may run on over several lines: indent each */
    fprintf(f, "  %-22s", head);
    for (const char *p = o->help; *p;) {
      const size_t len = strcspn(p, "\n");
      fprintf(f, "%s%.*s\n", p == o->help ? (strlen(head) > 22 ? "\n                         " : " ") : "                         ",
              (int)len, p);
      p += len + (p[len] == '\n');
    }
  }
  if (c->details && c->details[0])
    fprintf(f, "\n%s\n", c->details);
}

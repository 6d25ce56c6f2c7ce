/* cli_opts.h: command-line options from a table, in the manner of git's parse-options: one entry
 * per option gives its name, kind, where its value goes, its limits and its help line, so that
 * parsing, limits and `taxisim help CMD` cannot drift apart. GNU conventions: --name value,
 * --name=value, -o value, -ovalue, and -- ends the options. */
#ifndef CLI_OPTS_H
#define CLI_OPTS_H

#include <stddef.h>
#include <stdio.h>

typedef enum cli_kind {
  CLI_FLAG,     /* int, set to 1 */
  CLI_TEXT,     /* const char *, the argument as given */
  CLI_PATH,     /* const char *, a file or folder name: never empty (it would name "/NAME" or nothing) */
  CLI_NUMBER,   /* double within lo..hi */
  CLI_WHOLE,    /* double, a whole number within lo..hi */
  CLI_CHOICE    /* int, the index of the argument among choices */
} cli_kind;

typedef struct cli_option {
  const char *name;            /* "--width" */
  char alias;                  /* 'o' for -o; 0 for none */
  cli_kind kind;
  const char *arg;             /* the value's placeholder in help: "W" */
  size_t offset;               /* of the value in the command's value struct */
  double lo, hi;               /* CLI_NUMBER, CLI_WHOLE */
  const char *const *choices;  /* CLI_CHOICE, NULL-terminated */
  const char *what;            /* for messages: "the number of parallel scenarios" */
  const char *help;            /* the help line */
} cli_option;

typedef struct cli_command {
  const char *name;            /* "run" */
  const char *operands;        /* "SCENARIO..." */
  int min_operands, max_operands;
  const char *summary;         /* what it does: the text after the usage line */
  const cli_option *options;
  int noptions;
  const char *details;         /* the text after the options */
} cli_command;

/* Parses argv[1..] (argv[0] is the command's name) into values (numbers start as NAN, texts as
 * NULL, choices as -1, flags as 0: the caller's initialisation) and the operands (at most
 * max_operands entries). Returns 0; 1 when -h/--help printed the help (exit 0); -1 after a
 * message on stderr (exit 2). */
int cli_parse(const cli_command *c, int argc, char **argv, void *values, const char **operands, int *noperands);

/* The help text generated from the table. */
void cli_help(const cli_command *c, FILE *f);

/* The option called name (with or without its dashes), or NULL: for messages. */
const cli_option *cli_find(const cli_command *c, const char *name);

#endif

/* taxisim: aircraft ground-dynamics simulator (Georgieva & Serbezov 3-DOF model, Airbus A319). */
#include <errno.h>
#include <signal.h>
#include <stdio.h>
#include <string.h>
#include <sys/stat.h>

#include <gsl/gsl_errno.h>

#include "cli.h"

#ifndef TAXISIM_VERSION
#define TAXISIM_VERSION "unknown"
#endif

static volatile sig_atomic_t g_signal; /* the one process-wide flag, set by the signal handler */

/* The first SIGINT/SIGTERM asks the run to stop cleanly; a second one ends the process at once
 * (a run blocked on a FIFO that nobody reads, say). */
static void on_signal(int sig)
{
  if (g_signal) {
    signal(sig, SIG_DFL);
    raise(sig);
  }
  g_signal = sig;
}

int cli_interrupted(void) { return (int)g_signal; }

void cli_install_signals(void)
{
  struct sigaction sa;
  memset(&sa, 0, sizeof sa);
  sa.sa_handler = on_signal;
  sa.sa_flags = SA_RESTART; /* encoder threads keep writing; the loops poll the flag */
  sigemptyset(&sa.sa_mask);
  sigaction(SIGINT, &sa, NULL);
  sigaction(SIGTERM, &sa, NULL);
  signal(SIGPIPE, SIG_IGN); /* a dead ffmpeg shows as EPIPE on write, not as our death */
}

int cli_check_folder(const char *cmd, const char *option, const char *dir)
{
  struct stat st;
  if (!dir || (stat(dir, &st) == 0 && S_ISDIR(st.st_mode)))
    return 0;
  fprintf(stderr, "taxisim %s: %s %s: %s\n", cmd, option, dir, errno == ENOENT ? "no such folder" : "not a folder");
  return -1;
}

int cli_check_output(const char *cmd, const char *label, const char *path, const cli_input *in, int n)
{
  struct stat out, st;
  if (!path || strcmp(path, "-") == 0 || stat(path, &out) != 0 || !(S_ISREG(out.st_mode) || S_ISDIR(out.st_mode)))
    return 0;
  for (int i = 0; i < n; i++) {
    if (!in[i].path || stat(in[i].path, &st) != 0 || st.st_dev != out.st_dev || st.st_ino != out.st_ino)
      continue;
    const int same_name = strcmp(path, in[i].path) == 0;
    fprintf(stderr, "taxisim %s: %s is %s being read%s%s%s; writing it would replace it: give another name\n", cmd,
            label, in[i].what, same_name ? "" : " (", same_name ? "" : in[i].path, same_name ? "" : ")");
    return -1;
  }
  return 0;
}

typedef struct command {
  const cli_command *spec;
  int (*run)(int argc, char **argv);
} command;

static const command commands[] = {
  { &cli_run_command, cli_run },
  { &cli_simulate_command, cli_simulate },
  { &cli_diff_command, cli_diff },
  { &cli_plot_command, cli_plot },
  { &cli_sweep_command, cli_sweep },
};
enum { NCOMMANDS = sizeof commands / sizeof commands[0] };

static void usage(FILE *f)
{
  fprintf(f, "usage: taxisim COMMAND [ARGS]\n"
             "\n"
             "Simulates an airliner on the ground (3-DOF model of Georgieva & Serbezov, ICMT 2017).\n"
             "\n"
             "commands:\n");
  for (int i = 0; i < NCOMMANDS; i++) {
    const cli_command *c = commands[i].spec;
    char head[64];
    snprintf(head, sizeof head, "%s %s", c->name, c->operands);
    fprintf(f, "  %-24s %.*s\n", head, (int)strcspn(c->summary, ":\n"), c->summary);
  }
  fprintf(f, "  %-24s %s\n", "help [COMMAND]", "this text, or a command's options");
  fprintf(f, "\noptions:\n  --version    print the version\n\n"
             "Exit status: 0 success, 1 runtime failure (diff: different), 2 bad usage or bad input.\n");
}

static const command *find(const char *name)
{
  for (int i = 0; i < NCOMMANDS; i++)
    if (strcmp(name, commands[i].spec->name) == 0)
      return &commands[i];
  return NULL;
}

static int help(int argc, char **argv)
{
  if (argc < 2) {
    usage(stdout);
    return CLI_OK;
  }
  if (argc > 2) {
    fprintf(stderr, "taxisim help: one command at a time ('%s' is extra)\n", argv[2]);
    return CLI_USAGE;
  }
  if (strcmp(argv[1], "help") == 0) {
    printf("usage: taxisim help [COMMAND]\n\nWithout a command: the commands. With one: its usage and every option.\n");
    return CLI_OK;
  }
  const command *c = find(argv[1]);
  if (c) {
    cli_help(c->spec, stdout);
    return CLI_OK;
  }
  fprintf(stderr, "taxisim help: unknown command '%s'; commands:", argv[1]);
  for (int i = 0; i < NCOMMANDS; i++)
    fprintf(stderr, " %s,", commands[i].spec->name);
  fprintf(stderr, " help\n");
  return CLI_USAGE;
}

int main(int argc, char **argv)
{
  gsl_set_error_handler_off(); /* GSL reports through return codes; never abort() the process */
  if (argc < 2) {
    usage(stderr);
    return CLI_USAGE;
  }
  const char *cmd = argv[1];
  if (strcmp(cmd, "--version") == 0 || strcmp(cmd, "version") == 0) {
    printf("taxisim %s\n", TAXISIM_VERSION);
    return CLI_OK;
  }
  if (strcmp(cmd, "help") == 0 || strcmp(cmd, "--help") == 0 || strcmp(cmd, "-h") == 0)
    return help(argc - 1, argv + 1);
  const command *c = find(cmd);
  if (c)
    return c->run(argc - 1, argv + 1);
  fprintf(stderr, "taxisim: unknown command '%s'; try 'taxisim help'\n", cmd);
  return CLI_USAGE;
}

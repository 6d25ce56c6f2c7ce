/* taxisim: aircraft ground-dynamics simulator (Georgieva & Serbezov 3-DOF model, Airbus A319). */
#include <signal.h>
#include <stdio.h>
#include <string.h>

#include <gsl/gsl_errno.h>

#include "cli.h"

#ifndef TAXISIM_VERSION
#define TAXISIM_VERSION "unknown"
#endif

static volatile sig_atomic_t g_signal; /* the one process-wide flag, set by the signal handler */

static void on_signal(int sig) { g_signal = sig; }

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

static void usage(FILE *f)
{
  fprintf(f,
          "usage: taxisim COMMAND [ARGS]\n"
          "\n"
          "Simulates an airliner on the ground (3-DOF model of Georgieva & Serbezov, ICMT 2017).\n"
          "\n"
          "commands:\n"
          "  run SCENARIO... [-o DIR] [--width W --height H --fps F]  simulate and render to PNG frames\n"
          "  simulate SCENARIO [-o FILE.csv] [--summary FILE.json]   trajectory as CSV\n"
          "  diff A B [--threshold T] [--max-diff-pixels N]          compare images, frame folders, videos\n"
          "  plot SCENARIO... -o DIR                                 figures like the paper's (PNG)\n"
          "  help [COMMAND]                                          this text, or a command's\n"
          "\n"
          "options:\n"
          "  --version    print the version\n"
          "\n"
          "Exit status: 0 success, 1 runtime failure (diff: different), 2 bad usage or bad input.\n");
}

typedef struct command {
  const char *name;
  int (*run)(int argc, char **argv);
  void (*help)(void);
} command;

static const command commands[] = {
  { "run", cli_run, cli_run_help },
  { "simulate", cli_simulate, cli_simulate_help },
  { "diff", cli_diff, cli_diff_help },
  { "plot", cli_plot, cli_plot_help },
};

static const command *find(const char *name)
{
  for (size_t i = 0; i < sizeof commands / sizeof commands[0]; i++)
    if (strcmp(name, commands[i].name) == 0)
      return &commands[i];
  return NULL;
}

static int help(int argc, char **argv)
{
  if (argc < 2) {
    usage(stdout);
    return CLI_OK;
  }
  const command *c = find(argv[1]);
  if (c) {
    c->help();
    return CLI_OK;
  }
  fprintf(stderr, "taxisim help: unknown command '%s'; commands: run, simulate, diff, plot, help\n", argv[1]);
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

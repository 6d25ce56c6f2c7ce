/* cli.h: taxisim subcommands. Exit status: 0 success, 1 runtime failure, 2 bad usage or input,
 * 128+N after signal N. Each command is its option table (cli_opts.h) and a run function. */
#ifndef CLI_H
#define CLI_H

#include "cli_opts.h"

enum { CLI_OK = 0, CLI_RUNTIME = 1, CLI_USAGE = 2 };

extern const cli_command cli_run_command, cli_simulate_command, cli_diff_command, cli_plot_command,
    cli_sweep_command;
int cli_run(int argc, char **argv);
int cli_simulate(int argc, char **argv);
int cli_diff(int argc, char **argv);
int cli_plot(int argc, char **argv);
int cli_sweep(int argc, char **argv);

/* Set by SIGINT/SIGTERM; long loops poll it and clean up. */
int cli_interrupted(void);
void cli_install_signals(void);

/* 0 when dir is an existing folder; else a message "taxisim CMD: --assets DIR: ..." and -1. */
int cli_check_folder(const char *cmd, const char *option, const char *dir);

/* A file or folder the command reads, and what it is for messages ("the scenario"). */
typedef struct cli_input {
  const char *path;
  const char *what;
} cli_input;

/* An output must not be one of the inputs: writing it would replace what is being read. 0 when
 * path (NULL and "-" are none) does not exist yet, is no regular file or folder (a FIFO or device
 * is written through), or is none of the n inputs, compared by device and inode (so a symlink, a
 * hard link or ./x is caught); else "taxisim CMD: LABEL is WHAT being read; ..." and -1 (exit 2).
 * label names the output as the user gave it: "-o self.ini". */
int cli_check_output(const char *cmd, const char *label, const char *path, const cli_input *in, int n);

#endif

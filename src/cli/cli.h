/* cli.h: taxisim subcommands. Exit status: 0 success, 1 runtime failure, 2 bad usage or input,
 * 128+N after signal N. */
#ifndef CLI_H
#define CLI_H

enum { CLI_OK = 0, CLI_RUNTIME = 1, CLI_USAGE = 2 };

int cli_simulate(int argc, char **argv);
void cli_simulate_help(void);
int cli_run(int argc, char **argv);
void cli_run_help(void);
int cli_diff(int argc, char **argv);
void cli_diff_help(void);
int cli_plot(int argc, char **argv);
void cli_plot_help(void);

/* Set by SIGINT/SIGTERM; long loops poll it and clean up. */
int cli_interrupted(void);
void cli_install_signals(void);

#endif

/* tso_spawn.h: starting a helper program (ffmpeg, ffprobe) safely: posix_spawn with an argument
 * vector (never a shell), the given descriptors as its stdin/stdout/stderr (-1: /dev/null), every
 * other descriptor closed in the child, default signal handling. */
#ifndef TSO_SPAWN_H
#define TSO_SPAWN_H

#include <stddef.h>
#include <sys/types.h>

/* Returns the child's pid, or -1 with "cannot start PROG: reason" in err. */
pid_t tso_spawn(char *const argv[], int in_fd, int out_fd, int err_fd, char *err, size_t cap);

/* The first executable `name` on PATH, or the value of environment variable `env` if set. */
int tso_spawn_find(const char *name, const char *env, char *out, size_t cap);

/* Waits for pid (retrying on EINTR); returns the wait status. */
int tso_spawn_wait(pid_t pid);

#endif

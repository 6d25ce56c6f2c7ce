/* tso_file.h: an output file that is never left half-written and never destroys what the name
 * points at.
 *
 * What the name is decides how it is written:
 *   - a regular file, or nothing yet: written under a temporary name in the same folder and
 *     renamed into place when complete (an existing file keeps its permission bits and stays
 *     whole until its replacement is);
 *   - a symbolic link: the same, in the folder of the file it finally points at; the link stays;
 *   - "-", /dev/stdout, /dev/stderr, /dev/fd/N: written through that descriptor;
 *   - a FIFO or a device (/dev/null, /dev/full, a terminal): written through, in place.
 * Temporaries are created with mode 0666 (or the old file's bits) and O_EXCL, so the kernel
 * applies the user's umask; the process umask is never touched (it is shared by all threads). */
#ifndef TSO_FILE_H
#define TSO_FILE_H

#include <stddef.h>
#include <stdio.h>

typedef struct tso_file {
  FILE *f;
  int through;          /* written in place (stream, pipe, device): there is no temporary */
  int is_stdout;        /* "-": standard output */
  int error;            /* errno of the failure reported by tso_file_commit, 0 if none */
  char path[4096];      /* the name as given, for messages */
  char final[4096];     /* the file the temporary is renamed onto (a symlink's target) */
  char tmp[4096];       /* temporary name while writing; empty when there is none */
} tso_file;

/* Opens path for writing as described above. Returns 0, or -1 with "PATH: reason" in err. */
int tso_file_open(tso_file *o, const char *path, char *err, size_t cap);

/* Flushes and closes; a temporary is synced and renamed into place. Returns 0, or -1 with
 * "PATH: write failed: reason" in err, o->error set and the temporary removed. A reader that
 * went away (a pipe) gives o->error == EPIPE. tso_file_finish then tso_file_publish. */
int tso_file_commit(tso_file *o, char *err, size_t cap);

/* The two halves of tso_file_commit, for outputs that must appear together (a command's CSV and
 * its summary): finish flushes, syncs and closes, so that a written-through file is complete and
 * a temporary is whole but still under its temporary name (tso_file_abort removes it); publish
 * renames it into place. Each returns 0, or -1 as tso_file_commit does. */
int tso_file_finish(tso_file *o, char *err, size_t cap);
int tso_file_publish(tso_file *o, char *err, size_t cap);

/* Commits n open files all or nothing: every one finished before any is renamed, so that a
 * failure on one (a full disk, a /dev/full written through) leaves every final name untouched
 * and every temporary removed. Only a rename failing after others succeeded (rename(2) within
 * one folder; it does not run out of space) could leave some renamed. Returns 0, or -1 with the
 * first failure in err. Each file is closed either way. */
int tso_file_commit_all(tso_file *const *files, int n, char *err, size_t cap);

/* Closes; a temporary is removed and the final name untouched. Safe to call twice. */
void tso_file_abort(tso_file *o);

/* The name to use in messages: the path, or "standard output" for "-". */
const char *tso_file_name(const tso_file *o);

#endif

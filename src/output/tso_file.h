/* tso_file.h: an output file written under a temporary name in the same directory and renamed
 * into place only when complete, so that a failure never leaves a truncated file under the final
 * name (and an existing file is kept until the new one is whole). "-" means standard output. */
#ifndef TSO_FILE_H
#define TSO_FILE_H

#include <stddef.h>
#include <stdio.h>

typedef struct tso_file {
  FILE *f;
  int is_stdout;
  char path[4096];      /* final name */
  char tmp[4096];       /* temporary name while writing */
} tso_file;

/* Opens a temporary file next to path. Returns 0, or -1 with "PATH: reason" in err. */
int tso_file_open(tso_file *o, const char *path, char *err, size_t cap);

/* Flushes, syncs, closes and renames into place. Returns 0, or -1 (temporary removed). */
int tso_file_commit(tso_file *o, char *err, size_t cap);

/* Closes and removes the temporary file; the final name is untouched. Safe to call twice. */
void tso_file_abort(tso_file *o);

#endif

/* tsc_ini.h: an INI file read whole, parsed with libinih, kept as (section, key, value, line)
 * entries so that later validation can name the line of every value.
 *
 * Beyond what inih checks, loading rejects: unreadable, empty or oversized files, NUL bytes,
 * lines longer than inih's limit, keys outside a section, keys given twice and sections given
 * twice. An indented line continues the previous value (joined with a space), for long schedules
 * and texts; the schema says which keys may continue (tsc_ini_check_schema). */
#ifndef TSC_INI_H
#define TSC_INI_H

#include <stddef.h>

#include "tsc_error.h"
#include "tsc_value.h"

#define TSC_INI_MAX_BYTES (1 << 20)
#define TSC_INI_MAX_LINE 199
#define TSC_INI_MAX_VALUE 16384

typedef struct tsc_entry {
  char section[64];
  char key[64];
  char *value;
  int line;
  int cont_line;   /* first indented line that continued the value, 0 if none */
  const char *file; /* the file the value came from when not ini->path (an override), else NULL */
} tsc_entry;

typedef struct tsc_section {
  char name[64];
  int line;
  const char *file; /* the file of the override that added it when not ini->path, else NULL */
} tsc_section;

typedef struct tsc_ini {
  const char *path;
  tsc_entry *entries;
  int count, cap;
  tsc_section *sections;
  int nsections, section_cap;
  int last_line;
} tsc_ini;

/* Why tsc_read_file failed. */
typedef enum tsc_read_status {
  TSC_READ_OK, TSC_READ_MISSING, TSC_READ_UNREADABLE, TSC_READ_NOMEM, TSC_READ_TOO_BIG
} tsc_read_status;

/* The whole of a file, NUL-terminated (ts_free it), at most max bytes, read without asking its size
 * (a FIFO works); *len gets its length. NULL on failure, with "PATH: cannot open: reason", "PATH:
 * cannot read: reason", "PATH: out of memory reading the file" or "PATH: file larger than MAX
 * bytes; is this a WHAT?" in err, and the reason in *status (may be NULL). */
char *tsc_read_file(const char *path, size_t max, const char *what, size_t *len, tsc_read_status *status, char *err,
                    size_t cap);

/* Reads and parses path. On failure fills err (naming the file) and returns -1; free anyway. */
int tsc_ini_load(tsc_ini *ini, const char *path, tsc_error *err);

/* Parses len bytes of text; `name` stands for the file in messages and must outlive ini. */
int tsc_ini_parse(tsc_ini *ini, const char *name, const char *buf, size_t len, tsc_error *err);
void tsc_ini_free(tsc_ini *ini);

/* The entry for section/key, or NULL. */
tsc_entry *tsc_ini_find(tsc_ini *ini, const char *section, const char *key);

/* Line of the section's header, or 0 if the section is absent. */
int tsc_ini_section_line(const tsc_ini *ini, const char *section);

/* A value given from outside the file (a sweep plan's [vary] line): section.key = value, and the
 * file and line that messages name. */
typedef struct tsc_override {
  const char *section, *key, *value;
  const char *file;   /* must outlive the ini; NULL: the ini's own path */
  int line;
} tsc_override;

/* Sets section/key to o->value as if the file held it at o->file:o->line: an existing entry's
 * value is replaced, else the entry (and its section, if absent) is added. The validation that
 * follows sees it like any other value and names o's file and line. Returns 0, or -1 (out of
 * memory, or a name too long) with err filled. */
int tsc_ini_set(tsc_ini *ini, const tsc_override *o, tsc_error *err);

/* The sections a file may have and the keys each may hold. */
typedef struct tsc_schema {
  const char *section;
  const char *const *keys;       /* NULL-terminated; NULL itself: any key (checked by the section's reader) */
  const char *const *multiline;  /* keys whose value may continue on indented lines (schedules, texts);
                                    NULL: none, unless `keys` is NULL too (free text, e.g. captions) */
} tsc_schema;

/* Every section and key must appear in schema (n entries), and only multi-line keys may have an
 * indented continuation. Reports the first offender in file order, with the allowed names. */
int tsc_ini_check_schema(const tsc_ini *ini, const tsc_schema *schema, int n, tsc_error *err);

/* Whether a section and key are in the schema (n entries), for a key named outside the file (a
 * sweep plan's [vary] line). Returns 0, or -1 with the reason and the allowed names in why:
 * "unknown section [x] (a typo?); allowed: [a], [b]" or "[a] k: unknown key (a typo?); keys of
 * [a]: ...". */
int tsc_schema_check_key(const tsc_schema *schema, int n, const char *section, const char *key, char *why,
                         size_t cap);

/* Error for a value: "PATH:LINE: [section] key = value: " followed by the formatted problem. */
int tsc_ini_fail(const tsc_ini *ini, const tsc_entry *e, tsc_error *err, const char *fmt, ...) TSC_PRINTF(4, 5);

/* Error for a missing required key, naming where the section is (or that it is missing). */
int tsc_ini_fail_missing(const tsc_ini *ini, const char *section, const char *key, const char *what,
                         tsc_error *err);

/* Looks up a number and checks its range. Returns 1 when found and valid, 0 when absent and not
 * required (*out untouched), -1 on error (err filled). */
int tsc_ini_number(tsc_ini *ini, const char *section, const char *key, int required, tsc_range range,
                   double *out, tsc_error *err);

/* Looks up a word among choices (NULL-terminated); *out is its index. Returns like tsc_ini_number. */
int tsc_ini_choice(tsc_ini *ini, const char *section, const char *key, int required,
                   const char *const *choices, const char *what, int *out, tsc_error *err);

#endif

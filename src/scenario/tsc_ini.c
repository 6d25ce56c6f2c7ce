#include "tsc_ini.h"

#include <errno.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <ini.h>

#include "ts_alloc.h"
#include "ts_utf8.h"

typedef struct reader {
  const char *buf;
  size_t len, pos;
  int line;          /* number of the line last handed to inih */
  int indented;      /* that line starts with white space (a continuation) */
  int too_long;      /* that line exceeds TSC_INI_MAX_LINE */
  tsc_ini *ini;
  int alloc_failed;
  int err_line;      /* first error found by the handler, 0 if none */
  tsc_error err;
} reader;

static int handler_fail(reader *rd, const char *fmt, ...) TSC_PRINTF(2, 3);

static void copy_name(char *dst, size_t cap, const char *src, size_t n)
{
  if (n >= cap)
    n = cap - 1;
  memcpy(dst, src, n);
  dst[n] = '\0';
}

static void note_section(reader *rd, const char *p, size_t n)
{
  while (n > 0 && (*p == ' ' || *p == '\t')) { p++; n--; }
  if (n == 0 || *p != '[')
    return;
  const char *close = memchr(p, ']', n);
  if (!close)
    return;
  tsc_ini *ini = rd->ini;
  const char *a = p + 1, *b = close;
  while (a < b && (*a == ' ' || *a == '\t')) a++;
  while (b > a && (b[-1] == ' ' || b[-1] == '\t')) b--;
  char name[64];
  copy_name(name, sizeof name, a, (size_t)(b - a));
  for (int i = 0; i < ini->nsections; i++)
    if (strcmp(ini->sections[i].name, name) == 0) {
      /* inih would merge the two silently; a second [aircraft] is a copy-paste slip */
      handler_fail(rd, "%s:%d: [%s] is given twice (first at line %d); give each section once", ini->path, rd->line,
                   name, ini->sections[i].line);
      return;
    }
  if (ini->nsections == ini->section_cap) {
    int cap = ini->section_cap ? 2 * ini->section_cap : 8;
    tsc_section *s = ts_realloc(ini->sections, (size_t)cap * sizeof *s);
    if (!s) { rd->alloc_failed = 1; return; }
    ini->sections = s;
    ini->section_cap = cap;
  }
  tsc_section *s = &ini->sections[ini->nsections++];
  memcpy(s->name, name, sizeof s->name);
  s->line = rd->line;
  s->file = NULL;
}

/* fgets-like reader over the in-memory file that counts lines and spots over-long ones. */
static char *read_line(char *str, int num, void *stream)
{
  reader *rd = stream;
  if (rd->pos >= rd->len || rd->too_long)
    return NULL;
  const char *start = rd->buf + rd->pos;
  const char *nl = memchr(start, '\n', rd->len - rd->pos);
  size_t n = nl ? (size_t)(nl - start) + 1 : rd->len - rd->pos;
  size_t content = n;
  while (content > 0 && (start[content - 1] == '\n' || start[content - 1] == '\r'))
    content--;
  rd->line++;
  rd->pos += n;
  if (content > TSC_INI_MAX_LINE || (int)content + 2 > num) {
    rd->too_long = 1;
    return NULL;
  }
  rd->indented = content > 0 && (start[0] == ' ' || start[0] == '\t');
  note_section(rd, start, content);
  memcpy(str, start, content);
  str[content] = '\n';
  str[content + 1] = '\0';
  return str;
}

static int handler_fail(reader *rd, const char *fmt, ...)
{
  if (rd->err_line == 0) {
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(rd->err.msg, sizeof rd->err.msg, fmt, ap);
    va_end(ap);
    rd->err_line = rd->line;
  }
  return 0;
}

static int on_value(void *user, const char *section, const char *key, const char *value)
{
  reader *rd = user;
  tsc_ini *ini = rd->ini;
  if (section[0] == '\0')
    return handler_fail(rd, "%s:%d: key '%s' is outside any [section]", ini->path, rd->line, key);

  tsc_entry *last = ini->count ? &ini->entries[ini->count - 1] : NULL;
  if (rd->indented && last && strcmp(last->section, section) == 0 && strcmp(last->key, key) == 0) {
    size_t a = strlen(last->value), b = strlen(value);
    if (a + 1 + b > TSC_INI_MAX_VALUE)
      return handler_fail(rd, "%s:%d: [%s] %s: value longer than %d bytes", ini->path,
                          rd->line, section, key, TSC_INI_MAX_VALUE);
    char *v = ts_realloc(last->value, a + b + 2);
    if (!v) { rd->alloc_failed = 1; return 0; }
    v[a] = ' ';
    memcpy(v + a + 1, value, b + 1);
    last->value = v;
    if (!last->cont_line)
      last->cont_line = rd->line;
    return 1;
  }
  for (int i = 0; i < ini->count; i++)
    if (strcmp(ini->entries[i].section, section) == 0 && strcmp(ini->entries[i].key, key) == 0)
      return handler_fail(rd, "%s:%d: [%s] %s: given twice (first at line %d); give each key once",
                          ini->path, rd->line, section, key, ini->entries[i].line);
  if (strlen(section) >= sizeof last->section || strlen(key) >= sizeof last->key)
    return handler_fail(rd, "%s:%d: [%s] %s: section or key name too long", ini->path, rd->line,
                        section, key);
  if (ini->count == ini->cap) {
    int cap = ini->cap ? 2 * ini->cap : 32;
    tsc_entry *e = ts_realloc(ini->entries, (size_t)cap * sizeof *e);
    if (!e) { rd->alloc_failed = 1; return 0; }
    ini->entries = e;
    ini->cap = cap;
  }
  tsc_entry *e = &ini->entries[ini->count];
  memset(e, 0, sizeof *e);
  copy_name(e->section, sizeof e->section, section, strlen(section));
  copy_name(e->key, sizeof e->key, key, strlen(key));
  e->value = ts_malloc(strlen(value) + 1);
  if (!e->value) { rd->alloc_failed = 1; return 0; }
  strcpy(e->value, value);
  e->line = rd->line;
  ini->count++;
  return 1;
}

char *tsc_read_file(const char *path, size_t max, const char *what, size_t *len, tsc_read_status *status, char *err,
                    size_t cap)
{
  tsc_read_status ignored;
  if (!status)
    status = &ignored;
  *status = TSC_READ_OK;
  FILE *f = fopen(path, "rb");
  if (!f) {
    *status = errno == ENOENT ? TSC_READ_MISSING : TSC_READ_UNREADABLE;
    snprintf(err, cap, "%s: cannot open: %s", path, strerror(errno));
    return NULL;
  }
  /* read in doubling steps (a FIFO or a device has no size to ask for), one byte past max to see it */
  size_t n = 0, room = max < ((size_t)1 << 20) ? max + 1 : (size_t)1 << 20;
  char *buf = ts_malloc(room + 1);
  while (buf) {
    n += fread(buf + n, 1, room - n, f);
    if (n < room || room > max)
      break;
    const size_t next = 2 * room > max + 1 ? max + 1 : 2 * room;
    char *grown = ts_realloc(buf, next + 1);
    if (!grown) {
      ts_free(buf);
      buf = NULL;
      break;
    }
    buf = grown;
    room = next;
  }
  const int failed = ferror(f), saved = errno;
  fclose(f);
  if (!buf) {
    *status = TSC_READ_NOMEM;
    snprintf(err, cap, "%s: out of memory reading the file", path);
    return NULL;
  }
  if (failed) {
    ts_free(buf);
    *status = TSC_READ_UNREADABLE;
    snprintf(err, cap, "%s: cannot read: %s", path, strerror(saved));
    return NULL;
  }
  if (n > max) {
    ts_free(buf);
    *status = TSC_READ_TOO_BIG;
    snprintf(err, cap, "%s: file larger than %zu bytes; is this a %s?", path, max, what);
    return NULL;
  }
  buf[n] = '\0';
  *len = n;
  return buf;
}

int tsc_ini_parse(tsc_ini *ini, const char *path, const char *buf, size_t len, tsc_error *err)
{
  memset(ini, 0, sizeof *ini);
  ini->path = path;
  if (len > TSC_INI_MAX_BYTES)
    return tsc_fail(err, "%s: file larger than %d bytes; is this an INI file (a scenario, aircraft or sweep plan)?", path, TSC_INI_MAX_BYTES);
  size_t blank = 0;
  while (blank < len && (buf[blank] == ' ' || buf[blank] == '\t' || buf[blank] == '\n' || buf[blank] == '\r'))
    blank++;
  if (blank == len)
    return tsc_fail(err, "%s: the file is empty; expected INI sections ([scenario] ... in a scenario, [sweep] and [vary] in a sweep plan)", path);
  const char *nul = memchr(buf, '\0', len);
  if (nul) {
    int line = 1;
    for (const char *p = buf; p < nul; p++)
      line += *p == '\n';
    return tsc_fail(err, "%s:%d: NUL byte: this is a binary file, not an INI text file", path, line);
  }
  const long bad_at = ts_utf8_invalid_at(buf, len);
  if (bad_at >= 0) { /* captions and descriptions are drawn as UTF-8: a Latin-1 file would come out garbled */
    int line = 1, col = 1;
    for (long i = 0; i < bad_at; i++) {
      col = buf[i] == '\n' ? 1 : col + 1;
      line += buf[i] == '\n';
    }
    return tsc_fail(err, "%s:%d: byte 0x%02X (column %d) is not UTF-8; save the file as UTF-8", path, line,
                    (unsigned char)buf[bad_at], col);
  }
  reader rd = { .buf = buf, .len = len, .ini = ini };
  int bad = ini_parse_stream(read_line, &rd, on_value, &rd);
  ini->last_line = rd.line;
  if (rd.alloc_failed)
    return tsc_fail(err, "%s: out of memory while parsing", path);
  if (rd.too_long)
    return tsc_fail(err, "%s:%d: line longer than %d bytes (a non-ASCII character takes 2 to 4); continue long values on indented lines",
                    path, rd.line, TSC_INI_MAX_LINE);
  if (rd.err_line && (bad <= 0 || rd.err_line <= bad)) {
    *err = rd.err;
    return -1;
  }
  if (bad != 0)
    return tsc_fail(err, "%s:%d: cannot parse this line; expected '[section]', 'key = value' or a comment (; or #)",
                    path, bad);
  return 0;
}

int tsc_ini_load(tsc_ini *ini, const char *path, tsc_error *err)
{
  memset(ini, 0, sizeof *ini);
  ini->path = path;
  size_t len = 0;
  char *buf = tsc_read_file(path, TSC_INI_MAX_BYTES, "scenario file", &len, NULL, err->msg, sizeof err->msg);
  if (!buf)
    return -1;
  const int rc = tsc_ini_parse(ini, path, buf, len, err);
  ts_free(buf);
  return rc;
}

void tsc_ini_free(tsc_ini *ini)
{
  for (int i = 0; i < ini->count; i++)
    ts_free(ini->entries[i].value);
  ts_free(ini->entries);
  ts_free(ini->sections);
  ini->entries = NULL;
  ini->sections = NULL;
  ini->count = ini->nsections = 0;
}

tsc_entry *tsc_ini_find(tsc_ini *ini, const char *section, const char *key)
{
  for (int i = 0; i < ini->count; i++) {
    tsc_entry *e = &ini->entries[i];
    if (strcmp(e->section, section) == 0 && strcmp(e->key, key) == 0) {
      return e;
    }
  }
  return NULL;
}

int tsc_ini_section_line(const tsc_ini *ini, const char *section)
{
  for (int i = 0; i < ini->nsections; i++)
    if (strcmp(ini->sections[i].name, section) == 0)
      return ini->sections[i].line;
  return 0;
}

static const char *entry_path(const tsc_ini *ini, const tsc_entry *e)
{
  return e->file ? e->file : ini->path;
}

int tsc_ini_set(tsc_ini *ini, const tsc_override *o, tsc_error *err)
{
  const char *file = o->file ? o->file : ini->path;
  if (strlen(o->section) >= sizeof ini->entries[0].section || strlen(o->key) >= sizeof ini->entries[0].key)
    return tsc_fail(err, "%s:%d: [%s] %s: section or key name too long", file, o->line, o->section, o->key);
  const size_t n = strlen(o->value);
  if (n > TSC_INI_MAX_VALUE)
    return tsc_fail(err, "%s:%d: [%s] %s: value longer than %d bytes", file, o->line, o->section, o->key,
                    TSC_INI_MAX_VALUE);
  char *v = ts_malloc(n + 1);
  if (!v)
    return tsc_fail(err, "%s:%d: out of memory", file, o->line);
  memcpy(v, o->value, n + 1);
  if (!tsc_ini_section_line(ini, o->section)) {
    if (ini->nsections == ini->section_cap) {
      int cap = ini->section_cap ? 2 * ini->section_cap : 8;
      tsc_section *s = ts_realloc(ini->sections, (size_t)cap * sizeof *s);
      if (!s) { ts_free(v); return tsc_fail(err, "%s:%d: out of memory", file, o->line); }
      ini->sections = s;
      ini->section_cap = cap;
    }
    tsc_section *s = &ini->sections[ini->nsections++];
    copy_name(s->name, sizeof s->name, o->section, strlen(o->section));
    s->line = o->line;
    s->file = o->file;
  }
  tsc_entry *e = tsc_ini_find(ini, o->section, o->key);
  if (!e) {
    if (ini->count == ini->cap) {
      int cap = ini->cap ? 2 * ini->cap : 32;
      tsc_entry *grown = ts_realloc(ini->entries, (size_t)cap * sizeof *grown);
      if (!grown) { ts_free(v); return tsc_fail(err, "%s:%d: out of memory", file, o->line); }
      ini->entries = grown;
      ini->cap = cap;
    }
    e = &ini->entries[ini->count++];
    memset(e, 0, sizeof *e);
    copy_name(e->section, sizeof e->section, o->section, strlen(o->section));
    copy_name(e->key, sizeof e->key, o->key, strlen(o->key));
  } else {
    ts_free(e->value);
  }
  e->value = v;
  e->line = o->line;
  e->cont_line = 0;
  e->file = o->file;
  return 0;
}

static int is_known(const char *name, const char *const *list)
{
  for (; *list; list++)
    if (strcmp(name, *list) == 0)
      return 1;
  return 0;
}

static void join(char *out, size_t cap, const char *const *list, const char *open, const char *close)
{
  out[0] = '\0';
  for (; *list; list++) {
    size_t n = strlen(out);
    snprintf(out + n, cap - n, "%s%s%s%s", n ? ", " : "", open, *list, close);
  }
}

static const tsc_schema *schema_section(const tsc_schema *schema, int n, const char *name)
{
  for (int i = 0; i < n; i++)
    if (strcmp(schema[i].section, name) == 0)
      return &schema[i];
  return NULL;
}

static void section_names(const tsc_schema *schema, int n, char *allowed, size_t cap)
{
  const char *names[32];
  int k = 0;
  for (int i = 0; i < n && k < 31; i++)
    names[k++] = schema[i].section;
  names[k] = NULL;
  join(allowed, cap, names, "[", "]");
}

int tsc_schema_check_key(const tsc_schema *schema, int n, const char *section, const char *key, char *why,
                         size_t cap)
{
  char allowed[768];
  const tsc_schema *s = schema_section(schema, n, section);
  if (!s) {
    section_names(schema, n, allowed, sizeof allowed);
    snprintf(why, cap, "unknown section [%s] (a typo?); allowed: %s", section, allowed);
    return -1;
  }
  if (s->keys && !is_known(key, s->keys)) {
    join(allowed, sizeof allowed, s->keys, "", "");
    snprintf(why, cap, "[%s] %s: unknown key (a typo?); keys of [%s]: %s", section, key, section, allowed);
    return -1;
  }
  return 0;
}

int tsc_ini_check_schema(const tsc_ini *ini, const tsc_schema *schema, int n, tsc_error *err)
{
  char allowed[768];
  for (int i = 0; i < ini->nsections; i++) {
    const tsc_section *sec = &ini->sections[i];
    if (schema_section(schema, n, sec->name))
      continue;
    section_names(schema, n, allowed, sizeof allowed);
    if (sec->file) { /* added by an override: its file, line and key */
      for (int j = 0; j < ini->count; j++) {
        const tsc_entry *e = &ini->entries[j];
        if (strcmp(e->section, sec->name) == 0 && e->file == sec->file)
          return tsc_fail(err, "%s:%d: [%s] %s: unknown section [%s]; allowed: %s", sec->file, e->line, e->section,
                          e->key, sec->name, allowed);
      }
      return tsc_fail(err, "%s:%d: unknown section [%s]; allowed: %s", sec->file, sec->line, sec->name, allowed);
    }
    return tsc_fail(err, "%s:%d: unknown section [%s]; allowed: %s", ini->path, sec->line, sec->name, allowed);
  }
  for (int i = 0; i < ini->count; i++) {
    const tsc_entry *e = &ini->entries[i];
    const tsc_schema *s = schema_section(schema, n, e->section);
    if (s && s->keys && !is_known(e->key, s->keys)) {
      join(allowed, sizeof allowed, s->keys, "", "");
      return tsc_fail(err, "%s:%d: [%s] %s: unknown key (a typo?); keys of [%s]: %s", entry_path(ini, e), e->line,
                      e->section, e->key, e->section, allowed);
    }
    /* an indented "mass = 60000" under "type = a319" would silently become part of the type */
    const int may_continue = s && (s->keys ? s->multiline && is_known(e->key, s->multiline) : 1);
    if (e->cont_line && !may_continue)
      return tsc_fail(err, "%s:%d: this indented line continues [%s] %s (line %d), which takes a single value; "
                      "remove the indentation%s", ini->path, e->cont_line, e->section, e->key, e->line,
                      s && s->multiline ? "" : " (only schedules and texts continue on indented lines)");
  }
  return 0;
}

int tsc_ini_fail(const tsc_ini *ini, const tsc_entry *e, tsc_error *err, const char *fmt, ...)
{
  char what[768];
  va_list ap;
  va_start(ap, fmt);
  vsnprintf(what, sizeof what, fmt, ap);
  va_end(ap);
  /* long values (schedules) are shortened so that the message stays readable */
  char shown[96];
  size_t n = strlen(e->value);
  if (n < sizeof shown)
    memcpy(shown, e->value, n + 1);
  else
    snprintf(shown, sizeof shown, "%.80s...", e->value);
  return tsc_fail(err, "%s:%d: [%s] %s = %s: %s", entry_path(ini, e), e->line, e->section, e->key, shown, what);
}

int tsc_ini_fail_missing(const tsc_ini *ini, const char *section, const char *key, const char *what,
                         tsc_error *err)
{
  int line = tsc_ini_section_line(ini, section);
  if (line)
    return tsc_fail(err, "%s:%d: [%s] %s: required key missing (%s)", ini->path, line, section, key, what);
  return tsc_fail(err, "%s:%d: [%s] %s: required key missing, and so is its section [%s] (%s)", ini->path,
                  ini->last_line, section, key, section, what);
}

int tsc_ini_number(tsc_ini *ini, const char *section, const char *key, int required, tsc_range r,
                   double *out, tsc_error *err)
{
  tsc_entry *e = tsc_ini_find(ini, section, key);
  if (!e) {
    if (!required)
      return 0;
    char allowed[128], what[256];
    tsc_range_text(r, allowed, sizeof allowed);
    snprintf(what, sizeof what, "%s, %s", r.what, allowed);
    return tsc_ini_fail_missing(ini, section, key, what, err);
  }
  char why[320];
  if (tsc_parse_ranged(e->value, r, out, why, sizeof why) != 0)
    return tsc_ini_fail(ini, e, err, "%s", why);
  return 1;
}

int tsc_ini_choice(tsc_ini *ini, const char *section, const char *key, int required,
                   const char *const *choices, const char *what, int *out, tsc_error *err)
{
  char allowed[256] = "";
  for (int i = 0; choices[i]; i++) {
    size_t n = strlen(allowed);
    snprintf(allowed + n, sizeof allowed - n, "%s%s", i ? " | " : "", choices[i]);
  }
  tsc_entry *e = tsc_ini_find(ini, section, key);
  if (!e) {
    if (!required)
      return 0;
    char msg[320];
    snprintf(msg, sizeof msg, "%s: %s", what, allowed);
    return tsc_ini_fail_missing(ini, section, key, msg, err);
  }
  for (int i = 0; choices[i]; i++)
    if (strcmp(e->value, choices[i]) == 0) {
      *out = i;
      return 1;
    }
  return tsc_ini_fail(ini, e, err, "unknown %s; allowed: %s", what, allowed);
}

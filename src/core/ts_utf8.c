#include "ts_utf8.h"

unsigned ts_utf8_next(const char **pp, int *invalid)
{
  const unsigned char *p = (const unsigned char *)*pp;
  const unsigned c = p[0];
  int len = c < 0x80 ? 1 : (c & 0xe0) == 0xc0 ? 2 : (c & 0xf0) == 0xe0 ? 3 : (c & 0xf8) == 0xf0 ? 4 : 0;
  unsigned cp = len == 1 ? c : len == 2 ? c & 0x1f : len == 3 ? c & 0x0f : c & 0x07;
  for (int i = 1; i < len; i++) {
    if ((p[i] & 0xc0) != 0x80) {
      len = 0;
      break;
    }
    cp = (cp << 6) | (p[i] & 0x3fu);
  }
  if (len == 0 || (len == 2 && cp < 0x80) || (len == 3 && (cp < 0x800 || (cp >= 0xd800 && cp <= 0xdfff)))
      || (len == 4 && (cp < 0x10000 || cp > 0x10ffff))) {
    if (invalid)
      *invalid = 1;
    *pp += 1;
    return c;
  }
  *pp += len;
  return cp;
}

size_t ts_utf8_chars(const char *s)
{
  size_t n = 0;
  while (*s) {
    ts_utf8_next(&s, NULL);
    n++;
  }
  return n;
}

long ts_utf8_invalid_at(const char *s, size_t len)
{
  const char *p = s, *end = s + len;
  while (p < end) {
    const char *at = p;
    int bad = 0;
    if (*p == '\0') { /* a NUL in the middle: not ours to decode past */
      p++;
      continue;
    }
    const unsigned c = (unsigned char)*p;
    const long need = c < 0x80 ? 1 : (c & 0xe0) == 0xc0 ? 2 : (c & 0xf0) == 0xe0 ? 3 : (c & 0xf8) == 0xf0 ? 4 : 1;
    if (need > end - p) /* a sequence cut off by the end of an unterminated buffer: never read past it */
      return (long)(at - s);
    ts_utf8_next(&p, &bad);
    if (bad)
      return (long)(at - s);
  }
  return -1;
}

/* ts_utf8.h: the UTF-8 text of scenario files (captions, descriptions) and of frames. Kept in the
 * core, beside the field table, so that the scenario reader (which validates text) and the scene
 * (which measures and cuts it) share one decoder. Pure string functions. */
#ifndef TS_UTF8_H
#define TS_UTF8_H

#include <stddef.h>

/* Decodes the code point at *p and advances *p past it. A byte that does not start a valid UTF-8
 * sequence (overlong forms, surrogates and values past U+10FFFF included) stands for itself, its
 * Latin-1 code point, and *invalid (when not NULL) is set to 1. */
unsigned ts_utf8_next(const char **p, int *invalid);

/* Characters (code points) in s. */
size_t ts_utf8_chars(const char *s);

/* Offset of the first byte of s that is not valid UTF-8, or -1 when s is valid. */
long ts_utf8_invalid_at(const char *s, size_t len);

#endif

/* tsr_font.h: a glyph atlas rasterised with FreeType from a font found by fontconfig. Covers
 * Latin-1 (bytes 32..255), so strings are plain char with the degree sign as \xb0. */
#ifndef TSR_FONT_H
#define TSR_FONT_H

#include <stddef.h>
#include <stdint.h>

typedef struct tsr_glyph {
  float u0, v0, u1, v1;   /* atlas coordinates */
  int w, h;               /* bitmap size [px] */
  int left, top;          /* bearing: bitmap offset from the pen position, y up [px] */
  float advance;          /* [px] */
} tsr_glyph;

typedef struct tsr_font {
  int px;                 /* em size the atlas was rasterised at */
  int aw, ah;             /* atlas size */
  uint8_t *pixels;        /* aw x ah coverage, row 0 at the top */
  tsr_glyph g[256];
  char file[512];         /* the font file used */
} tsr_font;

/* Rasterises `family` (a fontconfig pattern, e.g. "DejaVu Sans Mono") at px pixels. Fails, with a
 * message saying which package to install, when fontconfig finds no font of that family. */
int tsr_font_load(tsr_font *f, const char *family, int px, char *err, size_t cap);
void tsr_font_free(tsr_font *f);

#endif

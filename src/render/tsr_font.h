/* tsr_font.h: a glyph atlas rasterised with FreeType from a font found by fontconfig. Text is
 * UTF-8; the atlas holds fixed ranges of code points (Latin-1 and Latin Extended-A, Greek,
 * punctuation, super- and subscripts, arrows, mathematical operators, geometric shapes: what
 * captions and labels use), rasterised in code-point order so that frames are the same run after
 * run. A code point outside them, or one the font lacks, is drawn as the replacement glyph. */
#ifndef TSR_FONT_H
#define TSR_FONT_H

#include <stddef.h>
#include <stdint.h>

typedef struct tsr_glyph {
  float u0, v0, u1, v1;   /* atlas coordinates */
  int w, h;               /* bitmap size [px] */
  int left, top;          /* bearing: bitmap offset from the pen position, y up [px] */
  float advance;          /* [px] unhinted (fractional): the em size times the font's own advance */
} tsr_glyph;

typedef enum tsr_coverage {
  TSR_COVER_TEXT = 0,     /* every range below: screen text (captions, labels, cards) */
  TSR_COVER_LATIN = 1     /* Latin only: large world text (runway designations, taxiway names) */
} tsr_coverage;

#define TSR_FONT_MAX_RANGES 16

typedef struct tsr_font {
  int px;                 /* em size the atlas was rasterised at */
  int aw, ah;             /* atlas size */
  uint8_t *pixels;        /* aw x ah coverage, row 0 at the top */
  int nranges;
  struct { unsigned first, last; int slot; } range[TSR_FONT_MAX_RANGES];
  tsr_glyph *g;           /* one slot per code point of the ranges */
  int nglyphs;
  int fallback;           /* slot of the replacement glyph (U+FFFD, or '?') */
  char file[512];         /* the font file used */
} tsr_font;

/* Rasterises `family` (a fontconfig pattern, e.g. "DejaVu Sans Mono") at px pixels. Fails, with a
 * message saying which package to install, when fontconfig finds no font of that family. */
int tsr_font_load(tsr_font *f, const char *family, int px, tsr_coverage coverage, char *err, size_t cap);
void tsr_font_free(tsr_font *f);

/* The glyph of code point cp, or the replacement glyph. */
const tsr_glyph *tsr_font_glyph(const tsr_font *f, unsigned cp);

#endif

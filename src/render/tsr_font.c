#include "tsr_font.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

#include <fontconfig/fontconfig.h>
#include <ft2build.h>

#include "ts_alloc.h"
#include FT_FREETYPE_H

static int find_font(const char *family, char *file, size_t cap, char *err, size_t ecap)
{
  if (!FcInit()) {
    snprintf(err, ecap, "fontconfig could not be initialised");
    return -1;
  }
  FcPattern *pat = FcNameParse((const FcChar8 *)family);
  if (!pat) {
    snprintf(err, ecap, "bad font pattern '%s'", family);
    return -1;
  }
  FcConfigSubstitute(NULL, pat, FcMatchPattern);
  FcDefaultSubstitute(pat);
  FcResult res;
  FcPattern *match = FcFontMatch(NULL, pat, &res);
  FcPatternDestroy(pat);
  FcChar8 *got_family = NULL, *got_file = NULL;
  int ok = match && FcPatternGetString(match, FC_FAMILY, 0, &got_family) == FcResultMatch
        && FcPatternGetString(match, FC_FILE, 0, &got_file) == FcResultMatch;
  /* fontconfig substitutes freely; frames must not change with whatever font happens to be there */
  if (!ok || strcasecmp((const char *)got_family, family) != 0) {
    snprintf(err, ecap, "font '%s' not found (fontconfig offers '%s'); install fonts-dejavu-core", family,
             got_family ? (const char *)got_family : "nothing");
    if (match)
      FcPatternDestroy(match);
    return -1;
  }
  snprintf(file, cap, "%s", (const char *)got_file);
  FcPatternDestroy(match);
  return 0;
}

/* The code points of each coverage, in order; U+FFFD last (the replacement). */
static const unsigned text_ranges[][2] = {
  { 0x20, 0x7e },     { 0xa0, 0x17f },    /* ASCII, Latin-1 Supplement, Latin Extended-A */
  { 0x370, 0x3ff },                       /* Greek: alpha, delta, psi ... */
  { 0x400, 0x45f },                       /* Cyrillic (Bulgarian, Russian, Ukrainian ...) */
  { 0x2010, 0x205e },                     /* dashes, quotes, bullet, ellipsis, primes */
  { 0x2070, 0x209f },                     /* superscripts and subscripts */
  { 0x20ac, 0x20ac },                     /* euro */
  { 0x2190, 0x21ff },                     /* arrows */
  { 0x2200, 0x22ff },                     /* mathematical operators */
  { 0x25a0, 0x25ff },                     /* geometric shapes */
  { 0xfffd, 0xfffd },                     /* replacement character */
};
static const unsigned latin_ranges[][2] = { { 0x20, 0x7e }, { 0xa0, 0x17f }, { 0xfffd, 0xfffd } };

const tsr_glyph *tsr_font_glyph(const tsr_font *f, unsigned cp)
{
  for (int i = 0; i < f->nranges; i++)
    if (cp >= f->range[i].first && cp <= f->range[i].last) {
      const tsr_glyph *g = &f->g[f->range[i].slot + (int)(cp - f->range[i].first)];
      return g->advance > 0 ? g : &f->g[f->fallback]; /* the font lacks it */
    }
  return &f->g[f->fallback];
}

int tsr_font_load(tsr_font *f, const char *family, int px, tsr_coverage coverage, char *err, size_t cap)
{
  memset(f, 0, sizeof *f);
  f->px = px;
  const unsigned (*ranges)[2] = coverage == TSR_COVER_LATIN ? latin_ranges : text_ranges;
  const int nranges = coverage == TSR_COVER_LATIN ? (int)(sizeof latin_ranges / sizeof latin_ranges[0])
                                                  : (int)(sizeof text_ranges / sizeof text_ranges[0]);
  for (int i = 0; i < nranges; i++) {
    f->range[i].first = ranges[i][0];
    f->range[i].last = ranges[i][1];
    f->range[i].slot = f->nglyphs;
    f->nglyphs += (int)(ranges[i][1] - ranges[i][0] + 1);
  }
  f->nranges = nranges;
  if (find_font(family, f->file, sizeof f->file, err, cap) != 0)
    return -1;
  f->g = ts_calloc((size_t)f->nglyphs, sizeof *f->g);
  if (!f->g) {
    snprintf(err, cap, "out of memory building the glyph atlas");
    return -1;
  }
  FT_Library lib;
  FT_Face face;
  if (FT_Init_FreeType(&lib)) {
    snprintf(err, cap, "FreeType could not be initialised");
    return -1;
  }
  if (FT_New_Face(lib, f->file, 0, &face) || FT_Set_Pixel_Sizes(face, 0, (FT_UInt)px)) {
    snprintf(err, cap, "%s: FreeType cannot load the font at %d px", f->file, px);
    FT_Done_FreeType(lib);
    return -1;
  }
  /* shelf packing in code-point order, one pixel of padding, width fixed, height grown in powers of two */
  f->aw = 1024;
  f->ah = 64;
  int x = 1, y = 1, shelf = 0;
  f->pixels = ts_calloc((size_t)f->aw * f->ah, 1);
  for (int r = 0; r < nranges && f->pixels; r++)
    for (unsigned c = ranges[r][0]; c <= ranges[r][1] && f->pixels; c++) {
      if (c >= 0x7f && c < 0xa0)
        continue;
      if (FT_Get_Char_Index(face, (FT_ULong)c) == 0 || FT_Load_Char(face, (FT_ULong)c, FT_LOAD_RENDER))
        continue; /* not in the font: the replacement is drawn instead */
      FT_GlyphSlot gs = face->glyph;
      const int w = (int)gs->bitmap.width, h = (int)gs->bitmap.rows;
      if (x + w + 1 > f->aw) {
        x = 1;
        y += shelf + 1;
        shelf = 0;
      }
      while (y + h + 1 > f->ah) {
        uint8_t *p = ts_realloc(f->pixels, (size_t)f->aw * f->ah * 2);
        if (!p) {
          ts_free(f->pixels);
          f->pixels = NULL;
          break;
        }
        memset(p + (size_t)f->aw * f->ah, 0, (size_t)f->aw * f->ah);
        f->pixels = p;
        f->ah *= 2;
      }
      if (!f->pixels)
        break;
      for (int row = 0; row < h; row++)
        memcpy(f->pixels + (size_t)(y + row) * f->aw + x, gs->bitmap.buffer + (size_t)row * gs->bitmap.pitch,
               (size_t)w);
      tsr_glyph *g = &f->g[f->range[r].slot + (int)(c - ranges[r][0])];
      g->w = w;
      g->h = h;
      g->left = gs->bitmap_left;
      g->top = gs->bitmap_top;
      /* the unhinted advance: the hinted one is rounded to whole pixels at the atlas size (16 px, not
       * 15.65, at 26), so a line at 1920 x 1080 came out 2 % wider than the scene measured it
       * (TSV_MONO_ADVANCE em a character) and ran past its panel's edge */
      g->advance = (float)((double)gs->linearHoriAdvance / 65536.0);
      g->u0 = (float)x;
      g->v0 = (float)y;
      g->u1 = (float)(x + w);
      g->v1 = (float)(y + h);
      x += w + 1;
      if (h > shelf)
        shelf = h;
    }
  FT_Done_Face(face);
  FT_Done_FreeType(lib);
  if (!f->pixels) {
    snprintf(err, cap, "out of memory building the glyph atlas");
    return -1;
  }
  for (int c = 0; c < f->nglyphs; c++) { /* normalise once the atlas height is final */
    f->g[c].u0 /= (float)f->aw;
    f->g[c].u1 /= (float)f->aw;
    f->g[c].v0 /= (float)f->ah;
    f->g[c].v1 /= (float)f->ah;
  }
  const tsr_glyph *repl = &f->g[f->range[nranges - 1].slot];
  f->fallback = repl->advance > 0 ? f->range[nranges - 1].slot : f->range[0].slot + ('?' - 0x20);
  return 0;
}

void tsr_font_free(tsr_font *f)
{
  ts_free(f->pixels);
  ts_free(f->g);
  f->pixels = NULL;
  f->g = NULL;
}

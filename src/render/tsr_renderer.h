/* tsr_renderer.h: draws a tsv_scene with OpenGL 3.3 core into its own framebuffer object and
 * reads the pixels back. Zero-initialised options mean the defaults. */
#ifndef TSR_RENDERER_H
#define TSR_RENDERER_H

#include <stddef.h>
#include <stdint.h>

#include "tsr_context.h"
#include "tsv_scene.h"

typedef struct tsr_options {
  int width, height;        /* [px], required */
  tsr_backend backend;      /* default osmesa */
  int msaa;                 /* samples: 0 (shader anti-aliasing only, the default) or up to GL_MAX_SAMPLES */
  int text_px;              /* em size of screen text [px]; 0 = from the frame size (tsv_hud_text_px) */
} tsr_options;

typedef struct tsr_renderer tsr_renderer;

/* NULL on failure, with a message naming the backend and the reason. */
tsr_renderer *tsr_renderer_create(const tsr_options *opt, char *err, size_t cap);
void tsr_renderer_destroy(tsr_renderer *r);

/* Draws sc and reads it back into rgba (width*height*4 bytes, rows bottom-up as GL returns
 * them). Returns 0, or -1 with a GL error in err. */
int tsr_renderer_draw(tsr_renderer *r, const tsv_scene *sc, uint8_t *rgba, char *err, size_t cap);

/* "llvmpipe (LLVM 15.0.6, 256 bits) | 4.5 (Core Profile) Mesa 22.3.6 | msaa 0" */
const char *tsr_renderer_info(const tsr_renderer *r);
int tsr_renderer_samples(const tsr_renderer *r);

/* Wall time of the last tsr_renderer_draw [s]: drawing up to a glFinish, then resolve + readback. */
void tsr_renderer_last_timing(const tsr_renderer *r, double *draw_s, double *read_s);

#endif

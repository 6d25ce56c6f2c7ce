#include "tsr_renderer.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "ts_alloc.h"
#include "tsr_font.h"
#include "tsv_hud.h"
#include "ts_utf8.h"

extern const char tsr_shader_scene_vert[];
extern const char tsr_shader_solid_frag[];
extern const char tsr_shader_text_frag[];

#define FONT_FAMILY "DejaVu Sans Mono"
#define BIG_PX 64

enum { L_GROUND, L_BIGTEXT, L_WORLD, L_SCREEN, L_TEXT, L_COUNT };

struct tsr_renderer {
  tsr_options opt;
  tsr_context *ctx;
  tsr_gl gl;
  GLuint prog[2], vao[L_COUNT], vbo[L_COUNT], tex[2];   /* programs: solid, text */
  GLint u_xform[2], u_atlas;
  GLuint fbo, rbo, fbo_resolve, rbo_resolve;
  int samples;
  tsr_font font[2];           /* screen text, big (world) text */
  size_t vbo_cap[L_COUNT];    /* vertices each buffer holds */
  tsv_vertex *kept;           /* the triangles of a layer that can reach the frame */
  size_t kept_cap;
  tsv_layer text[2];          /* glyph quads built per frame, in pixels */
  char info[256];
  double draw_s, read_s;      /* timing of the last frame */
};

static double now_s(void)
{
  struct timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

void tsr_renderer_last_timing(const tsr_renderer *r, double *draw_s, double *read_s)
{
  *draw_s = r->draw_s;
  *read_s = r->read_s;
}

static int gl_check(tsr_renderer *r, const char *where, char *err, size_t cap)
{
  GLenum e = r->gl.GetError();
  if (e == GL_NO_ERROR)
    return 0;
  snprintf(err, cap, "OpenGL error 0x%x in %s", e, where);
  return -1;
}

static GLuint compile(tsr_renderer *r, GLenum type, const char *src, char *err, size_t cap)
{
  tsr_gl *gl = &r->gl;
  GLuint s = gl->CreateShader(type);
  gl->ShaderSource(s, 1, &src, NULL);
  gl->CompileShader(s);
  GLint ok = 0;
  gl->GetShaderiv(s, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    char log[512] = "";
    gl->GetShaderInfoLog(s, sizeof log, NULL, log);
    snprintf(err, cap, "%s shader does not compile: %s", type == GL_VERTEX_SHADER ? "vertex" : "fragment", log);
    gl->DeleteShader(s);
    return 0;
  }
  return s;
}

static int link(tsr_renderer *r, int which, const char *frag_src, char *err, size_t cap)
{
  tsr_gl *gl = &r->gl;
  GLuint vs = compile(r, GL_VERTEX_SHADER, tsr_shader_scene_vert, err, cap);
  if (!vs)
    return -1;
  GLuint fs = compile(r, GL_FRAGMENT_SHADER, frag_src, err, cap);
  if (!fs) {
    gl->DeleteShader(vs);
    return -1;
  }
  GLuint p = gl->CreateProgram();
  r->prog[which] = p;
  gl->AttachShader(p, vs);
  gl->AttachShader(p, fs);
  gl->LinkProgram(p);
  gl->DeleteShader(vs);
  gl->DeleteShader(fs);
  GLint ok = 0;
  gl->GetProgramiv(p, GL_LINK_STATUS, &ok);
  if (!ok) {
    char log[512] = "";
    gl->GetProgramInfoLog(p, sizeof log, NULL, log);
    snprintf(err, cap, "shader program does not link: %s", log);
    return -1;
  }
  r->u_xform[which] = gl->GetUniformLocation(p, "u_xform");
  return 0;
}

static int make_program(tsr_renderer *r, char *err, size_t cap)
{
  if (link(r, 0, tsr_shader_solid_frag, err, cap) != 0 || link(r, 1, tsr_shader_text_frag, err, cap) != 0)
    return -1;
  r->u_atlas = r->gl.GetUniformLocation(r->prog[1], "u_atlas");
  return 0;
}

static void make_buffers(tsr_renderer *r)
{
  tsr_gl *gl = &r->gl;
  gl->GenVertexArrays(L_COUNT, r->vao);
  gl->GenBuffers(L_COUNT, r->vbo);
  for (int i = 0; i < L_COUNT; i++) {
    gl->BindVertexArray(r->vao[i]);
    gl->BindBuffer(GL_ARRAY_BUFFER, r->vbo[i]);
    const GLsizei st = sizeof(tsv_vertex);
    gl->VertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, st, (void *)offsetof(tsv_vertex, x));
    gl->VertexAttribPointer(1, 2, GL_FLOAT, GL_FALSE, st, (void *)offsetof(tsv_vertex, u));
    gl->VertexAttribPointer(2, 2, GL_FLOAT, GL_FALSE, st, (void *)offsetof(tsv_vertex, d));
    gl->VertexAttribPointer(3, 4, GL_UNSIGNED_BYTE, GL_TRUE, st, (void *)offsetof(tsv_vertex, rgba));
    for (GLuint a = 0; a < 4; a++)
      gl->EnableVertexAttribArray(a);
  }
  gl->BindVertexArray(0);
}

static int make_fonts(tsr_renderer *r, char *err, size_t cap)
{
  tsr_gl *gl = &r->gl;
  const int px[2] = { r->opt.text_px > 0 ? r->opt.text_px : (int)tsv_hud_text_px(r->opt.width, r->opt.height), BIG_PX };
  gl->GenTextures(2, r->tex);
  for (int i = 0; i < 2; i++) {
    if (tsr_font_load(&r->font[i], FONT_FAMILY, px[i], i == 0 ? TSR_COVER_TEXT : TSR_COVER_LATIN, err, cap) != 0)
      return -1;
    gl->BindTexture(GL_TEXTURE_2D, r->tex[i]);
    gl->PixelStorei(GL_UNPACK_ALIGNMENT, 1);
    gl->TexImage2D(GL_TEXTURE_2D, 0, GL_R8, r->font[i].aw, r->font[i].ah, 0, GL_RED, GL_UNSIGNED_BYTE,
                   r->font[i].pixels);
    gl->TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    gl->TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    gl->TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    gl->TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  }
  return 0;
}

static int make_framebuffers(tsr_renderer *r, char *err, size_t cap)
{
  tsr_gl *gl = &r->gl;
  GLint max_samples = 0;
  gl->GetIntegerv(GL_MAX_SAMPLES, &max_samples);
  int want = r->opt.msaa > max_samples ? max_samples : r->opt.msaa;
  gl->GenFramebuffers(1, &r->fbo);
  gl->GenRenderbuffers(1, &r->rbo);
  gl->BindRenderbuffer(GL_RENDERBUFFER, r->rbo);
  if (want > 0)
    gl->RenderbufferStorageMultisample(GL_RENDERBUFFER, want, GL_RGBA8, r->opt.width, r->opt.height);
  else
    gl->RenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, r->opt.width, r->opt.height);
  GLint got = 0;
  gl->GetRenderbufferParameteriv(GL_RENDERBUFFER, GL_RENDERBUFFER_SAMPLES, &got);
  r->samples = got;
  gl->BindFramebuffer(GL_FRAMEBUFFER, r->fbo);
  gl->FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, r->rbo);
  GLenum st = gl->CheckFramebufferStatus(GL_FRAMEBUFFER);
  if (st != GL_FRAMEBUFFER_COMPLETE) {
    snprintf(err, cap, "framebuffer %dx%d with %d samples is not complete (status 0x%x)", r->opt.width,
             r->opt.height, want, st);
    return -1;
  }
  if (r->samples > 0) {
    gl->GenFramebuffers(1, &r->fbo_resolve);
    gl->GenRenderbuffers(1, &r->rbo_resolve);
    gl->BindRenderbuffer(GL_RENDERBUFFER, r->rbo_resolve);
    gl->RenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, r->opt.width, r->opt.height);
    gl->BindFramebuffer(GL_FRAMEBUFFER, r->fbo_resolve);
    gl->FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, r->rbo_resolve);
    st = gl->CheckFramebufferStatus(GL_FRAMEBUFFER);
    if (st != GL_FRAMEBUFFER_COMPLETE) {
      snprintf(err, cap, "resolve framebuffer is not complete (status 0x%x)", st);
      return -1;
    }
  }
  return gl_check(r, "framebuffer setup", err, cap);
}

tsr_renderer *tsr_renderer_create(const tsr_options *opt, char *err, size_t cap)
{
  tsr_renderer *r = ts_calloc(1, sizeof *r);
  if (!r) {
    snprintf(err, cap, "out of memory");
    return NULL;
  }
  r->opt = *opt;
  r->text[0].unit_per_px = r->text[1].unit_per_px = 1.0;
  char why[512];
  r->ctx = tsr_context_create(opt->backend, &r->gl, err, cap);
  if (!r->ctx) {
    ts_free(r);
    return NULL;
  }
  if (make_program(r, why, sizeof why) != 0 || make_fonts(r, why, sizeof why) != 0
      || make_framebuffers(r, why, sizeof why) != 0) {
    snprintf(err, cap, "backend %s: %s", tsr_backend_names[opt->backend], why);
    tsr_renderer_destroy(r);
    return NULL;
  }
  make_buffers(r);
  snprintf(r->info, sizeof r->info, "%s | %s | msaa %d", (const char *)r->gl.GetString(GL_RENDERER),
           (const char *)r->gl.GetString(GL_VERSION), r->samples);
  return r;
}

void tsr_renderer_destroy(tsr_renderer *r)
{
  if (!r)
    return;
  if (r->ctx) {
    tsr_gl *gl = &r->gl;
    for (int i = 0; i < 2; i++)
      if (r->prog[i])
        gl->DeleteProgram(r->prog[i]);
    if (r->vao[0]) {
      gl->DeleteVertexArrays(L_COUNT, r->vao);
      gl->DeleteBuffers(L_COUNT, r->vbo);
    }
    if (r->tex[0])
      gl->DeleteTextures(2, r->tex);
    if (r->fbo) {
      gl->DeleteFramebuffers(1, &r->fbo);
      gl->DeleteRenderbuffers(1, &r->rbo);
    }
    if (r->fbo_resolve) {
      gl->DeleteFramebuffers(1, &r->fbo_resolve);
      gl->DeleteRenderbuffers(1, &r->rbo_resolve);
    }
    tsr_context_destroy(r->ctx);
  }
  tsr_font_free(&r->font[0]);
  tsr_font_free(&r->font[1]);
  ts_free(r->text[0].v);
  ts_free(r->text[1].v);
  ts_free(r->kept);
  ts_free(r);
}

const char *tsr_renderer_info(const tsr_renderer *r) { return r->info; }
int tsr_renderer_samples(const tsr_renderer *r) { return r->samples; }

/* Glyph quads of one text item, in pixels, into the text layer of its font; world texts through
 * the camera cam. */
static void layout_text(tsr_renderer *r, const tsv_camera *cam, const tsv_text *t)
{
  const int fi = t->big ? 1 : 0;
  const tsr_font *f = &r->font[fi];
  tsv_layer *l = &r->text[fi];
  double x, y, size_px, rot = 0.0;
  if (t->space == TSV_WORLD) {
    tsv_camera_to_px(cam, t->y, t->x, &x, &y);
    size_px = t->size / cam->mpp;
    rot = t->angle - cam->up; /* text-up bearing on the screen */
  } else {
    x = t->x;
    y = t->y;
    size_px = t->size;
  }
  const double k = size_px / f->px;
  double width = 0.0;
  for (const char *p = t->s; *p;)
    width += tsr_font_glyph(f, ts_utf8_next(&p, NULL))->advance * k;
  double pen = t->align == TSV_CENTER ? -0.5 * width : t->align == TSV_RIGHT ? -width : 0.0;
  /* the baseline runs along the text's right-hand direction: screen (cos rot, -sin rot) */
  const double ux = cos(rot), uy = -sin(rot), vx = sin(rot), vy = cos(rot);
  const uint8_t rgba[4] = { (uint8_t)(t->color >> 24), (uint8_t)(t->color >> 16), (uint8_t)(t->color >> 8),
                            (uint8_t)t->color };
  for (const char *p = t->s; *p;) {
    const tsr_glyph *g = tsr_font_glyph(f, ts_utf8_next(&p, NULL));
    if (g->w > 0 && g->h > 0) {
      /* a glyph thinner than 1.5 px on screen (a minus at a small size) could fall between two
       * rows or columns of pixel centres and vanish: it grows by half a texel each side, into the
       * atlas's blank padding, so that it always covers one */
      const double ex = g->w * k < 1.5 ? 0.5 : 0.0, ey = g->h * k < 1.5 ? 0.5 : 0.0;
      const float du = (float)ex * (g->u1 - g->u0) / (float)g->w, dv = (float)ey * (g->v1 - g->v0) / (float)g->h;
      const double x0 = pen + (g->left - ex) * k, x1 = x0 + (g->w + 2 * ex) * k;
      const double y1 = (g->top + ey) * k, y0 = y1 - (g->h + 2 * ey) * k;
      const double cx[4] = { x0, x1, x1, x0 }, cy[4] = { y0, y0, y1, y1 };
      const float cu[4] = { g->u0 - du, g->u1 + du, g->u1 + du, g->u0 - du };
      const float cv[4] = { g->v1 + dv, g->v1 + dv, g->v0 - dv, g->v0 - dv };
      static const int idx[6] = { 0, 1, 2, 0, 2, 3 };
      if (l->n + 6 > l->cap) {
        size_t cap = l->cap ? 2 * l->cap : 1024;
        tsv_vertex *v = ts_realloc(l->v, cap * sizeof *v);
        if (!v) {
          l->failed = 1;
          return;
        }
        l->v = v;
        l->cap = cap;
      }
      for (int i = 0; i < 6; i++) {
        const int j = idx[i];
        tsv_vertex *v = &l->v[l->n++];
        v->x = (float)(x + cx[j] * ux + cy[j] * vx);
        v->y = (float)(y + cx[j] * uy + cy[j] * vy);
        v->u = cu[j];
        v->v = cv[j];
        v->d = 0.0f;
        v->hw = TSV_FILL;
        memcpy(v->rgba, rgba, 4);
      }
    }
    pen += g->advance * k;
  }
}

/* Which side of the view a point lies beyond, as bits (clip coordinates through xform). A margin
 * of 1 % of the view keeps any triangle that float rounding could bring to a pixel centre. */
static unsigned outcode(const float *m, float x, float y)
{
  const double lim = 1.01;
  const double cx = (double)m[0] * x + (double)m[3] * y + m[6], cy = (double)m[1] * x + (double)m[4] * y + m[7];
  return (cx < -lim) | (cx > lim) << 1 | (cy < -lim) << 2 | (cy > lim) << 3;
}

/* The triangles of l that can reach the frame, in their order: one wholly beyond an edge of the
 * view makes no fragment, and the others are drawn exactly as before, so the pixels are the same.
 * Dropping the rest spares llvmpipe their vertex processing and clipping (the trail of a long run,
 * the runway and grid away from the aircraft). They go to r->kept, their count to *n; -1 when out
 * of memory. */
static int visible(tsr_renderer *r, const tsv_layer *l, const float *m, size_t *n)
{
  *n = 0;
  if (l->n > r->kept_cap) {
    tsv_vertex *k = ts_realloc(r->kept, l->n * sizeof *k);
    if (!k)
      return -1;
    r->kept = k;
    r->kept_cap = l->n;
  }
  size_t k = 0;
  for (size_t i = 0; i + 3 <= l->n; i += 3) {
    const tsv_vertex *t = l->v + i;
    if ((outcode(m, t[0].x, t[0].y) & outcode(m, t[1].x, t[1].y) & outcode(m, t[2].x, t[2].y)) == 0) {
      memcpy(r->kept + k, t, 3 * sizeof *t);
      k += 3;
    }
  }
  *n = k;
  return 0;
}

static int draw_layer(tsr_renderer *r, int slot, const tsv_layer *l, const float *xform, GLuint tex)
{
  tsr_gl *gl = &r->gl;
  const int text = slot == L_BIGTEXT || slot == L_TEXT;
  size_t n = 0;
  if (visible(r, l, xform, &n) != 0)
    return -1;
  if (n == 0)
    return 0;
  gl->BindVertexArray(r->vao[slot]);
  gl->BindBuffer(GL_ARRAY_BUFFER, r->vbo[slot]);
  /* the buffer's storage is kept and grown, not reallocated every frame */
  if (n > r->vbo_cap[slot]) {
    r->vbo_cap[slot] = n + n / 2;
    gl->BufferData(GL_ARRAY_BUFFER, (GLsizeiptr)(r->vbo_cap[slot] * sizeof(tsv_vertex)), NULL, GL_STREAM_DRAW);
  }
  gl->BufferSubData(GL_ARRAY_BUFFER, 0, (GLsizeiptr)(n * sizeof(tsv_vertex)), r->kept);
  gl->UseProgram(r->prog[text]);
  gl->UniformMatrix3fv(r->u_xform[text], 1, GL_FALSE, xform);
  if (text)
    gl->BindTexture(GL_TEXTURE_2D, tex);
  gl->DrawArrays(GL_TRIANGLES, 0, (GLsizei)n);
  return 0;
}

/* The texts of one space (world: through cam) into the two text layers, emptied first; -1 when
 * out of memory. */
static int layout_texts(tsr_renderer *r, const tsv_scene *sc, const tsv_camera *cam, int space)
{
  r->text[0].n = r->text[1].n = 0;
  r->text[0].failed = r->text[1].failed = 0;
  for (size_t i = 0; i < sc->ntexts; i++)
    if (space < 0 || (int)sc->texts[i].space == space)
      layout_text(r, cam, &sc->texts[i]);
  return r->text[0].failed || r->text[1].failed ? -1 : 0;
}

/* The tiles (compare grid): each its ground, world texts and world vertices through its camera,
 * clipped to its rectangle; then the screen layer and texts over the whole frame. */
static int draw_tiles(tsr_renderer *r, const tsv_scene *sc, const float *pix, char *err, size_t cap)
{
  tsr_gl *gl = &r->gl;
  gl->Enable(GL_SCISSOR_TEST);
  for (int k = 0; k < sc->ntiles; k++) {
    const tsv_tile *t = &sc->tile[k];
    float cam[9];
    tsv_camera_matrix(&t->cam, cam);
    if (layout_texts(r, sc, &t->cam, TSV_WORLD) != 0) {
      gl->Disable(GL_SCISSOR_TEST);
      snprintf(err, cap, "out of memory laying out text");
      return -1;
    }
    const size_t w1 = t->world1 < sc->world.n ? t->world1 : sc->world.n;
    const tsv_layer part = { .v = sc->world.v + t->world0, .n = w1 > t->world0 ? w1 - t->world0 : 0,
                             .unit_per_px = sc->world.unit_per_px, .line_scale = sc->world.line_scale };
    gl->Scissor(t->x0, t->y0, t->x1 - t->x0, t->y1 - t->y0);
    if (draw_layer(r, L_GROUND, &sc->ground, cam, r->tex[0]) != 0 ||
        draw_layer(r, L_BIGTEXT, &r->text[1], pix, r->tex[1]) != 0 ||
        draw_layer(r, L_TEXT, &r->text[0], pix, r->tex[0]) != 0 || draw_layer(r, L_WORLD, &part, cam, r->tex[0]) != 0) {
      gl->Disable(GL_SCISSOR_TEST);
      snprintf(err, cap, "out of memory culling the frame's triangles");
      return -1;
    }
  }
  gl->Disable(GL_SCISSOR_TEST);
  if (layout_texts(r, sc, &sc->cam, TSV_SCREEN) != 0) {
    snprintf(err, cap, "out of memory laying out text");
    return -1;
  }
  if (draw_layer(r, L_BIGTEXT, &r->text[1], pix, r->tex[1]) != 0 ||
      draw_layer(r, L_SCREEN, &sc->screen, pix, r->tex[0]) != 0 ||
      draw_layer(r, L_TEXT, &r->text[0], pix, r->tex[0]) != 0) {
    snprintf(err, cap, "out of memory culling the frame's triangles");
    return -1;
  }
  return 0;
}

int tsr_renderer_draw(tsr_renderer *r, const tsv_scene *sc, uint8_t *rgba, char *err, size_t cap)
{
  tsr_gl *gl = &r->gl;
  const int w = r->opt.width, h = r->opt.height;
  const double t0 = now_s();
  if (sc->ntiles == 0 && layout_texts(r, sc, &sc->cam, -1) != 0) {
    snprintf(err, cap, "out of memory laying out text");
    return -1;
  }
  float cam[9], pix[9] = { 2.0f / w, 0, 0, 0, 2.0f / h, 0, -1.0f, -1.0f, 1.0f };
  tsv_camera_matrix(&sc->cam, cam);

  gl->BindFramebuffer(GL_FRAMEBUFFER, r->fbo);
  gl->Viewport(0, 0, w, h);
  gl->ClearColor((sc->clear >> 24 & 255) / 255.0f, (sc->clear >> 16 & 255) / 255.0f,
                 (sc->clear >> 8 & 255) / 255.0f, 1.0f);
  gl->Clear(GL_COLOR_BUFFER_BIT);
  gl->Enable(GL_BLEND);
  gl->BlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
  gl->UseProgram(r->prog[1]);
  gl->ActiveTexture(GL_TEXTURE0);
  gl->Uniform1i(r->u_atlas, 0);

  if (sc->ntiles > 0) {
    const int rc = draw_tiles(r, sc, pix, err, cap);
    gl->BindVertexArray(0);
    if (rc != 0)
      return -1;
  }
  const int drawn = sc->ntiles > 0 || (draw_layer(r, L_GROUND, &sc->ground, cam, r->tex[0]) == 0
                    && draw_layer(r, L_BIGTEXT, &r->text[1], pix, r->tex[1]) == 0
                    && draw_layer(r, L_WORLD, &sc->world, cam, r->tex[0]) == 0
                    && draw_layer(r, L_SCREEN, &sc->screen, pix, r->tex[0]) == 0
                    && draw_layer(r, L_TEXT, &r->text[0], pix, r->tex[0]) == 0);
  gl->BindVertexArray(0);
  if (!drawn) {
    snprintf(err, cap, "out of memory culling the frame's triangles");
    return -1;
  }
  gl->Finish();
  const double t1 = now_s();

  GLuint read = r->fbo;
  if (r->samples > 0) {
    gl->BindFramebuffer(GL_READ_FRAMEBUFFER, r->fbo);
    gl->BindFramebuffer(GL_DRAW_FRAMEBUFFER, r->fbo_resolve);
    gl->BlitFramebuffer(0, 0, w, h, 0, 0, w, h, GL_COLOR_BUFFER_BIT, GL_NEAREST);
    read = r->fbo_resolve;
  }
  gl->BindFramebuffer(GL_READ_FRAMEBUFFER, read);
  gl->PixelStorei(GL_PACK_ALIGNMENT, 1);
  gl->ReadPixels(0, 0, w, h, GL_RGBA, GL_UNSIGNED_BYTE, rgba);
  r->draw_s = t1 - t0;
  r->read_s = now_s() - t1;
  return gl_check(r, "drawing the frame", err, cap);
}

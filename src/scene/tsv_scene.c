#include "tsv_scene.h"

#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "ts_alloc.h"
#include "ts_utf8.h"

void tsv_scene_init(tsv_scene *sc)
{
  memset(sc, 0, sizeof *sc);
  sc->ground.unit_per_px = sc->world.unit_per_px = sc->screen.unit_per_px = 1.0;
}

static void layer_free(tsv_layer *l)
{
  ts_free(l->v);
  l->v = NULL;
  l->n = l->cap = 0;
}

void tsv_scene_free(tsv_scene *sc)
{
  layer_free(&sc->ground);
  layer_free(&sc->world);
  layer_free(&sc->screen);
  ts_free(sc->texts);
  sc->texts = NULL;
  sc->ntexts = sc->text_cap = 0;
}

void tsv_scene_clear_frame(tsv_scene *sc)
{
  sc->world.n = 0;
  sc->screen.n = 0;
  sc->ntexts = 0;
  sc->ntiles = 0;
  tsv_layout_reset(&sc->layout, sc->cam.w, sc->cam.h);
  sc->world.failed = sc->screen.failed = sc->text_failed = 0;
}

int tsv_scene_failed(const tsv_scene *sc)
{
  return sc->ground.failed || sc->world.failed || sc->screen.failed || sc->text_failed;
}

static tsv_vertex *reserve(tsv_layer *l, size_t k)
{
  if (l->failed)
    return NULL;
  if (l->n + k > l->cap) {
    size_t cap = l->cap ? l->cap : 1024;
    while (cap < l->n + k)
      cap *= 2;
    tsv_vertex *v = ts_realloc(l->v, cap * sizeof *v);
    if (!v) {
      l->failed = 1;
      return NULL;
    }
    l->v = v;
    l->cap = cap;
  }
  tsv_vertex *p = l->v + l->n;
  l->n += k;
  return p;
}

static void put(tsv_vertex *v, double x, double y, double d, double hw, tsv_rgba c)
{
  v->x = (float)x;
  v->y = (float)y;
  v->u = -1.0f;
  v->v = 0.0f;
  v->d = (float)d;
  v->hw = (float)hw;
  v->rgba[0] = (uint8_t)(c >> 24);
  v->rgba[1] = (uint8_t)(c >> 16);
  v->rgba[2] = (uint8_t)(c >> 8);
  v->rgba[3] = (uint8_t)c;
}

void tsv_tri(tsv_layer *l, double x0, double y0, double x1, double y1, double x2, double y2, tsv_rgba c)
{
  tsv_vertex *v = reserve(l, 3);
  if (!v)
    return;
  put(v + 0, x0, y0, 0, TSV_FILL, c);
  put(v + 1, x1, y1, 0, TSV_FILL, c);
  put(v + 2, x2, y2, 0, TSV_FILL, c);
}

void tsv_convex(tsv_layer *l, const double *xs, const double *ys, int n, tsv_rgba c)
{
  for (int i = 1; i + 1 < n; i++)
    tsv_tri(l, xs[0], ys[0], xs[i], ys[i], xs[i + 1], ys[i + 1], c);
}

void tsv_rect(tsv_layer *l, double x0, double y0, double x1, double y1, tsv_rgba c)
{
  tsv_tri(l, x0, y0, x1, y0, x1, y1, c);
  tsv_tri(l, x0, y0, x1, y1, x0, y1, c);
}

/* A quad from a to b, half width hw [px], widened by a one-pixel fade on each side. */
static void quad(tsv_layer *l, double x0, double y0, double x1, double y1, double hw, tsv_rgba c)
{
  const double dx = x1 - x0, dy = y1 - y0, len = hypot(dx, dy);
  if (len <= 0.0)
    return;
  const double e = hw + 1.0, k = e * l->unit_per_px / len;
  const double nx = -dy * k, ny = dx * k;
  tsv_vertex *v = reserve(l, 6);
  if (!v)
    return;
  put(v + 0, x0 + nx, y0 + ny, e, hw, c);
  put(v + 1, x0 - nx, y0 - ny, -e, hw, c);
  put(v + 2, x1 - nx, y1 - ny, -e, hw, c);
  put(v + 3, x0 + nx, y0 + ny, e, hw, c);
  put(v + 4, x1 - nx, y1 - ny, -e, hw, c);
  put(v + 5, x1 + nx, y1 + ny, e, hw, c);
}

static double scaled(const tsv_layer *l, double px) { return l->line_scale > 0.0 ? px * l->line_scale : px; }

void tsv_stroke(tsv_layer *l, double x0, double y0, double x1, double y1, double width_px, tsv_rgba c)
{
  width_px = scaled(l, width_px);
  const double dx = x1 - x0, dy = y1 - y0, len = hypot(dx, dy);
  if (len <= 0.0)
    return;
  const double cap = 0.5 * width_px * l->unit_per_px / len; /* square caps */
  quad(l, x0 - dx * cap, y0 - dy * cap, x1 + dx * cap, y1 + dy * cap, 0.5 * width_px, c);
}

void tsv_polyline(tsv_layer *l, const double *xs, const double *ys, int n, double width_px, tsv_rgba c)
{
  width_px = scaled(l, width_px);
  for (int i = 0; i + 1 < n; i++)
    quad(l, xs[i], ys[i], xs[i + 1], ys[i + 1], 0.5 * width_px, c);
}

void tsv_convex_aa(tsv_layer *l, const double *xs, const double *ys, int n, tsv_rgba c)
{
  tsv_convex(l, xs, ys, n, c);
  for (int i = 0; i < n; i++) {
    const int j = (i + 1) % n;
    quad(l, xs[i], ys[i], xs[j], ys[j], 0.5, c);
  }
}

void tsv_arrow(tsv_layer *l, double x0, double y0, double x1, double y1, double width_px, double head_px, tsv_rgba c)
{
  const double dx = x1 - x0, dy = y1 - y0, len = hypot(dx, dy);
  if (len <= 0.0)
    return;
  double head = head_px * l->unit_per_px; /* callers size heads by the text size already */
  if (head > 0.6 * len)
    head = 0.6 * len;
  const double ux = dx / len, uy = dy / len;
  const double bx = x1 - ux * head, by = y1 - uy * head;
  tsv_stroke(l, x0, y0, bx, by, width_px, c); /* scaled there */
  const double hw = 0.5 * head;
  const double xs[3] = { x1, bx - uy * hw, bx + uy * hw };
  const double ys[3] = { y1, by + ux * hw, by - ux * hw };
  tsv_convex_aa(l, xs, ys, 3, c);
}

void tsv_arc(tsv_layer *l, double cx, double cy, double r, double a0, double a1, double width_px, tsv_rgba c)
{
  const double span = a1 - a0;
  int n = (int)ceil(fabs(span) / (3.0 * 3.14159265358979 / 180.0));
  if (n < 2)
    n = 2;
  if (n > 120)
    n = 120;
  double xs[121], ys[121];
  for (int i = 0; i <= n; i++) {
    const double a = a0 + span * i / n;
    xs[i] = cx + r * sin(a);
    ys[i] = cy + r * cos(a);
  }
  tsv_polyline(l, xs, ys, n + 1, width_px, c);
}

void tsv_disc(tsv_layer *l, double cx, double cy, double r, tsv_rgba c)
{
  enum { N = 24 };
  double xs[N], ys[N];
  for (int i = 0; i < N; i++) {
    xs[i] = cx + r * sin(2 * 3.14159265358979 * i / N);
    ys[i] = cy + r * cos(2 * 3.14159265358979 * i / N);
  }
  tsv_convex_aa(l, xs, ys, N, c);
}

tsv_text *tsv_text_add(tsv_scene *sc, tsv_space space, double x, double y, double size, tsv_align align,
                       tsv_rgba c, const char *fmt, ...)
{
  if (sc->text_failed)
    return NULL;
  if (sc->ntexts == sc->text_cap) {
    size_t cap = sc->text_cap ? 2 * sc->text_cap : 64;
    tsv_text *t = ts_realloc(sc->texts, cap * sizeof *t);
    if (!t) {
      sc->text_failed = 1;
      return NULL;
    }
    sc->texts = t;
    sc->text_cap = cap;
  }
  tsv_text *t = &sc->texts[sc->ntexts++];
  memset(t, 0, sizeof *t);
  t->space = space;
  t->x = x;
  t->y = y;
  t->size = size;
  t->align = align;
  t->color = c;
  va_list ap;
  va_start(ap, fmt);
  const int n = vsnprintf(t->s, sizeof t->s, fmt, ap);
  va_end(ap);
  if (n >= (int)sizeof t->s) { /* cut: not in the middle of a character, and say so */
    char full[sizeof t->s];
    memcpy(full, t->s, sizeof full);
    tsv_text_fit(t->s, sizeof t->s, full, ts_utf8_chars(full) - 1);
  }
  return t;
}

double tsv_text_width(size_t n, double size) { return (double)n * TSV_MONO_ADVANCE * size; }

double tsv_text_width_of(const char *s, double size) { return tsv_text_width(ts_utf8_chars(s), size); }

const char *tsv_text_fit(char *buf, size_t cap, const char *s, size_t max_chars)
{
  static const char ellipsis[] = "\xe2\x80\xa6"; /* U+2026 */
  if (cap == 0)
    return buf;
  const size_t total = ts_utf8_chars(s);
  const int cut = total > max_chars;
  const size_t keep = cut ? (max_chars > 0 ? max_chars - 1 : 0) : total;
  const char *p = s;
  size_t used = 0;
  for (size_t i = 0; i < keep; i++) {
    const char *q = p;
    ts_utf8_next(&q, NULL);
    const size_t len = (size_t)(q - p);
    if (used + len + (cut ? sizeof ellipsis - 1 : 0) + 1 > cap)
      break;
    memcpy(buf + used, p, len);
    used += len;
    p = q;
  }
  if (cut && max_chars > 0 && used + sizeof ellipsis <= cap) {
    memcpy(buf + used, ellipsis, sizeof ellipsis - 1);
    used += sizeof ellipsis - 1;
  }
  buf[used] = '\0';
  return buf;
}

const char *tsv_text_fit_middle(char *buf, size_t cap, const char *s, size_t max_chars)
{
  static const char ellipsis[] = "\xe2\x80\xa6"; /* U+2026 */
  const size_t total = ts_utf8_chars(s);
  if (cap == 0 || total <= max_chars || max_chars < 3)
    return tsv_text_fit(buf, cap, s, max_chars);
  /* the end gets the odd character: names that share a prefix differ at their end */
  const size_t head = (max_chars - 1) / 2, tail = max_chars - 1 - head;
  const char *p = s;
  for (size_t i = 0; i < head; i++)
    ts_utf8_next(&p, NULL);
  const char *q = p;
  for (size_t i = head; i < total - tail; i++)
    ts_utf8_next(&q, NULL);
  const size_t hb = (size_t)(p - s), tb = strlen(q);
  if (hb + sizeof ellipsis - 1 + tb + 1 > cap)
    return tsv_text_fit(buf, cap, s, max_chars); /* too small a buffer: the plain cut, whole characters */
  memcpy(buf, s, hb);
  memcpy(buf + hb, ellipsis, sizeof ellipsis - 1);
  memcpy(buf + hb + sizeof ellipsis - 1, q, tb + 1);
  return buf;
}

#include "tso_sink.h"

#include <pthread.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "ts_alloc.h"
#include "tso_png.h"

#define MAX_ENCODERS 64

/* A folder of PNG files, written from several threads at once: each write takes an encoder from
 * the sink's pool (its compressors and frame-sized buffers, kept from frame to frame) and gives it
 * back, so that there are never more encoders than threads writing at the same time. */
typedef struct png_folder {
  tso_sink base;
  char dir[4096];
  char title[128];
  int width, height, level;
  pthread_mutex_t mu;
  tso_png_encoder *idle[MAX_ENCODERS];
  int nidle;
} png_folder;

static int png_write(tso_sink *s, const uint8_t *rgba, long index, double t, char *err, size_t cap)
{
  png_folder *p = (png_folder *)s;
  char path[4200], tval[32];
  snprintf(path, sizeof path, "%s/frame_%06ld.png", p->dir, index);
  snprintf(tval, sizeof tval, "%.6f", t);
  const tso_png_text text[3] = { { "Software", "taxisim" }, { "Scenario", p->title }, { "Time_s", tval } };
  pthread_mutex_lock(&p->mu);
  tso_png_encoder *enc = p->nidle > 0 ? p->idle[--p->nidle] : NULL;
  pthread_mutex_unlock(&p->mu);
  if (!enc && !(enc = tso_png_encoder_create(p->level))) {
    snprintf(err, cap, "%.4000s: out of memory for a PNG encoder", path);
    return -1;
  }
  const int rc = tso_png_encode(enc, path, rgba, p->width, p->height, text, 3, err, cap);
  pthread_mutex_lock(&p->mu);
  if (p->nidle < MAX_ENCODERS)
    p->idle[p->nidle++] = enc;
  else
    tso_png_encoder_free(enc);
  pthread_mutex_unlock(&p->mu);
  return rc;
}

static int png_finish(tso_sink *s, int ok, char *err, size_t cap)
{
  (void)err;
  (void)cap;
  png_folder *p = (png_folder *)s;
  for (int i = 0; i < p->nidle; i++)
    tso_png_encoder_free(p->idle[i]);
  pthread_mutex_destroy(&p->mu);
  ts_free(p);
  return ok ? 0 : -2;
}

static int plain_finish(tso_sink *s, int ok, char *err, size_t cap)
{
  (void)err;
  (void)cap;
  ts_free(s);
  return ok ? 0 : -2;
}

tso_sink *tso_sink_png_folder(const char *dir, const char *title, int width, int height, int level, char *err,
                              size_t cap)
{
  png_folder *p = ts_calloc(1, sizeof *p);
  if (!p) {
    snprintf(err, cap, "out of memory");
    return NULL;
  }
  if (strlen(dir) >= sizeof p->dir - 32) {
    snprintf(err, cap, "%.200s...: path too long", dir);
    ts_free(p);
    return NULL;
  }
  p->base = (tso_sink){ "PNG", 0, png_write, png_finish };
  pthread_mutex_init(&p->mu, NULL);
  snprintf(p->dir, sizeof p->dir, "%s", dir);
  snprintf(p->title, sizeof p->title, "%s", title ? title : "");
  p->width = width;
  p->height = height;
  p->level = level;
  return &p->base;
}

typedef struct callback {
  tso_sink base;
  int (*fn)(void *user, const uint8_t *rgba, long index, double t);
  void *user;
} callback;

static int callback_write(tso_sink *s, const uint8_t *rgba, long index, double t, char *err, size_t cap)
{
  callback *c = (callback *)s;
  if (c->fn(c->user, rgba, index, t) == 0)
    return 0;
  snprintf(err, cap, "frame %ld was refused", index);
  return -1;
}

tso_sink *tso_sink_callback(int (*fn)(void *user, const uint8_t *rgba, long index, double t), void *user)
{
  callback *c = ts_calloc(1, sizeof *c);
  if (!c)
    return NULL;
  c->base = (tso_sink){ "frames", 1, callback_write, plain_finish };
  c->fn = fn;
  c->user = user;
  return &c->base;
}

void tso_sink_abandon(tso_sink *s)
{
  char err[8];
  if (s)
    s->finish(s, 0, err, sizeof err);
}

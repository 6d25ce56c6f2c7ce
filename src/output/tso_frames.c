#include "tso_frames.h"

#include <pthread.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "tso_png.h"

#define MAX_THREADS 64

typedef struct slot {
  uint8_t *rgba;
  long index;
  double t;
  int pending;                  /* consumers still to see this frame */
} slot;

typedef struct fifo {
  int *k, head, len;
} fifo;

struct tso_frames {
  tso_frames_options opt;
  pthread_mutex_t mu;
  pthread_cond_t cv_free, cv_png, cv_video;
  slot *slots;
  int nslots;
  int *free_list, nfree;
  fifo png, video;
  int stopping, failed;
  long png_done, video_done;
  char err[600];
  pthread_t th[MAX_THREADS + 1];
  int nthreads;
};

static void fifo_push(tso_frames *fp, fifo *q, int k)
{
  q->k[(q->head + q->len) % fp->nslots] = k;
  q->len++;
}

static int fifo_pop(tso_frames *fp, fifo *q)
{
  const int k = q->k[q->head];
  q->head = (q->head + 1) % fp->nslots;
  q->len--;
  return k;
}

/* Called with the lock held once a consumer is done with slot k. */
static void release(tso_frames *fp, int k, int rc, const char *err)
{
  if (rc != 0 && !fp->failed) {
    fp->failed = 1;
    snprintf(fp->err, sizeof fp->err, "%s", err);
  }
  if (--fp->slots[k].pending == 0) {
    fp->free_list[fp->nfree++] = k;
    pthread_cond_broadcast(&fp->cv_free);
  }
}

static void *png_worker(void *arg)
{
  tso_frames *fp = arg;
  char path[4096], tval[32], err[600];
  /* this thread's compressor and buffers, reused for every frame it writes */
  tso_png_encoder *enc = tso_png_encoder_create(fp->opt.png_level);
  for (;;) {
    pthread_mutex_lock(&fp->mu);
    while (fp->png.len == 0 && !fp->stopping)
      pthread_cond_wait(&fp->cv_png, &fp->mu);
    if (fp->png.len == 0) {
      pthread_mutex_unlock(&fp->mu);
      tso_png_encoder_free(enc);
      return NULL;
    }
    const int k = fifo_pop(fp, &fp->png);
    const int skip = fp->failed;
    pthread_mutex_unlock(&fp->mu);

    int rc = 0;
    if (!skip) {
      slot *s = &fp->slots[k];
      snprintf(path, sizeof path, "%s/frame_%06ld.png", fp->opt.dir, s->index);
      snprintf(tval, sizeof tval, "%.6f", s->t);
      const tso_png_text text[3] = { { "Software", "taxisim" }, { "Scenario", fp->opt.scenario },
                                     { "Time_s", tval } };
      if (enc)
        rc = tso_png_encode(enc, path, s->rgba, fp->opt.width, fp->opt.height, text, 3, err, sizeof err);
      else {
        snprintf(err, sizeof err, "%.500s: out of memory", path);
        rc = -1;
      }
    }
    pthread_mutex_lock(&fp->mu);
    if (rc == 0 && !skip)
      fp->png_done++;
    release(fp, k, rc, err);
    pthread_mutex_unlock(&fp->mu);
  }
}

/* One thread, frames in submission order: the video stream needs them in sequence. */
static void *video_writer(void *arg)
{
  tso_frames *fp = arg;
  for (;;) {
    pthread_mutex_lock(&fp->mu);
    while (fp->video.len == 0 && !fp->stopping)
      pthread_cond_wait(&fp->cv_video, &fp->mu);
    if (fp->video.len == 0) {
      pthread_mutex_unlock(&fp->mu);
      return NULL;
    }
    const int k = fifo_pop(fp, &fp->video);
    const int skip = fp->failed;
    pthread_mutex_unlock(&fp->mu);
    const int rc = skip ? 0 : tso_video_write(fp->opt.video, fp->slots[k].rgba);
    pthread_mutex_lock(&fp->mu);
    if (rc == 0 && !skip)
      fp->video_done++;
    release(fp, k, rc, "ffmpeg stopped reading frames");
    pthread_mutex_unlock(&fp->mu);
  }
}

tso_frames *tso_frames_start(const tso_frames_options *opt, char *err, size_t cap)
{
  tso_frames *fp = calloc(1, sizeof *fp);
  if (!fp) {
    snprintf(err, cap, "out of memory");
    return NULL;
  }
  fp->opt = *opt;
  int threads = 0;
  if (opt->dir) {
    threads = opt->threads > 0 ? opt->threads : (int)sysconf(_SC_NPROCESSORS_ONLN);
    if (threads < 1)
      threads = 1;
    if (threads > MAX_THREADS)
      threads = MAX_THREADS;
  }
  fp->nslots = opt->slots > 0 ? opt->slots : threads + 2 + (opt->video ? 1 : 0);
  fp->slots = calloc((size_t)fp->nslots, sizeof *fp->slots);
  fp->free_list = calloc((size_t)fp->nslots, sizeof *fp->free_list);
  fp->png.k = calloc((size_t)fp->nslots, sizeof(int));
  fp->video.k = calloc((size_t)fp->nslots, sizeof(int));
  int ok = fp->slots && fp->free_list && fp->png.k && fp->video.k;
  for (int i = 0; ok && i < fp->nslots; i++) {
    fp->slots[i].rgba = malloc((size_t)opt->width * (size_t)opt->height * 4);
    ok = fp->slots[i].rgba != NULL;
    fp->free_list[fp->nfree++] = i;
  }
  pthread_mutex_init(&fp->mu, NULL);
  pthread_cond_init(&fp->cv_free, NULL);
  pthread_cond_init(&fp->cv_png, NULL);
  pthread_cond_init(&fp->cv_video, NULL);
  for (int i = 0; ok && i < threads; i++) {
    ok = pthread_create(&fp->th[fp->nthreads], NULL, png_worker, fp) == 0;
    fp->nthreads += ok;
  }
  if (ok && opt->video) {
    ok = pthread_create(&fp->th[fp->nthreads], NULL, video_writer, fp) == 0;
    fp->nthreads += ok;
  }
  if (!ok) {
    snprintf(err, cap, "cannot start the frame encoders (out of memory or threads)");
    tso_frames_finish(fp, NULL, 0);
    return NULL;
  }
  return fp;
}

uint8_t *tso_frames_acquire(tso_frames *fp)
{
  pthread_mutex_lock(&fp->mu);
  while (fp->nfree == 0 && !fp->failed)
    pthread_cond_wait(&fp->cv_free, &fp->mu);
  uint8_t *buf = NULL;
  if (!fp->failed)
    buf = fp->slots[fp->free_list[--fp->nfree]].rgba;
  pthread_mutex_unlock(&fp->mu);
  return buf;
}

void tso_frames_submit(tso_frames *fp, uint8_t *buf, long index, double t)
{
  pthread_mutex_lock(&fp->mu);
  int k = 0;
  while (fp->slots[k].rgba != buf)
    k++;
  slot *s = &fp->slots[k];
  s->index = index;
  s->t = t;
  s->pending = (fp->opt.dir ? 1 : 0) + (fp->opt.video ? 1 : 0);
  if (s->pending == 0)
    fp->free_list[fp->nfree++] = k;
  if (fp->opt.dir) {
    fifo_push(fp, &fp->png, k);
    pthread_cond_signal(&fp->cv_png);
  }
  if (fp->opt.video) {
    fifo_push(fp, &fp->video, k);
    pthread_cond_signal(&fp->cv_video);
  }
  pthread_mutex_unlock(&fp->mu);
}

void tso_frames_progress(tso_frames *fp, long *png_done, long *video_done)
{
  pthread_mutex_lock(&fp->mu);
  *png_done = fp->png_done;
  *video_done = fp->video_done;
  pthread_mutex_unlock(&fp->mu);
}

int tso_frames_finish(tso_frames *fp, char *err, size_t cap)
{
  pthread_mutex_lock(&fp->mu);
  fp->stopping = 1;
  pthread_cond_broadcast(&fp->cv_png);
  pthread_cond_broadcast(&fp->cv_video);
  pthread_mutex_unlock(&fp->mu);
  for (int i = 0; i < fp->nthreads; i++)
    pthread_join(fp->th[i], NULL);
  const int failed = fp->failed;
  if (failed && err)
    snprintf(err, cap, "%s", fp->err);
  for (int i = 0; fp->slots && i < fp->nslots; i++)
    free(fp->slots[i].rgba);
  free(fp->slots);
  free(fp->free_list);
  free(fp->png.k);
  free(fp->video.k);
  pthread_mutex_destroy(&fp->mu);
  pthread_cond_destroy(&fp->cv_free);
  pthread_cond_destroy(&fp->cv_png);
  pthread_cond_destroy(&fp->cv_video);
  free(fp);
  return failed ? -1 : 0;
}

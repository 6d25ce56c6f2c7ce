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
} slot;

struct tso_frames {
  tso_frames_options opt;
  pthread_mutex_t mu;
  pthread_cond_t cv_free, cv_work;
  slot *slots;
  int nslots;
  int *free_list, nfree;        /* indices of free slots */
  int *queue, qhead, qlen;      /* FIFO of slots to encode */
  int busy;                     /* slots being encoded */
  int stopping, failed;
  long done;
  char err[600];
  pthread_t th[MAX_THREADS];
  int nthreads;
};

static void *worker(void *arg)
{
  tso_frames *fp = arg;
  char path[4096], tval[32], err[600];
  for (;;) {
    pthread_mutex_lock(&fp->mu);
    while (fp->qlen == 0 && !fp->stopping)
      pthread_cond_wait(&fp->cv_work, &fp->mu);
    if (fp->qlen == 0) {
      pthread_mutex_unlock(&fp->mu);
      return NULL;
    }
    const int k = fp->queue[fp->qhead];
    fp->qhead = (fp->qhead + 1) % fp->nslots;
    fp->qlen--;
    fp->busy++;
    const int skip = fp->failed;
    pthread_mutex_unlock(&fp->mu);

    int rc = 0;
    if (!skip) {
      slot *s = &fp->slots[k];
      snprintf(path, sizeof path, "%s/frame_%06ld.png", fp->opt.dir, s->index);
      snprintf(tval, sizeof tval, "%.6f", s->t);
      const tso_png_text text[3] = { { "Software", "taxisim" }, { "Scenario", fp->opt.scenario },
                                     { "Time_s", tval } };
      rc = tso_png_write(path, s->rgba, fp->opt.width, fp->opt.height, fp->opt.png_level, text, 3, err, sizeof err);
    }
    pthread_mutex_lock(&fp->mu);
    fp->busy--;
    if (rc != 0 && !fp->failed) {
      fp->failed = 1;
      snprintf(fp->err, sizeof fp->err, "%s", err);
    }
    if (rc == 0 && !skip)
      fp->done++;
    fp->free_list[fp->nfree++] = k;
    pthread_cond_broadcast(&fp->cv_free);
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
  int threads = opt->threads > 0 ? opt->threads : (int)sysconf(_SC_NPROCESSORS_ONLN);
  if (threads < 1)
    threads = 1;
  if (threads > MAX_THREADS)
    threads = MAX_THREADS;
  fp->nslots = opt->slots > 0 ? opt->slots : threads + 2;
  fp->slots = calloc((size_t)fp->nslots, sizeof *fp->slots);
  fp->free_list = calloc((size_t)fp->nslots, sizeof *fp->free_list);
  fp->queue = calloc((size_t)fp->nslots, sizeof *fp->queue);
  int ok = fp->slots && fp->free_list && fp->queue;
  for (int i = 0; ok && i < fp->nslots; i++) {
    fp->slots[i].rgba = malloc((size_t)opt->width * (size_t)opt->height * 4);
    ok = fp->slots[i].rgba != NULL;
    fp->free_list[fp->nfree++] = i;
  }
  pthread_mutex_init(&fp->mu, NULL);
  pthread_cond_init(&fp->cv_free, NULL);
  pthread_cond_init(&fp->cv_work, NULL);
  for (int i = 0; ok && i < threads; i++) {
    ok = pthread_create(&fp->th[i], NULL, worker, fp) == 0;
    if (ok)
      fp->nthreads++;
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
  fp->slots[k].index = index;
  fp->slots[k].t = t;
  fp->queue[(fp->qhead + fp->qlen) % fp->nslots] = k;
  fp->qlen++;
  pthread_cond_signal(&fp->cv_work);
  pthread_mutex_unlock(&fp->mu);
}

long tso_frames_done(tso_frames *fp)
{
  pthread_mutex_lock(&fp->mu);
  long d = fp->done;
  pthread_mutex_unlock(&fp->mu);
  return d;
}

int tso_frames_finish(tso_frames *fp, char *err, size_t cap)
{
  pthread_mutex_lock(&fp->mu);
  fp->stopping = 1;
  pthread_cond_broadcast(&fp->cv_work);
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
  free(fp->queue);
  pthread_mutex_destroy(&fp->mu);
  pthread_cond_destroy(&fp->cv_free);
  pthread_cond_destroy(&fp->cv_work);
  free(fp);
  return failed ? -1 : 0;
}

#include "tso_frames.h"

#include <pthread.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "ts_alloc.h"

#define MAX_THREADS 64

typedef struct slot {
  uint8_t *rgba;
  long index;
  double t;
  int pending;                  /* sinks still to take this frame */
} slot;

/* a ring of (slot, sink) jobs; capacity slots * sinks */
typedef struct queue {
  int *slot, *sink, head, len, cap;
} queue;

struct tso_frames {
  tso_frames_options opt;
  pthread_mutex_t mu;
  pthread_cond_t cv_free, cv_work;
  slot *slots;
  int nslots;
  int *free_list, nfree;
  queue parallel;               /* jobs of the parallel sinks, for the worker pool */
  queue ordered[TSO_FRAMES_MAX_SINKS]; /* per ordered sink, in submission order */
  pthread_cond_t cv_ordered[TSO_FRAMES_MAX_SINKS];
  int stopping, failed, failed_sink;
  long done[TSO_FRAMES_MAX_SINKS];
  char err[600];
  pthread_t th[MAX_THREADS + TSO_FRAMES_MAX_SINKS];
  int nthreads;
};

typedef struct writer_arg {
  tso_frames *fp;
  int sink;
} writer_arg;

static void push(queue *q, int k, int sink)
{
  const int at = (q->head + q->len) % q->cap;
  q->slot[at] = k;
  q->sink[at] = sink;
  q->len++;
}

static void pop(queue *q, int *k, int *sink)
{
  *k = q->slot[q->head];
  *sink = q->sink[q->head];
  q->head = (q->head + 1) % q->cap;
  q->len--;
}

static int queue_init(queue *q, int cap)
{
  q->cap = cap;
  q->slot = ts_calloc((size_t)cap, sizeof(int));
  q->sink = ts_calloc((size_t)cap, sizeof(int));
  return q->slot && q->sink;
}

static void queue_free(queue *q)
{
  ts_free(q->slot);
  ts_free(q->sink);
}

/* Called with the lock held once sink `sink` is done with slot k (written: it took the frame). */
static void release(tso_frames *fp, int k, int sink, int rc, int written, const char *err)
{
  if (rc != 0 && !fp->failed) {
    fp->failed = 1;
    fp->failed_sink = sink;
    snprintf(fp->err, sizeof fp->err, "%s", err);
  }
  if (written)
    fp->done[sink]++;
  if (--fp->slots[k].pending == 0) {
    fp->free_list[fp->nfree++] = k;
    pthread_cond_broadcast(&fp->cv_free);
  }
}

/* Takes a job from q (waiting on cv), runs it, releases the slot; returns when stopped and empty. */
static void serve(tso_frames *fp, queue *q, pthread_cond_t *cv)
{
  char err[600];
  for (;;) {
    pthread_mutex_lock(&fp->mu);
    while (q->len == 0 && !fp->stopping)
      pthread_cond_wait(cv, &fp->mu);
    if (q->len == 0) {
      pthread_mutex_unlock(&fp->mu);
      return;
    }
    int k, sink;
    pop(q, &k, &sink);
    const int skip = fp->failed; /* after a failure the rest is drained, not written */
    pthread_mutex_unlock(&fp->mu);
    int rc = 0;
    err[0] = '\0';
    if (!skip) {
      tso_sink *s = fp->opt.sinks[sink];
      rc = s->write(s, fp->slots[k].rgba, fp->slots[k].index, fp->slots[k].t, err, sizeof err);
    }
    pthread_mutex_lock(&fp->mu);
    release(fp, k, sink, rc, !skip && rc == 0, err);
    pthread_mutex_unlock(&fp->mu);
  }
}

static void *worker(void *arg)
{
  tso_frames *fp = arg;
  serve(fp, &fp->parallel, &fp->cv_work);
  return NULL;
}

static void *writer(void *arg)
{
  writer_arg *w = arg;
  tso_frames *fp = w->fp;
  const int sink = w->sink;
  ts_free(w);
  serve(fp, &fp->ordered[sink], &fp->cv_ordered[sink]);
  return NULL;
}

tso_frames *tso_frames_start(const tso_frames_options *opt, char *err, size_t cap)
{
  tso_frames *fp = ts_calloc(1, sizeof *fp);
  if (!fp) {
    snprintf(err, cap, "out of memory");
    return NULL;
  }
  fp->opt = *opt;
  int nparallel = 0, nordered = 0;
  for (int i = 0; i < opt->nsinks; i++)
    opt->sinks[i]->ordered ? nordered++ : nparallel++;
  int threads = 0;
  if (nparallel) {
    threads = opt->threads > 0 ? opt->threads : (int)sysconf(_SC_NPROCESSORS_ONLN);
    threads = threads < 1 ? 1 : threads > MAX_THREADS ? MAX_THREADS : threads;
  }
  fp->nslots = opt->slots > 0 ? opt->slots : threads + 2 + nordered;
  const int jobs = fp->nslots * (opt->nsinks > 0 ? opt->nsinks : 1);
  fp->slots = ts_calloc((size_t)fp->nslots, sizeof *fp->slots);
  fp->free_list = ts_calloc((size_t)fp->nslots, sizeof *fp->free_list);
  int ok = fp->slots && fp->free_list && queue_init(&fp->parallel, jobs);
  for (int i = 0; i < opt->nsinks; i++)
    ok = ok && queue_init(&fp->ordered[i], fp->nslots);
  for (int i = 0; ok && i < fp->nslots; i++) {
    fp->slots[i].rgba = ts_malloc((size_t)opt->width * (size_t)opt->height * 4);
    ok = fp->slots[i].rgba != NULL;
    fp->free_list[fp->nfree++] = i;
  }
  pthread_mutex_init(&fp->mu, NULL);
  pthread_cond_init(&fp->cv_free, NULL);
  pthread_cond_init(&fp->cv_work, NULL);
  for (int i = 0; i < TSO_FRAMES_MAX_SINKS; i++)
    pthread_cond_init(&fp->cv_ordered[i], NULL);
  for (int i = 0; ok && i < threads; i++) {
    ok = pthread_create(&fp->th[fp->nthreads], NULL, worker, fp) == 0;
    fp->nthreads += ok;
  }
  for (int i = 0; ok && i < opt->nsinks; i++) {
    if (!opt->sinks[i]->ordered)
      continue;
    writer_arg *w = ts_malloc(sizeof *w);
    ok = w != NULL;
    if (ok) {
      *w = (writer_arg){ fp, i };
      ok = pthread_create(&fp->th[fp->nthreads], NULL, writer, w) == 0;
      if (!ok)
        ts_free(w);
    }
    fp->nthreads += ok;
  }
  if (!ok) {
    snprintf(err, cap, "cannot start the frame encoders (out of memory or threads)");
    tso_frames_finish(fp, NULL, 0, NULL);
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
  s->pending = fp->opt.nsinks;
  if (s->pending == 0)
    fp->free_list[fp->nfree++] = k;
  for (int i = 0; i < fp->opt.nsinks; i++) {
    if (fp->opt.sinks[i]->ordered) {
      push(&fp->ordered[i], k, i);
      pthread_cond_signal(&fp->cv_ordered[i]);
    } else {
      push(&fp->parallel, k, i);
      pthread_cond_signal(&fp->cv_work);
    }
  }
  pthread_mutex_unlock(&fp->mu);
}

void tso_frames_progress(tso_frames *fp, long *done)
{
  pthread_mutex_lock(&fp->mu);
  for (int i = 0; i < fp->opt.nsinks; i++)
    done[i] = fp->done[i];
  pthread_mutex_unlock(&fp->mu);
}

int tso_frames_finish(tso_frames *fp, char *err, size_t cap, int *failed_sink)
{
  pthread_mutex_lock(&fp->mu);
  fp->stopping = 1;
  pthread_cond_broadcast(&fp->cv_work);
  for (int i = 0; i < TSO_FRAMES_MAX_SINKS; i++)
    pthread_cond_broadcast(&fp->cv_ordered[i]);
  pthread_mutex_unlock(&fp->mu);
  for (int i = 0; i < fp->nthreads; i++)
    pthread_join(fp->th[i], NULL);
  const int failed = fp->failed;
  if (failed && err)
    snprintf(err, cap, "%s", fp->err);
  if (failed && failed_sink)
    *failed_sink = fp->failed_sink;
  for (int i = 0; fp->slots && i < fp->nslots; i++)
    ts_free(fp->slots[i].rgba);
  ts_free(fp->slots);
  ts_free(fp->free_list);
  queue_free(&fp->parallel);
  for (int i = 0; i < TSO_FRAMES_MAX_SINKS; i++) {
    queue_free(&fp->ordered[i]);
    pthread_cond_destroy(&fp->cv_ordered[i]);
  }
  pthread_mutex_destroy(&fp->mu);
  pthread_cond_destroy(&fp->cv_free);
  pthread_cond_destroy(&fp->cv_work);
  ts_free(fp);
  return failed ? -1 : 0;
}

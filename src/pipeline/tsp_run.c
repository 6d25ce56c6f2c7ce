#include "tsp_run.h"

#include <dirent.h>
#include <fcntl.h>
#include <math.h>
#include <errno.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/file.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include "tso_acmi.h"
#include "tso_file.h"
#include "tso_png.h"
#include "tsp_simulate.h"

static int join(char *buf, size_t cap, const char *dir, const char *name, char *err, size_t ecap)
{
  const int n = snprintf(buf, cap, "%s/%s", dir, name);
  if (n < 0 || (size_t)n >= cap) {
    snprintf(err, ecap, "%.200s...: path too long", dir);
    return -1;
  }
  return 0;
}

int tsp_make_dir(const char *path, char *err, size_t cap)
{
  char buf[4096];
  if (strlen(path) >= sizeof buf) {
    snprintf(err, cap, "%.200s...: path too long", path);
    return -1;
  }
  snprintf(buf, sizeof buf, "%s", path);
  for (char *p = buf + 1;; p++) {
    const int end = *p == '\0';
    if (*p == '/' || end) {
      *p = '\0';
      if (mkdir(buf, 0777) != 0 && errno != EEXIST) {
        snprintf(err, cap, "%s: cannot create the folder: %s", buf, strerror(errno));
        return -1;
      }
      if (end)
        return 0;
      *p = '/';
    }
  }
}

/* Two runs writing one folder at once would mix their frames and write one temporary video
 * (found: a video ffprobe rejects beside the other run's frames). The folder itself is locked
 * (flock on its descriptor: no lock file left behind, released when the process ends however it
 * ends). Returns the descriptor to close when done, or -1 with the reason in err. */
static int lock_folder(const char *dir, char *err, size_t cap)
{
  const int fd = open(dir, O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0) {
    snprintf(err, cap, "%s: cannot open the folder: %s", dir, strerror(errno));
    return -1;
  }
  if (flock(fd, LOCK_EX | LOCK_NB) != 0) {
    const int e = errno;
    close(fd);
    if (e == EWOULDBLOCK)
      snprintf(err, cap, "%s: another taxisim run is writing this folder; wait for it to end, or give "
                         "this run another -o folder", dir);
    else
      snprintf(err, cap, "%s: cannot lock the folder: %s", dir, strerror(e));
    return -1;
  }
  return fd;
}

static void unlock_folder(int fd)
{
  if (fd >= 0)
    close(fd);
}

int tsp_run_folder(const tsp_run_options *o, const char *name, char *buf, size_t cap, char *err, size_t ecap)
{
  return join(buf, cap, o->out_dir, name, err, ecap);
}

tsp_run_options tsp_run_defaults(void)
{
  return (tsp_run_options){ .out_dir = "out", .png_level = TSO_PNG_FRAME_LEVEL, .start = 0, .end = NAN, .speed = 1,
                            .look = { .title_card_s = 2 }, .codec = TSO_CODEC_H264, .crf = -1 };
}

tsp_timeline tsp_run_timeline(const tsc_scenario *sc, const tsp_run_options *o)
{
  /* with --start, the title card comes before the window, on frames of its own */
  tsp_timeline t = { o->start, isnan(o->end) ? sc->model.duration : o->end, sc->render.fps, o->speed,
                     o->start > 0 ? o->look.title_card_s : 0.0 };
  return t;
}

/* frame_NNNNNN.png, or the temporary of one (.frame_NNNNNN.png.tmp.XXXXXX) */
static int is_frame_file(const char *n)
{
  const char *p = n[0] == '.' ? n + 1 : n;
  if (strncmp(p, "frame_", 6) != 0)
    return 0;
  p += 6;
  const size_t digits = strspn(p, "0123456789");
  if (digits < 6 || strncmp(p + digits, ".png", 4) != 0)
    return 0;
  return n[0] == '.' ? strncmp(p + digits + 4, ".tmp.", 5) == 0 : p[digits + 4] == '\0';
}

/* What an earlier run left in dir (frames, videos of either codec, the ACMI file, ffmpeg's log,
 * partial videos): it would stand beside this run's outputs as if it were theirs. Files that
 * taxisim never makes are left alone. */
static void remove_earlier_outputs(const char *dir, const char *name)
{
  static const char *const made[] = { "%s/%s.mp4", "%s/%s.webm", "%s/%s.acmi", "%s/.%s.mp4.partial",
                                      "%s/.%s.webm.partial", NULL };
  char path[4720];
  for (int i = 0; made[i]; i++) {
    snprintf(path, sizeof path, made[i], dir, name);
    unlink(path);
  }
  snprintf(path, sizeof path, "%s/ffmpeg.log", dir);
  unlink(path);
  char frames[4400];
  snprintf(frames, sizeof frames, "%s/frames", dir);
  DIR *d = opendir(frames);
  if (!d)
    return;
  struct dirent *e;
  while ((e = readdir(d)))
    if (is_frame_file(e->d_name)) {
      snprintf(path, sizeof path, "%s/%s", frames, e->d_name);
      unlink(path);
    }
  closedir(d);
  rmdir(frames); /* only if nothing else is in it */
}

/* The trajectory and summary of an earlier run, when this run could not write its own. */
static void remove_earlier_results(const char *dir)
{
  char path[4608];
  snprintf(path, sizeof path, "%s/trajectory.csv", dir);
  unlink(path);
  snprintf(path, sizeof path, "%s/summary.json", dir);
  unlink(path);
}

/* Prepares DIR/NAME, locks it (*lock: the descriptor to unlock_folder when done) and simulates
 * into it. */
static int simulate_into(const tsc_scenario *sc, const tsp_run_options *o, char *dir, size_t dcap,
                         ts_trajectory *tr, ts_stats *st, int *lock, char *err, size_t cap)
{
  char csv[4400], sum[4400];
  *lock = -1;
  if (tsp_run_folder(o, sc->name, dir, dcap, err, cap) != 0 || tsp_make_dir(dir, err, cap) != 0
      || join(csv, sizeof csv, dir, "trajectory.csv", err, cap) != 0
      || join(sum, sizeof sum, dir, "summary.json", err, cap) != 0 || (*lock = lock_folder(dir, err, cap)) < 0)
    return -1;
  remove_earlier_outputs(dir, sc->name);
  const tsp_sim_files files = { csv, sum };
  ts_stats own;
  const int r = tsp_simulate(sc, &files, tr, st ? st : &own, o->render.interrupted, o->render.user, err, cap);
  if (r != 0)
    remove_earlier_results(dir);
  char warning[512];
  if (r == 0 && o->warn && tso_summary_warning(st ? st : &own, warning, sizeof warning))
    o->warn(o->render.user, sc->name, warning);
  return r;
}

/* The sinks of a run into dir: the PNG folder and the video, as chosen. */
static int make_sinks(const tsp_run_options *o, const char *dir, const char *name, const tsc_render *rs,
                      tso_sink **sinks, int *n, char *err, size_t cap)
{
  *n = 0;
  if (!o->no_frames) {
    char frames[4400];
    if (join(frames, sizeof frames, dir, "frames", err, cap) != 0 || tsp_make_dir(frames, err, cap) != 0)
      return -1;
    if (!(sinks[*n] = tso_sink_png_folder(frames, name, rs->width, rs->height, o->png_level, err, cap)))
      return -1;
    (*n)++;
  }
  if (!o->no_video) {
    char vpath[4400], vname[128], lpath[4400];
    snprintf(vname, sizeof vname, "%s.%s", name, o->codec == TSO_CODEC_VP9 ? "webm" : "mp4");
    if (join(vpath, sizeof vpath, dir, vname, err, cap) != 0
        || join(lpath, sizeof lpath, dir, "ffmpeg.log", err, cap) != 0) {
      for (int i = 0; i < *n; i++)
        tso_sink_abandon(sinks[i]);
      return -1;
    }
    tso_video_options vo = { o->ffmpeg, vpath, lpath, rs->width, rs->height, rs->fps, o->codec,
                             o->crf, o->preset, 0 };
    if (!(sinks[*n] = tso_video_sink(&vo, err, cap))) {
      for (int i = 0; i < *n; i++)
        tso_sink_abandon(sinks[i]);
      return -1;
    }
    (*n)++;
  }
  return 0;
}

static int render_into(const tsp_show *show, const tsp_run_options *o, const char *dir, char *err, size_t cap)
{
  tso_sink *sinks[TSP_MAX_SINKS];
  int n = 0;
  if (make_sinks(o, dir, show->name, &show->cases[0].sc->render, sinks, &n, err, cap) != 0)
    return -1;
  if (n == 0)
    return 0;
  return tsp_render(show, &o->render, sinks, n, err, cap);
}

/* The Tacview file, at the frame times of the video (start + k speed / fps). */
static int write_acmi(const tsc_scenario *sc, const tsp_timeline *tl, const ts_trajectory *tr, const char *dir,
                      char *err, size_t cap)
{
  char name[128], path[4400];
  snprintf(name, sizeof name, "%s.acmi", sc->name);
  if (join(path, sizeof path, dir, name, err, cap) != 0)
    return -1;
  const tso_acmi_place place = { sc->latitude, sc->longitude, sc->location_heading, sc->model.env.elevation };
  tso_file f;
  if (tso_file_open(&f, path, err, cap) != 0)
    return -1;
  /* one ACMI frame per video frame, stamped with the video's clock (so slow motion stays in step);
   * the title card's frames before the window hold its first instant, as the video does */
  const long lead = tsp_timeline_lead_frames(tl);
  if (tso_acmi_write(f.f, &place, sc->name, sc->aircraft.name, tr, tsp_timeline_time(tl, lead) - lead * tsp_timeline_speed(tl) / tl->fps,
                     tsp_timeline_speed(tl) / tl->fps, 1.0 / tl->fps, tsp_timeline_frames(tl), lead) < 0) {
    const int saved = errno;
    tso_file_abort(&f);
    snprintf(err, cap, "%s: write failed: %s", path, strerror(saved));
    return -1;
  }
  return tso_file_commit(&f, err, cap);
}

int tsp_run_one(const tsc_scenario *sc, const tsp_run_options *o, char *err, size_t cap)
{
  char dir[4200];
  ts_trajectory tr = { 0 };
  ts_stats st;
  int lock;
  int r = simulate_into(sc, o, dir, sizeof dir, &tr, &st, &lock, err, cap);
  tsp_show show = tsp_show_one(sc, &tr, &st);
  show.timeline = tsp_run_timeline(sc, o);
  show.look = o->look;
  if (r == 0)
    r = render_into(&show, o, dir, err, cap);
  if (r == 0 && o->acmi)
    r = write_acmi(sc, &show.timeline, &tr, dir, err, cap);
  unlock_folder(lock);
  ts_trajectory_free(&tr);
  return r;
}

int tsp_run_compare(const tsc_scenario *sc, int n, const tsp_run_options *o, char *err, size_t cap)
{
  if (n < 2 || n > TSP_MAX_CASES) {
    snprintf(err, cap, "compare takes 2 to %d scenarios (%d given)", TSP_MAX_CASES, n);
    return -1;
  }
  ts_trajectory tr[TSP_MAX_CASES] = { { 0 } };
  tsp_show show = { .name = "compare", .ncases = n, .look = o->look };
  char dir[4200];
  int r = 0;
  double longest = 0;
  int lock = -1;
  for (int i = 0; i < n && r == 0; i++) {
    r = simulate_into(&sc[i], o, dir, sizeof dir, &tr[i], NULL, &lock, err, cap);
    unlock_folder(lock); /* each case's folder while it is written; then the compare folder's */
    lock = -1;
    show.cases[i] = (tsp_case){ &sc[i], &tr[i], NULL };
    longest = fmax(longest, sc[i].model.duration);
  }
  show.timeline = (tsp_timeline){ o->start, isnan(o->end) ? longest : o->end, sc[0].render.fps, o->speed,
                                  o->start > 0 ? o->look.title_card_s : 0.0 };
  if (r == 0)
    r = tsp_run_folder(o, "compare", dir, sizeof dir, err, cap);
  if (r == 0)
    r = tsp_make_dir(dir, err, cap);
  if (r == 0 && (lock = lock_folder(dir, err, cap)) < 0)
    r = -1;
  if (r == 0) {
    remove_earlier_outputs(dir, "compare");
    r = render_into(&show, o, dir, err, cap);
  }
  unlock_folder(lock);
  for (int i = 0; i < n; i++)
    ts_trajectory_free(&tr[i]);
  return r;
}

/* A child's render callbacks: its progress goes to its slot of the shared table, the rest to the
 * caller's own callbacks. */
typedef struct child_report {
  tsp_case_progress *slot;
  tsp_render_options orig;
} child_report;

static void child_progress(void *user, const tsp_progress *p)
{
  const child_report *c = user;
  long slowest = p->nsinks ? p->done[0] : p->rendered;
  for (int i = 1; i < p->nsinks; i++)
    if (p->done[i] < slowest)
      slowest = p->done[i];
  /* the parent reads while we write: each field is one aligned store, a torn line is never shown */
  __atomic_store_n(&c->slot->total, p->total, __ATOMIC_RELAXED);
  __atomic_store_n(&c->slot->done, slowest, __ATOMIC_RELAXED);
  double el = p->elapsed_s;
  __atomic_store(&c->slot->elapsed_s, &el, __ATOMIC_RELAXED);
  if (c->orig.progress)
    c->orig.progress(c->orig.user, p);
}

static int child_interrupted(void *user)
{
  const child_report *c = user;
  return c->orig.interrupted ? c->orig.interrupted(c->orig.user) : 0;
}

static void child_info(void *user, const char *gl)
{
  const child_report *c = user;
  if (c->orig.info)
    c->orig.info(c->orig.user, gl);
}

static double now_s(void)
{
  struct timespec t;
  clock_gettime(CLOCK_MONOTONIC, &t);
  return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

int tsp_run_parallel(const tsc_scenario *sc, int n, int jobs, const tsp_run_options *o,
                     void (*done)(void *user, int i, int rc, const char *err), void *user)
{
  pid_t pid[64] = { 0 }; /* live children only; 0 = none, never signalled */
  int next = 0, running = 0, interrupted = 0, failures = 0;
  if (n > 64)
    n = 64;
  /* shared with the children, which write their own slot only; without it, no progress shown */
  tsp_case_progress *cases = mmap(NULL, (size_t)n * sizeof *cases, PROT_READ | PROT_WRITE,
                                  MAP_SHARED | MAP_ANONYMOUS, -1, 0);
  if (cases == MAP_FAILED)
    cases = NULL;
  else
    memset(cases, 0, (size_t)n * sizeof *cases);
  double shown = now_s() - 1.0; /* the first line at once, when the first cases start */
  fflush(stdout);
  fflush(stderr);
  while (next < n || running > 0) {
    while (!interrupted && running < jobs && next < n) {
      if (cases)
        cases[next].state = TSP_CASE_RUNNING;
      const pid_t p = fork();
      if (p == 0) {
        char err[4600] = "";
        tsp_run_options oc = *o;
        child_report rep = { cases ? &cases[next] : NULL, o->render };
        if (cases) {
          oc.render.progress = child_progress;
          oc.render.interrupted = child_interrupted;
          oc.render.info = child_info;
          oc.render.user = &rep;
        }
        const int r = tsp_run_one(&sc[next], &oc, err, sizeof err);
        if (done)
          done(user, next, r, err);
        fflush(stdout);
        fflush(stderr);
        _exit(r == 0 ? 0 : r == -2 ? 130 : 1);
      }
      if (p < 0) {
        char err[300];
        snprintf(err, sizeof err, "cannot start a process: %s", strerror(errno));
        if (done)
          done(user, next, -1, err);
        if (cases)
          cases[next].state = TSP_CASE_FAILED;
        failures++;
      } else {
        pid[next] = p;
        running++;
      }
      next++;
    }
    if (!interrupted && o->render.interrupted && o->render.interrupted(o->render.user)) {
      interrupted = 1;
      for (int i = 0; i < next; i++)
        if (pid[i] > 0)
          kill(pid[i], SIGTERM);
    }
    int status;
    const pid_t gone = waitpid(-1, &status, WNOHANG);
    if (gone > 0) {
      for (int i = 0; i < next; i++)
        if (pid[i] == gone) {
          pid[i] = 0;
          running--;
          const int ok = WIFEXITED(status) && WEXITSTATUS(status) == 0;
          if (!ok)
            failures++;
          if (cases)
            cases[i].state = ok ? TSP_CASE_DONE : TSP_CASE_FAILED;
        }
    } else if (gone < 0 && errno == ECHILD) {
      running = 0; /* nothing left to wait for */
    } else {
      const struct timespec pause = { 0, 20 * 1000 * 1000 };
      nanosleep(&pause, NULL);
    }
    if (cases && o->cases_progress && now_s() - shown >= 0.25) {
      shown = now_s();
      o->cases_progress(o->render.user, cases, n, 0);
    }
  }
  if (cases) {
    if (o->cases_progress)
      o->cases_progress(o->render.user, cases, n, 1);
    munmap(cases, (size_t)n * sizeof *cases);
  }
  return interrupted ? -1 : failures;
}

/* Atomic output files: complete or absent, never truncated under the final name. */
#define _XOPEN_SOURCE 700 /* mknod, makedev */
#include "tt.h"

#include <errno.h>
#include <fcntl.h>
#include <pthread.h>
#include <signal.h>
#include <stdio.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/sysmacros.h>
#include <sys/types.h>
#include <unistd.h>

#include "tso_file.h"

static int count_entries(const char *dir)
{
  char cmd[600];
  snprintf(cmd, sizeof cmd, "ls -A '%s' | wc -l", dir);
  FILE *p = popen(cmd, "r");
  int n = -1;
  if (p) {
    if (fscanf(p, "%d", &n) != 1)
      n = -1;
    pclose(p);
  }
  return n;
}

static void commit_renames_into_place(void **st)
{
  (void)st;
  char path[600], err[600];
  snprintf(path, sizeof path, "%s/sub", tt_tmpdir());
  mkdir(path, 0755);
  strcat(path, "/out.csv");
  tso_file o;
  assert_int_equal(tso_file_open(&o, path, err, sizeof err), 0);
  assert_int_not_equal(access(path, F_OK), 0);          /* nothing under the final name yet */
  fputs("a,b\n1,2\n", o.f);
  assert_int_equal(tso_file_commit(&o, err, sizeof err), 0);
  FILE *f = fopen(path, "r");
  char buf[32] = "";
  assert_true(fread(buf, 1, sizeof buf - 1, f) == 8);
  fclose(f);
  assert_string_equal(buf, "a,b\n1,2\n");
  struct stat sb;
  stat(path, &sb);
  assert_true((sb.st_mode & 0444) == 0444);               /* readable, not mkstemp's 0600 */
  *strrchr(path, '/') = '\0';
  assert_int_equal(count_entries(path), 1);               /* no temporary left */
}

static void abort_keeps_the_old_file(void **st)
{
  (void)st;
  char err[600];
  const char *path = tt_write("keep.csv", "old contents\n");
  tso_file o;
  assert_int_equal(tso_file_open(&o, path, err, sizeof err), 0);
  fputs("half a fi", o.f);
  tso_file_abort(&o);
  tso_file_abort(&o);
  FILE *f = fopen(path, "r");
  char buf[32] = "";
  assert_true(fread(buf, 1, sizeof buf - 1, f) > 0);
  fclose(f);
  assert_string_equal(buf, "old contents\n");
}

static void unwritable_directory_is_reported(void **st)
{
  (void)st;
  char err[600];
  tso_file o;
  assert_int_equal(tso_file_open(&o, "/nonexistent-dir/out.csv", err, sizeof err), -1);
  assert_non_null(strstr(err, "/nonexistent-dir/out.csv: cannot create: No such file or directory"));
}

static void full_disk_is_reported_and_cleaned(void **st)
{
  (void)st;
  if (access("/dev/full", W_OK) != 0)
    skip();
  /* a commit whose flush fails (ENOSPC) must report and remove the temporary: emulate by
   * pointing the stream at /dev/full after opening */
  char err[600];
  char path[600];
  snprintf(path, sizeof path, "%s/full.csv", tt_tmpdir());
  tso_file o;
  assert_int_equal(tso_file_open(&o, path, err, sizeof err), 0);
  char tmp[4096];
  strcpy(tmp, o.tmp);
  assert_non_null(freopen("/dev/full", "wb", o.f));
  for (int i = 0; i < 100000; i++)
    fputs("0123456789", o.f);
  assert_int_equal(tso_file_commit(&o, err, sizeof err), -1);
  assert_non_null(strstr(err, "No space left on device"));
  assert_int_not_equal(access(path, F_OK), 0);
  assert_int_not_equal(access(tmp, F_OK), 0);
}

/* the process umask is shared by all threads: writing files from many threads at once must
 * never leave the mask at 000 (it once did: tso_file read it with umask(0) + umask(mask)) */
enum { THREADS = 16, FILES = 60 };
static char many_dir[600];

static void *write_many(void *arg)
{
  const long id = (long)arg;
  char path[700], err[600];
  for (int i = 0; i < FILES; i++) {
    tso_file o;
    snprintf(path, sizeof path, "%s/t%02ld_%03d.txt", many_dir, id, i);
    if (tso_file_open(&o, path, err, sizeof err) != 0)
      return (void *)1;
    fputs("x\n", o.f);
    if (tso_file_commit(&o, err, sizeof err) != 0)
      return (void *)1;
  }
  return NULL;
}

static void threads_never_touch_the_umask(void **st)
{
  (void)st;
  snprintf(many_dir, sizeof many_dir, "%s/many", tt_tmpdir());
  mkdir(many_dir, 0755);
  const mode_t old = umask(022);
  pthread_t th[THREADS];
  for (long i = 0; i < THREADS; i++)
    assert_int_equal(pthread_create(&th[i], NULL, write_many, (void *)i), 0);
  int failed = 0;
  for (int i = 0; i < THREADS; i++) {
    void *r;
    pthread_join(th[i], &r);
    failed |= r != NULL;
  }
  const mode_t now = umask(old);
  assert_int_equal(failed, 0);
  assert_int_equal(now, 022);
  int writable = 0, files = 0;
  char path[700];
  for (int t = 0; t < THREADS; t++)
    for (int i = 0; i < FILES; i++) {
      struct stat sb;
      snprintf(path, sizeof path, "%s/t%02d_%03d.txt", many_dir, t, i);
      assert_int_equal(stat(path, &sb), 0);
      files++;
      writable += (sb.st_mode & 022) != 0;
      assert_int_equal(sb.st_mode & 0777, 0644);
    }
  assert_int_equal(files, THREADS * FILES);
  assert_int_equal(writable, 0);
}

static void replacing_keeps_the_permission_bits(void **st)
{
  (void)st;
  char err[600];
  const char *path = tt_write("private.csv", "old\n");
  chmod(path, 0600);
  tso_file o;
  assert_int_equal(tso_file_open(&o, path, err, sizeof err), 0);
  fputs("new\n", o.f);
  assert_int_equal(tso_file_commit(&o, err, sizeof err), 0);
  struct stat sb;
  assert_int_equal(stat(path, &sb), 0);
  assert_int_equal(sb.st_mode & 0777, 0600);
}

static void slurp(const char *path, char *buf, size_t cap)
{
  FILE *f = fopen(path, "r");
  assert_non_null(f);
  const size_t n = fread(buf, 1, cap - 1, f);
  buf[n] = '\0';
  fclose(f);
}

/* a symlink: its target is replaced (in the target's folder), the link itself stays a link */
static void symlink_target_is_written_and_link_kept(void **st)
{
  (void)st;
  char err[600], dir[600], target[700], link[700], buf[64];
  snprintf(dir, sizeof dir, "%s/elsewhere", tt_tmpdir());
  mkdir(dir, 0755);
  snprintf(target, sizeof target, "%s/real.csv", dir);
  FILE *f = fopen(target, "w");
  fputs("old\n", f);
  fclose(f);
  snprintf(link, sizeof link, "%s/link.csv", tt_tmpdir());
  assert_int_equal(symlink("elsewhere/real.csv", link), 0);
  tso_file o;
  assert_int_equal(tso_file_open(&o, link, err, sizeof err), 0);
  assert_non_null(strstr(o.tmp, "/elsewhere/.real.csv.tmp."));   /* beside the target */
  fputs("new\n", o.f);
  assert_int_equal(tso_file_commit(&o, err, sizeof err), 0);
  struct stat sb;
  assert_int_equal(lstat(link, &sb), 0);
  assert_true(S_ISLNK(sb.st_mode));
  slurp(target, buf, sizeof buf);
  assert_string_equal(buf, "new\n");
  /* a dangling link creates its target */
  char dangling[700], made[700];
  snprintf(dangling, sizeof dangling, "%s/dangling.csv", tt_tmpdir());
  snprintf(made, sizeof made, "%s/made.csv", dir);
  assert_int_equal(symlink(made, dangling), 0);
  assert_int_equal(tso_file_open(&o, dangling, err, sizeof err), 0);
  fputs("made\n", o.f);
  assert_int_equal(tso_file_commit(&o, err, sizeof err), 0);
  assert_int_equal(lstat(dangling, &sb), 0);
  assert_true(S_ISLNK(sb.st_mode));
  slurp(made, buf, sizeof buf);
  assert_string_equal(buf, "made\n");
}

typedef struct fifo_reader {
  const char *path;
  char got[64];
} fifo_reader;

/* files committed together: one that fails (a device written through) and none is renamed */
static void commit_all_renames_none_after_a_failure(void **st)
{
  (void)st;
  if (access("/dev/full", W_OK) != 0)
    skip();
  char err[600], buf[64], dir[600];
  snprintf(dir, sizeof dir, "%s/together", tt_tmpdir());
  mkdir(dir, 0755);
  char a_path[700], b_path[700];
  snprintf(a_path, sizeof a_path, "%s/a.csv", dir);
  snprintf(b_path, sizeof b_path, "%s/b.json", dir);
  FILE *f = fopen(a_path, "w");
  fputs("old a\n", f);
  fclose(f);
  tso_file a, full, b;
  assert_int_equal(tso_file_open(&a, a_path, err, sizeof err), 0);
  assert_int_equal(tso_file_open(&full, "/dev/full", err, sizeof err), 0);
  assert_int_equal(tso_file_open(&b, b_path, err, sizeof err), 0);
  fputs("new a\n", a.f);
  fputs("lost\n", full.f);
  fputs("new b\n", b.f);
  tso_file *const all[] = { &a, &full, &b };
  assert_int_equal(tso_file_commit_all(all, 3, err, sizeof err), -1);
  assert_non_null(strstr(err, "/dev/full: write failed: No space left on device"));
  slurp(a_path, buf, sizeof buf);
  assert_string_equal(buf, "old a\n");
  assert_int_not_equal(access(b_path, F_OK), 0);
  assert_int_equal(count_entries(dir), 1); /* a.csv alone: no temporary left */
  /* and when every one can be written, every one is */
  assert_int_equal(tso_file_open(&a, a_path, err, sizeof err), 0);
  assert_int_equal(tso_file_open(&b, b_path, err, sizeof err), 0);
  fputs("new a\n", a.f);
  fputs("new b\n", b.f);
  tso_file *const two[] = { &a, &b };
  assert_int_equal(tso_file_commit_all(two, 2, err, sizeof err), 0);
  slurp(a_path, buf, sizeof buf);
  assert_string_equal(buf, "new a\n");
  slurp(b_path, buf, sizeof buf);
  assert_string_equal(buf, "new b\n");
  assert_int_equal(count_entries(dir), 2);
}

static void *read_fifo(void *arg)
{
  fifo_reader *r = arg;
  FILE *f = fopen(r->path, "r");
  if (f) {
    const size_t n = fread(r->got, 1, sizeof r->got - 1, f);
    r->got[n] = '\0';
    fclose(f);
  }
  return NULL;
}

/* a FIFO is written through to its reader, and is still a FIFO afterwards */
static void fifo_is_written_through(void **st)
{
  (void)st;
  char err[600], path[700];
  snprintf(path, sizeof path, "%s/pipe", tt_tmpdir());
  assert_int_equal(mkfifo(path, 0644), 0);
  fifo_reader r = { path, "" };
  pthread_t th;
  assert_int_equal(pthread_create(&th, NULL, read_fifo, &r), 0);
  tso_file o;
  assert_int_equal(tso_file_open(&o, path, err, sizeof err), 0);
  assert_int_equal(o.through, 1);
  assert_string_equal(o.tmp, "");
  fputs("through\n", o.f);
  assert_int_equal(tso_file_commit(&o, err, sizeof err), 0);
  pthread_join(th, NULL);
  assert_string_equal(r.got, "through\n");
  struct stat sb;
  assert_int_equal(lstat(path, &sb), 0);
  assert_true(S_ISFIFO(sb.st_mode));
}

/* a character device is written through: /dev/full reports ENOSPC and stays a device */
static void device_is_written_through(void **st)
{
  (void)st;
  char err[600], path[700];
  snprintf(path, sizeof path, "%s/full", tt_tmpdir());
  if (mknod(path, S_IFCHR | 0666, makedev(1, 7)) != 0)
    skip(); /* not root: no device node of our own to write into */
  tso_file o;
  assert_int_equal(tso_file_open(&o, path, err, sizeof err), 0);
  for (int i = 0; i < 1000; i++)
    fputs("0123456789", o.f);
  assert_int_equal(tso_file_commit(&o, err, sizeof err), -1);
  assert_int_equal(o.error, ENOSPC);
  assert_non_null(strstr(err, "full: write failed: No space left on device"));
  struct stat sb;
  assert_int_equal(lstat(path, &sb), 0);
  assert_true(S_ISCHR(sb.st_mode));
}

/* /dev/stdout and /dev/fd/N are the process's own descriptors: written through them */
static void named_descriptors_are_written_through(void **st)
{
  (void)st;
  char err[600], path[700], name[64], buf[64];
  snprintf(path, sizeof path, "%s/fd.txt", tt_tmpdir());
  const int fd = open(path, O_WRONLY | O_CREAT | O_TRUNC, 0644);
  assert_true(fd >= 0);
  snprintf(name, sizeof name, "/dev/fd/%d", fd);
  tso_file o;
  assert_int_equal(tso_file_open(&o, name, err, sizeof err), 0);
  assert_int_equal(o.through, 1);
  fputs("via fd\n", o.f);
  assert_int_equal(tso_file_commit(&o, err, sizeof err), 0);
  close(fd);
  slurp(path, buf, sizeof buf);
  assert_string_equal(buf, "via fd\n");
  struct stat sb;
  assert_int_equal(lstat("/dev/stdout", &sb), 0);
  assert_false(S_ISREG(sb.st_mode));
}

/* a pipe whose reader has gone: EPIPE, so that the caller can stay quiet */
static void broken_pipe_is_told_apart(void **st)
{
  (void)st;
  signal(SIGPIPE, SIG_IGN);
  int p[2];
  assert_int_equal(pipe(p), 0);
  close(p[0]);
  char err[600], name[64];
  snprintf(name, sizeof name, "/dev/fd/%d", p[1]);
  tso_file o;
  assert_int_equal(tso_file_open(&o, name, err, sizeof err), 0);
  fputs("nobody reads this\n", o.f);
  assert_int_equal(tso_file_commit(&o, err, sizeof err), -1);
  assert_int_equal(o.error, EPIPE);
  close(p[1]);
}

static void folder_is_refused(void **st)
{
  (void)st;
  char err[600];
  tso_file o;
  assert_int_equal(tso_file_open(&o, tt_tmpdir(), err, sizeof err), -1);
  assert_non_null(strstr(err, "is a folder"));
}

int main(void)
{
  const struct CMUnitTest tests[] = {
    cmocka_unit_test(commit_renames_into_place),
    cmocka_unit_test(abort_keeps_the_old_file),
    cmocka_unit_test(unwritable_directory_is_reported),
    cmocka_unit_test(full_disk_is_reported_and_cleaned),
    cmocka_unit_test(threads_never_touch_the_umask),
    cmocka_unit_test(replacing_keeps_the_permission_bits),
    cmocka_unit_test(symlink_target_is_written_and_link_kept),
    cmocka_unit_test(fifo_is_written_through),
    cmocka_unit_test(device_is_written_through),
    cmocka_unit_test(named_descriptors_are_written_through),
    cmocka_unit_test(broken_pipe_is_told_apart),
    cmocka_unit_test(folder_is_refused),
    cmocka_unit_test(commit_all_renames_none_after_a_failure),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}

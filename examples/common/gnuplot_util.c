/* gnuplot helpers shared by the figure writers (gnuplot_util.h). */
#define _GNU_SOURCE /* prctl's PR_SET_PDEATHSIG */
#include <errno.h>
#include <pthread.h>
#include <signal.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <sys/stat.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <unistd.h>
#ifdef __linux__
#include <sys/prctl.h>
#endif

#include "atomic_file.h"
#include "gnuplot_util.h"

/* Asked once per process: starting gnuplot costs a tenth of a second, and a
 * report asks for every state. */
int gnuplot_available(void) {
  static int known = -1;
  if (known < 0) known = system("gnuplot --version >/dev/null 2>&1") == 0;
  return known;
}

void gnuplot_terminal(FILE *f, int width, int height) {
  fprintf(f,
          "set encoding utf8\n"
          "if (strstrt(GPVAL_TERMINALS, \"pngcairo\") > 0) {\n"
          "  set terminal pngcairo enhanced size %d,%d font \"sans,11\"\n"
          "} else {\n"
          "  set terminal png enhanced size %d,%d\n"
          "}\n",
          width, height, width, height);
}

void gnuplot_output(FILE *f, const char *png) {
  fprintf(f,
          "# rotorsfd draws into a temporary file (rsfd_png) and renames it when done\n"
          "if (!exists(\"rsfd_png\")) rsfd_png = '%s'\n"
          "set output rsfd_png\n"
          "undefine rsfd_png\n", /* a next script in the same session names its own */
          png);
}

/* The running gnuplots (their process groups, 0 for a free slot) and the
 * signal that stopped them: what a signal handler may touch. */
static volatile sig_atomic_t g_child[GNUPLOT_MAX_PARALLEL], g_signal;
static const int STOP_SIGNALS[] = {SIGINT, SIGTERM, SIGHUP};
#define N_STOP_SIGNALS ((int)(sizeof STOP_SIGNALS / sizeof STOP_SIGNALS[0]))

static void on_stop_signal(int sig) {
  g_signal = sig;
  for (int i = 0; i < GNUPLOT_MAX_PARALLEL; ++i) /* async-signal-safe */
    if (g_child[i] > 0) kill(-(pid_t)g_child[i], SIGKILL);
}

/* fork gnuplot with its stdin on a pipe; the pid, or -1. */
static pid_t spawn(int *to_child) {
  int fd[2];
  if (pipe(fd) != 0) return -1;
  const pid_t parent = getpid();
  const pid_t pid = fork();
  if (pid == 0) {
    setpgid(0, 0); /* its own group: the parent's kill(-pid) reaches its helpers too */
#ifdef __linux__
    prctl(PR_SET_PDEATHSIG, SIGKILL); /* the parent killed outright (SIGKILL) */
    if (getppid() != parent) _exit(127); /* it died before the prctl */
#else
    (void)parent;
#endif
    for (int i = 0; i < N_STOP_SIGNALS; ++i) signal(STOP_SIGNALS[i], SIG_DFL);
    sigset_t none;
    sigemptyset(&none);
    sigprocmask(SIG_SETMASK, &none, NULL);
    close(fd[1]);
    if (dup2(fd[0], STDIN_FILENO) < 0) _exit(127);
    close(fd[0]);
    execlp("gnuplot", "gnuplot", (char *)NULL);
    _exit(127);
  }
  close(fd[0]);
  if (pid < 0) {
    close(fd[1]);
    return -1;
  }
  setpgid(pid, pid); /* as the child does: whichever runs first */
  *to_child = fd[1];
  return pid;
}

/* The commands gnuplot reads: cd DIR, the output's name, load SCRIPT. */
static int send_commands(int fd, const char *dir, const char *tmp_name, const char *script) {
  FILE *p = fdopen(fd, "w");
  if (!p) {
    close(fd);
    return -1;
  }
  /* a single-quoted gnuplot string: '' is a quote, backslashes are literal */
  fputs("cd '", p);
  for (const char *s = dir; *s; ++s) {
    if (*s == '\'') fputc('\'', p);
    fputc(*s, p);
  }
  fprintf(p, "'\nrsfd_png = '%s'\nload '%s'\n", tmp_name, script);
  const int bad = ferror(p);
  return fclose(p) != 0 || bad ? -1 : 0;
}

/* One job in flight: its slot's child and its PNG's temporary file (job
 * NULL: the slot is free). */
typedef struct running {
  gnuplot_job *job;
  atomic_file out;
  pid_t pid;
} running;

static void block_stops(sigset_t *prev) {
  sigset_t stops;
  sigemptyset(&stops);
  for (int i = 0; i < N_STOP_SIGNALS; ++i) sigaddset(&stops, STOP_SIGNALS[i]);
  pthread_sigmask(SIG_BLOCK, &stops, prev);
}

/* Start job j in slot r: its PNG's temporary file, gnuplot, its commands
 * (with the stop signals blocked until the child is in g_child, so that a
 * signal cannot arrive between the fork and the record). 0, or -1 with the
 * job's rc set and the slot left free. */
static int start_job(running *r, int slot, gnuplot_job *j, const char *prefix) {
  char old[ATOMIC_FILE_PATH];
  r->job = NULL;
  r->pid = -1;
  if (snprintf(old, sizeof old, "%s/%s", j->dir, j->png) >= (int)sizeof old ||
      atomic_file_open(&r->out, j->dir, j->png, prefix) != 0)
    return j->rc = -1;
  remove(old); /* a figure left from an earlier run must not pass for this one */
  sigset_t prev;
  block_stops(&prev);
  int to_child = -1;
  const pid_t pid = g_signal ? -1 : spawn(&to_child);
  const int spawn_errno = errno;
  if (pid > 0) g_child[slot] = pid;
  pthread_sigmask(SIG_SETMASK, &prev, NULL);
  if (pid < 0) {
    if (!g_signal) fprintf(stderr, "%scannot run gnuplot: %s\n", prefix, strerror(spawn_errno));
    atomic_file_abort(&r->out);
    return j->rc = -1;
  }
  r->job = j;
  r->pid = pid;
  const char *tmp_name = strrchr(r->out.tmp, '/') + 1;
  if (!g_signal && send_commands(to_child, j->dir, tmp_name, j->script) != 0 && !g_signal)
    fprintf(stderr, "%scannot send the commands to gnuplot\n", prefix);
  return 0;
}

/* The job in r has ended with status (waited 0: it could not be waited
 * for): its PNG committed, or removed; the slot freed. */
static void finish_job(running *r, int waited, int status, const char *prefix) {
  gnuplot_job *j = r->job;
  int rc = 0;
  if (g_signal) {
    rc = GNUPLOT_STOPPED;
  } else if (!waited || !WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    fprintf(stderr, "%sgnuplot failed on %s/%s\n", prefix, j->dir, j->script);
    rc = -1;
  }
  struct stat sb;
  if (rc == 0 && (fstat(fileno(r->out.f), &sb) != 0 || sb.st_size == 0)) {
    fprintf(stderr, "%sgnuplot did not write %s\n", prefix, r->out.path);
    rc = -1;
  }
  if (rc != 0) {
    if (rc == GNUPLOT_STOPPED)
      fprintf(stderr, "%sstopped by %s while drawing %s\n", prefix,
              g_signal == SIGINT ? "SIGINT" : g_signal == SIGTERM ? "SIGTERM" : "SIGHUP",
              r->out.path);
    atomic_file_abort(&r->out);
  } else {
    rc = atomic_file_commit(&r->out);
  }
  j->rc = rc;
  r->job = NULL;
}

/* Reap the slots' children that have ended (only our own: each pid is
 * waited for by itself), with the stop signals blocked from the reaping to
 * the slot's clearing, so that the handler never kills a reused pid; the
 * number reaped. */
static int reap(running *run, int parallel, const char *prefix) {
  int reaped = 0;
  for (int k = 0; k < parallel; ++k) {
    if (!run[k].job) continue;
    sigset_t prev;
    block_stops(&prev);
    int status = 0;
    pid_t got;
    while ((got = waitpid(run[k].pid, &status, WNOHANG)) < 0 && errno == EINTR) {
    }
    if (got != 0) g_child[k] = 0; /* ended, or cannot be waited for (ECHILD) */
    pthread_sigmask(SIG_SETMASK, &prev, NULL);
    if (got == 0) continue;
    if (got < 0) { /* not ours to wait for any more: kill it, count it failed */
      kill(-run[k].pid, SIGKILL);
      finish_job(&run[k], 0, 0, prefix);
    } else {
      finish_job(&run[k], 1, status, prefix);
    }
    ++reaped;
  }
  return reaped;
}

int gnuplot_run_jobs(gnuplot_job *jobs, size_t n, int parallel, const char *prefix) {
  if (parallel < 1) parallel = 1;
  if (parallel > GNUPLOT_MAX_PARALLEL) parallel = GNUPLOT_MAX_PARALLEL;
  if ((size_t)parallel > n) parallel = n ? (int)n : 1;
  for (size_t i = 0; i < n; ++i) jobs[i].rc = GNUPLOT_NOT_RUN;
  running *run = calloc((size_t)parallel, sizeof *run);
  if (!run) {
    fprintf(stderr, "%sout of memory for the figures\n", prefix);
    return -1;
  }
  /* the stop signals kill every gnuplot while they run */
  struct sigaction sa, saved[N_STOP_SIGNALS];
  memset(&sa, 0, sizeof sa);
  sa.sa_handler = on_stop_signal;
  sigemptyset(&sa.sa_mask);
  g_signal = 0;
  for (int i = 0; i < N_STOP_SIGNALS; ++i) {
    sigaction(STOP_SIGNALS[i], NULL, &saved[i]);
    /* an ignored signal stays ignored (nohup's SIGHUP) */
    if (saved[i].sa_handler != SIG_IGN) sigaction(STOP_SIGNALS[i], &sa, NULL);
  }
  /* a write to a gnuplot that died must fail, not kill us */
  struct sigaction ign, saved_pipe;
  memset(&ign, 0, sizeof ign);
  ign.sa_handler = SIG_IGN;
  sigaction(SIGPIPE, &ign, &saved_pipe);
  size_t next = 0;
  int active = 0;
  for (;;) {
    /* fill the free slots (none once a signal came); a job that cannot be
     * started is done (failed) and its slot stays free for the next */
    for (int k = 0; k < parallel && next < n && !g_signal; ++k)
      while (!run[k].job && next < n && !g_signal)
        if (start_job(&run[k], k, &jobs[next++], prefix) == 0) ++active;
    if (active == 0) break; /* all done, or none could start */
    const int reaped = reap(run, parallel, prefix);
    active -= reaped;
    if (!reaped) { /* gnuplot takes a tenth of a second: look again in a millisecond */
      const struct timespec ms = {0, 1000000};
      nanosleep(&ms, NULL);
    }
  }
  free(run);
  sigaction(SIGPIPE, &saved_pipe, NULL);
  for (int i = 0; i < N_STOP_SIGNALS; ++i) sigaction(STOP_SIGNALS[i], &saved[i], NULL);
  int rc = 0;
  for (size_t i = 0; i < n; ++i) {
    if (g_signal && jobs[i].rc == GNUPLOT_NOT_RUN) jobs[i].rc = GNUPLOT_STOPPED;
    if (jobs[i].rc != 0 && rc == 0) rc = -1;
  }
  if (g_signal) {
    raise(g_signal); /* to the handler or default action that was in place */
    return GNUPLOT_STOPPED;
  }
  return rc;
}

int gnuplot_run(const char *dir, const char *script, const char *png, const char *prefix) {
  gnuplot_job j = {dir, script, png, 0};
  const int rc = gnuplot_run_jobs(&j, 1, 1, prefix);
  return rc == GNUPLOT_STOPPED ? rc : j.rc;
}

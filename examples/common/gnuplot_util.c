/* gnuplot helpers shared by the figure writers (gnuplot_util.h). */
#define _GNU_SOURCE /* prctl's PR_SET_PDEATHSIG */
#include <errno.h>
#include <signal.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <unistd.h>
#ifdef __linux__
#include <sys/prctl.h>
#endif

#include "atomic_file.h"
#include "gnuplot_util.h"

int gnuplot_available(void) { return system("gnuplot --version >/dev/null 2>&1") == 0; }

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

/* The running gnuplot (its process group) and the signal that stopped it:
 * what a signal handler may touch. One gnuplot runs at a time. */
static volatile sig_atomic_t g_child, g_signal;
static const int STOP_SIGNALS[] = {SIGINT, SIGTERM, SIGHUP};
#define N_STOP_SIGNALS ((int)(sizeof STOP_SIGNALS / sizeof STOP_SIGNALS[0]))

static void on_stop_signal(int sig) {
  g_signal = sig;
  if (g_child > 0) kill(-(pid_t)g_child, SIGKILL); /* async-signal-safe */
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

int gnuplot_run(const char *dir, const char *script, const char *png, const char *prefix) {
  atomic_file out;
  char old[ATOMIC_FILE_PATH];
  if (snprintf(old, sizeof old, "%s/%s", dir, png) >= (int)sizeof old ||
      atomic_file_open(&out, dir, png, prefix) != 0)
    return -1;
  remove(old);
  const char *tmp_name = strrchr(out.tmp, '/') + 1;

  /* the stop signals kill gnuplot while it runs (the mask keeps one from
   * arriving between the fork and g_child) */
  struct sigaction sa, saved[N_STOP_SIGNALS];
  memset(&sa, 0, sizeof sa);
  sa.sa_handler = on_stop_signal;
  sigemptyset(&sa.sa_mask);
  sigset_t stops, prev;
  sigemptyset(&stops);
  for (int i = 0; i < N_STOP_SIGNALS; ++i) sigaddset(&stops, STOP_SIGNALS[i]);
  sigprocmask(SIG_BLOCK, &stops, &prev);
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
  int to_child = -1;
  const pid_t pid = spawn(&to_child);
  const int spawn_errno = errno;
  if (pid > 0) g_child = pid;
  sigprocmask(SIG_SETMASK, &prev, NULL);

  int rc = 0, status = 0;
  if (pid < 0) {
    fprintf(stderr, "%scannot run gnuplot: %s\n", prefix, strerror(spawn_errno));
    rc = -1;
  } else {
    if (!g_signal && send_commands(to_child, dir, tmp_name, script) != 0 && !g_signal)
      fprintf(stderr, "%scannot send the commands to gnuplot\n", prefix);
    while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
    }
    g_child = 0;
    if (g_signal) rc = GNUPLOT_STOPPED;
    else if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
      fprintf(stderr, "%sgnuplot failed on %s/%s\n", prefix, dir, script);
      rc = -1;
    }
  }
  sigaction(SIGPIPE, &saved_pipe, NULL);
  for (int i = 0; i < N_STOP_SIGNALS; ++i) sigaction(STOP_SIGNALS[i], &saved[i], NULL);
  struct stat sb;
  if (rc == 0 && (fstat(fileno(out.f), &sb) != 0 || sb.st_size == 0)) {
    fprintf(stderr, "%sgnuplot did not write %s\n", prefix, out.path);
    rc = -1;
  }
  if (rc != 0) {
    atomic_file_abort(&out);
    if (rc == GNUPLOT_STOPPED) {
      const int sig = g_signal;
      fprintf(stderr, "%sstopped by %s while drawing %s\n", prefix,
              sig == SIGINT ? "SIGINT" : sig == SIGTERM ? "SIGTERM" : "SIGHUP", out.path);
      raise(g_signal); /* to the handler or default action that was in place */
    }
    return rc;
  }
  return atomic_file_commit(&out);
}

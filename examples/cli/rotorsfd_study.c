/* rotorsfd study — the paper's optimisation study (examples/study/study.h) on the
 * reference model or a model file, with its report directory
 * (study_report.h). Documented in docs/study.md and docs/cli.md. */
#define _POSIX_C_SOURCE 200809L

#include <errno.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

#include "path_util.h"
#include "rotorsfd_cli.h"
#include "study.h"
#include "study_findings.h"
#include "study_plot.h"
#include "study_report.h"
#include "study_vars.h"

static const char CMD[] = "study";

static void usage(FILE *f) {
  fputs("Usage: rotorsfd study [OPTIONS]\n"
        "\n"
        "The paper's optimisation study of the damper design (CS, Ka, mu_s), for each\n"
        "fault state in turn: an optimal Latin hypercube of designs, one simulation\n"
        "each, RBF surrogates of 1X, 2X and 3X, validation on more designs, SQP on 1X\n"
        "(normal state) or NSGA-II on (1X, 2X, 3X) (faulted states), and the chosen\n"
        "design verified by simulation. Writes a report directory (docs/study.md).\n"
        "Options take their value as the next argument or after '=' (--seed=3).\n"
        "\n"
        "Model and states:\n"
        "  --model FILE           a JSON model file with the reference model's names\n"
        "                         sfd1, sfd2, cage1, cage2, coupling, rub (docs/model-file.md);\n"
        "                         default: the paper's reference model\n"
        "  --states LIST          comma-separated states, in the order run (default\n"
        "                         normal,misalignment,misalignment-rubbing)\n"
        "  --no-chain             start every state from --start (default: each state\n"
        "                         starts from the previous state's optimum, as the paper)\n"
        "  --start CS,KA,MU       the first state's start design (default 8e-5,3e6,0.02)\n"
        "  --coupling KIND        sleeve | projection: the gear coupling's kinematics\n"
        "                         (default: the model's; sleeve for the reference model,\n"
        "                         docs/model.md)\n"
        "\n"
        "Design of experiments:\n"
        "  --samples N            training designs per state (default 80)\n"
        "  --validation N         validation designs per state (default 10)\n"
        "  --cs-range LO,HI       oil film gap CS, m (default 4e-5,2e-4)\n"
        "  --ka-range LO,HI       squirrel cage stiffness Ka, N/m (default 6e5,1e7)\n"
        "  --mu-range LO,HI       oil viscosity mu_s, Pa s (default 0.005,0.05)\n"
        "  --log VARS             lay these variables out logarithmically: a comma list\n"
        "                         of cs, ka, mu, or all, or none (default none: linear,\n"
        "                         as the paper's Table 2)\n"
        "  --seed N               seed of the hypercubes (validation: N + 1000) and of\n"
        "                         NSGA-II (default 1)\n"
        "\n"
        "Surrogates (each output's chosen by leave-one-out error unless fixed):\n"
        "  --kernel NAME          auto | thin-plate | cubic | linear | multiquadric |\n"
        "                         inverse-multiquadric | gaussian (default auto)\n"
        "  --output-transform T   auto | log | linear | phasor: fit ln A, A, or the\n"
        "                         harmonic's phasor (Re, Im; A = |phasor|) (default auto)\n"
        "  --input-map T          auto | log | linear: inputs x or ln x (default auto)\n"
        "\n"
        "Optimisation:\n"
        "  --population N         NSGA-II population, even (default 40)\n"
        "  --generations N        NSGA-II generations (default 200)\n"
        "  --crossover-prob P     SBX probability (default 0.9)\n"
        "  --eta-c X              SBX distribution index (default 10)\n"
        "  --eta-m X              mutation distribution index (default 20)\n"
        "  --choice RULE          design taken from the front: ideal (nearest the ideal\n"
        "                         point, objectives scaled to [0, 1] over the front) |\n"
        "                         improve (the same among the designs predicted no\n"
        "                         worse than the start in 1X, 2X and 3X) |\n"
        "                         min-1x | min-2x | min-3x (default ideal)\n"
        "  --weights W1,W2,W3     weights of 1X, 2X, 3X in the ideal distance (default 1,1,1)\n"
        "  --sensitivity-points N points of the one-parameter curves (default 41)\n"
        "\n"
        "Simulation (default: the simulation's, 256 steps/rev, 200 + 200 revolutions):\n"
        "  --steps-per-rev N, --transient-revs N, --record-revs N\n"
        "\n"
        "Running and output:\n"
        "  --threads N            simulations in parallel (default: one per core)\n"
        "  --out DIR              the report directory (default study-report)\n"
        "  --no-plots             write no figures (no gnuplot needed)\n"
        "  --quiet                no progress line and no summary\n"
        "  -h, --help             show this help and exit\n"
        "\n"
        "Ctrl-C, SIGTERM and SIGHUP stop the study cleanly: the report keeps what was\n"
        "done and says it is incomplete (exit 128 + the signal: 130, 143, 129).\n",
        f);
  cli_print_docs(f, "study.md");
}

enum {
  S_HELP, S_MODEL, S_STATES, S_NO_CHAIN, S_START, S_SAMPLES, S_VALIDATION, S_CS_RANGE,
  S_KA_RANGE, S_MU_RANGE, S_LOG, S_SEED, S_KERNEL, S_OUTPUT, S_INPUT, S_POPULATION,
  S_GENERATIONS, S_PC, S_ETA_C, S_ETA_M, S_CHOICE, S_WEIGHTS, S_SENS, S_STEPS, S_TRANSIENT,
  S_RECORD, S_THREADS, S_OUT, S_NO_PLOTS, S_QUIET, S_COUPLING
};

static const cli_option OPTIONS[] = {
    {"--help", S_HELP, 0},          {"-h", S_HELP, 0},
    {"--model", S_MODEL, 1},        {"--states", S_STATES, 1},
    {"--no-chain", S_NO_CHAIN, 0},  {"--start", S_START, 1},
    {"--samples", S_SAMPLES, 1},    {"--validation", S_VALIDATION, 1},
    {"--cs-range", S_CS_RANGE, 1},  {"--ka-range", S_KA_RANGE, 1},
    {"--mu-range", S_MU_RANGE, 1},  {"--log", S_LOG, 1},
    {"--seed", S_SEED, 1},          {"--kernel", S_KERNEL, 1},
    {"--output-transform", S_OUTPUT, 1}, {"--input-map", S_INPUT, 1},
    {"--population", S_POPULATION, 1}, {"--generations", S_GENERATIONS, 1},
    {"--crossover-prob", S_PC, 1},  {"--eta-c", S_ETA_C, 1},
    {"--eta-m", S_ETA_M, 1},        {"--choice", S_CHOICE, 1},
    {"--weights", S_WEIGHTS, 1},    {"--sensitivity-points", S_SENS, 1},
    {"--steps-per-rev", S_STEPS, 1}, {"--transient-revs", S_TRANSIENT, 1},
    {"--record-revs", S_RECORD, 1}, {"--threads", S_THREADS, 1},
    {"--out", S_OUT, 1},            {"--no-plots", S_NO_PLOTS, 0},
    {"--quiet", S_QUIET, 0},        {"--coupling", S_COUPLING, 1},
};
#define NOPTIONS ((int)(sizeof OPTIONS / sizeof OPTIONS[0]))

typedef struct study_cli {
  study_settings s;
  const char *model_path, *out;
  int plots, quiet;
  int coupling; /* --coupling, an rsfd_coupling_kinematics; -1: the model's */
} study_cli;

static int parse_states(const char *opt, const char *val, study_settings *s) {
  char buf[128];
  if (strlen(val) >= sizeof buf) return cli_usage_error(CMD, "%s: value too long", opt);
  strcpy(buf, val);
  s->n_states = 0;
  for (char *p = buf;;) {
    char *sep = strchr(p, ',');
    if (sep) *sep = '\0';
    int st;
    if (cli_parse_state(CMD, opt, p, &st)) return CLI_EXIT_USAGE;
    for (size_t j = 0; j < s->n_states; ++j)
      if (s->states[j] == st) return cli_usage_error(CMD, "%s: '%s' is given twice", opt, p);
    s->states[s->n_states++] = st;
    if (!sep) break;
    p = sep + 1;
  }
  return 0;
}

/* --log: a comma list of the variables' names (study_vars.h), all or none. */
static int parse_log(const char *opt, const char *val, study_settings *s) {
  const char *vars[STUDY_NV + 2];
  for (int j = 0; j < STUDY_NV; ++j) vars[j] = study_vars[j].name;
  vars[STUDY_NV] = "all";
  vars[STUDY_NV + 1] = "none";
  char buf[64];
  if (strlen(val) >= sizeof buf) return cli_usage_error(CMD, "%s: value too long", opt);
  strcpy(buf, val);
  for (int j = 0; j < STUDY_NV; ++j) s->lhs_log[j] = 0;
  for (char *p = buf;;) {
    char *sep = strchr(p, ',');
    if (sep) *sep = '\0';
    int v;
    if (cli_parse_choice(CMD, opt, p, vars, STUDY_NV + 2, &v)) return CLI_EXIT_USAGE;
    for (int j = 0; j < STUDY_NV; ++j)
      if (v == j || v == STUDY_NV) s->lhs_log[j] = 1;
    if (!sep) break;
    p = sep + 1;
  }
  return 0;
}

static int parse_range(const char *opt, const char *val, study_settings *s, int j) {
  double r[2];
  if (cli_parse_list(CMD, opt, val, 2, r)) return CLI_EXIT_USAGE;
  if (!(r[0] > 0 && r[0] < r[1]))
    return cli_usage_error(CMD, "%s: %s needs 0 < LO < HI", opt, val);
  s->lo[j] = r[0];
  s->hi[j] = r[1];
  return 0;
}

static int parse_size(const char *opt, const char *val, long lo, long hi, size_t *out) {
  long v;
  if (cli_parse_long(CMD, opt, val, lo, hi, &v)) return CLI_EXIT_USAGE;
  *out = (size_t)v;
  return 0;
}

/* auto | linear | log (| phasor when phasor is set). */
static int parse_map(const char *opt, const char *val, int phasor, int *out) {
  static const char *const T[] = {"auto", "linear", "log", "phasor"};
  int v;
  if (cli_parse_choice(CMD, opt, val, T, phasor ? 4 : 3, &v)) return CLI_EXIT_USAGE;
  *out = v == 0 ? STUDY_AUTO : v == 1 ? STUDY_LINEAR : v == 2 ? STUDY_LOG : STUDY_PHASOR;
  return 0;
}

/* -1 to go on, else the exit status. */
static int parse(int argc, char **argv, study_cli *c) {
  static const char *const CHOICES[] = {"ideal", "min-1x", "min-2x", "min-3x", "improve"};
  static const char *const KERNELS[] = {"auto", "thin-plate", "cubic", "linear", "multiquadric",
                                        "inverse-multiquadric", "gaussian"};
  study_settings *s = &c->s;
  memset(c, 0, sizeof *c);
  study_settings_default(s);
  const long cores = sysconf(_SC_NPROCESSORS_ONLN);
  s->threads = cores > 0 ? (int)(cores < 256 ? cores : 256) : 1;
  c->out = "study-report";
  c->plots = 1;
  c->coupling = -1;
  for (int i = 0; i < argc; ++i) {
    const char *opt, *val;
    const int id = cli_next_option(CMD, OPTIONS, NOPTIONS, argc, argv, &i, &opt, &val);
    int rc = 0, v = 0;
    long l = 0;
    switch (id) {
      case -1: return CLI_EXIT_USAGE;
      case S_HELP: usage(stdout); return CLI_EXIT_OK;
      case S_MODEL: c->model_path = val; break;
      case S_STATES: rc = parse_states(opt, val, s); break;
      case S_NO_CHAIN: s->chain = 0; break;
      case S_START:
        rc = cli_parse_list(CMD, opt, val, 3, s->start);
        for (int j = 0; rc == 0 && j < STUDY_NV; ++j)
          if (!(s->start[j] > 0)) rc = cli_usage_error(CMD, "%s: values must be > 0", opt);
        break;
      case S_SAMPLES: rc = parse_size(opt, val, 8, 100000, &s->samples); break;
      case S_VALIDATION: rc = parse_size(opt, val, 2, 100000, &s->validation); break;
      case S_CS_RANGE: /* in the order of study_vars */
      case S_KA_RANGE:
      case S_MU_RANGE: rc = parse_range(opt, val, s, id - S_CS_RANGE); break;
      case S_LOG: rc = parse_log(opt, val, s); break;
      case S_SEED:
        rc = cli_parse_long(CMD, opt, val, 0, 2147483647L, &l);
        s->seed = (uint64_t)l;
        break;
      case S_KERNEL:
        rc = cli_parse_choice(CMD, opt, val, KERNELS, 7, &v);
        s->kernel = v == 0 ? STUDY_AUTO : study_kernel_from_name(val);
        break;
      case S_OUTPUT: rc = parse_map(opt, val, 1, &s->output_transform); break;
      case S_INPUT: rc = parse_map(opt, val, 0, &s->input_map); break;
      case S_POPULATION:
        rc = parse_size(opt, val, 4, 100000, &s->population);
        if (rc == 0 && s->population % 2) rc = cli_usage_error(CMD, "%s: %s is odd", opt, val);
        break;
      case S_GENERATIONS: rc = parse_size(opt, val, 1, 1000000, &s->generations); break;
      case S_PC:
        rc = cli_parse_double(CMD, opt, val, &s->crossover_prob);
        if (rc == 0 && !(s->crossover_prob >= 0 && s->crossover_prob <= 1))
          rc = cli_usage_error(CMD, "%s: %s is not in [0, 1]", opt, val);
        break;
      case S_ETA_C:
      case S_ETA_M: {
        double *e = id == S_ETA_C ? &s->eta_c : &s->eta_m;
        rc = cli_parse_double(CMD, opt, val, e);
        if (rc == 0 && !(*e >= 0 && *e <= 1000))
          rc = cli_usage_error(CMD, "%s: %s is not in [0, 1000]", opt, val);
        break;
      }
      case S_CHOICE:
        rc = cli_parse_choice(CMD, opt, val, CHOICES, 5, &v);
        s->choice = (study_choice)v;
        break;
      case S_WEIGHTS:
        rc = cli_parse_list(CMD, opt, val, 3, s->weights);
        if (rc == 0 && !(s->weights[0] >= 0 && s->weights[1] >= 0 && s->weights[2] >= 0 &&
                         s->weights[0] + s->weights[1] + s->weights[2] > 0))
          rc = cli_usage_error(CMD, "%s: weights must be >= 0, not all 0", opt);
        break;
      case S_SENS: rc = parse_size(opt, val, 2, 10000, &s->sensitivity_points); break;
      case S_STEPS: rc = cli_parse_long(CMD, opt, val, 4, 65536, &s->steps_per_rev); break;
      case S_TRANSIENT: rc = cli_parse_long(CMD, opt, val, 0, 1000000, &s->transient_revs); break;
      case S_RECORD: rc = cli_parse_long(CMD, opt, val, 1, 1000000, &s->record_revs); break;
      case S_THREADS:
        rc = cli_parse_long(CMD, opt, val, 1, 256, &l);
        s->threads = (int)l;
        break;
      case S_OUT: c->out = val; break;
      case S_NO_PLOTS: c->plots = 0; break;
      case S_QUIET: c->quiet = 1; break;
      case S_COUPLING: rc = cli_parse_coupling(CMD, opt, val, &c->coupling); break;
      default: break;
    }
    if (rc) return rc;
  }
  return -1;
}

/* ---- progress and the stop signals -------------------------------------------- */

/* What a signal handler may set: the study's stop flag and which signal. */
static volatile sig_atomic_t g_stop, g_signal;
static const int STOP_SIGNALS[] = {SIGINT, SIGTERM, SIGHUP};
#define N_STOP_SIGNALS ((int)(sizeof STOP_SIGNALS / sizeof STOP_SIGNALS[0]))

static void on_stop_signal(int sig) {
  g_signal = sig;
#if defined(__GNUC__) || defined(__clang__)
  __atomic_store_n(&g_stop, 1, __ATOMIC_RELAXED); /* read by the worker threads */
#else
  g_stop = 1;
#endif
}

static const char *signal_name(int sig) {
  return sig == SIGINT ? "SIGINT" : sig == SIGTERM ? "SIGTERM" : sig == SIGHUP ? "SIGHUP" : NULL;
}

typedef struct progress {
  int tty;
  size_t done, total; /* simulations of the whole study */
  double t0, last;
} progress;

/* Each call is one finished simulation. */
static void on_progress(void *ud, const char *state, const char *phase, size_t done,
                        size_t total) {
  progress *p = ud;
  ++p->done;
  const double now = study_now();
  if (!p->tty || (now - p->last < 0.2 && done != total)) return;
  p->last = now;
  const double el = now - p->t0 > 1e-9 ? now - p->t0 : 1e-9, rate = (double)p->done / el;
  const double left = p->total > p->done ? (double)(p->total - p->done) / rate : 0;
  fprintf(stderr, "\r\033[K%s: %s %zu/%zu, study %zu/%zu, %.1f simulations/s, about %.0f s left",
          state, phase, done, total, p->done, p->total, rate, left);
  fflush(stderr);
}

static void print_summary(const study_result *r) {
  static const char *const H[STUDY_NH] = {"1X", "2X", "3X"};
  for (size_t i = 0; i < r->n_states; ++i) {
    const study_state_result *R = &r->st[i];
    printf("%s: %zu designs, %zu failed", rsfd_reference_state_name((rsfd_reference_state)R->state),
           R->n_designs, R->n_failed);
    if (!R->complete) {
      printf(" (not finished)\n");
      continue;
    }
    printf("; optimum");
    for (int j = 0; j < STUDY_NV; ++j)
      printf("%s %s %.3g %s", j ? "," : "", study_vars[j].symbol, R->optimum[j],
             study_vars[j].unit);
    printf("\n");
    if (R->before.status != RSFD_OK || R->after.status != RSFD_OK) {
      printf("  verification failed: %s\n",
             R->before.status != RSFD_OK ? R->before.why : R->after.why);
      continue;
    }
    for (int k = 0; k < STUDY_NH; ++k)
      printf("  %s %.4g m -> %.4g m (%+.1f%%), surrogate error mean %.2f%% max %.2f%%%s\n", H[k],
             R->before.amp[k], R->after.amp[k],
             100 * (R->after.amp[k] - R->before.amp[k]) / R->before.amp[k], 100 * R->val_mean[k],
             100 * R->val_max[k],
             study_error_above_bound(R->val_mean[k], R->val_max[k]) == 1 ? " (above the paper's 10%)"
                                                                         : "");
    char w[1024];
    if (study_worse_warning(R, w, sizeof w)) printf("  warning: %s\n", w);
  }
}

/* The command line, for the report, with arguments a shell would split or
 * expand single-quoted. */
static void command_line(int argc, char **argv, char *buf, size_t n) {
  size_t used = (size_t)snprintf(buf, n, "rotorsfd study");
  for (int i = 0; i < argc && used < n; ++i) {
    const char *a = argv[i];
    if (a[0] && !a[strspn(a, "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789"
                             "-_=.,:/+@%")]) {
      used += (size_t)snprintf(buf + used, n - used, " %s", a);
      continue;
    }
    used += (size_t)snprintf(buf + used, n - used, " '");
    for (; *a && used + 5 < n; ++a)
      used += (size_t)(*a == '\'' ? snprintf(buf + used, n - used, "'\\''")
                                   : snprintf(buf + used, n - used, "%c", *a));
    used += (size_t)snprintf(buf + used, n - used, "'");
  }
}

int cli_study(int argc, char **argv) {
  const double t_start = study_now();
  study_cli c;
  int rc = parse(argc, argv, &c);
  if (rc >= 0) return rc;
  study_settings *s = &c.s;
  char msg[512];
  if (study_settings_check(s, msg, sizeof msg))
    return cli_usage_error(CMD, "%s", msg);
  if (c.plots && !study_plot_have_gnuplot()) {
    fprintf(stderr, "rotorsfd study: the figures need gnuplot (Debian package gnuplot-nox); "
                    "--no-plots writes the report without them\n");
    return CLI_EXIT_FAILURE;
  }
  rsfd_model *m = NULL;
  if (c.model_path) {
    char line[512] = "";
    rc = rsfd_model_load_json(&m, c.model_path, line);
    if (rc != RSFD_OK) {
      fprintf(stderr, "rotorsfd study: --model %s: %s\n", c.model_path, line[0] ? line : rsfd_strerror(rc));
      return CLI_EXIT_USAGE;
    }
    /* the study changes these: a model without them cannot be studied */
    const rsfd_reference_design d = study_sfd_design(s->start);
    if (rsfd_reference_set_design(m, &d) != RSFD_OK || rsfd_reference_set_state(m, s->states[0]) != RSFD_OK) {
      fprintf(stderr, "rotorsfd study: --model %s: %s\n", c.model_path, rsfd_model_errmsg(m));
      rsfd_model_destroy(m);
      return CLI_EXIT_USAGE;
    }
    s->model = m;
    s->model_label = c.model_path;
  }
  if (c.coupling >= 0) {
    /* the reference model, or the file's, with the coupling's kinematics changed */
    if (!m && rsfd_reference_create(&m, (rsfd_reference_state)s->states[0], NULL) != RSFD_OK) {
      fprintf(stderr, "rotorsfd study: cannot build the reference model\n");
      return CLI_EXIT_FAILURE;
    }
    if (cli_set_coupling(m, CMD, "--coupling", c.coupling) != 0) {
      rsfd_model_destroy(m);
      return CLI_EXIT_USAGE;
    }
    s->model = m;
  }
  if (path_make_dir(c.out, "--out", "rotorsfd study: ")) {
    rsfd_model_destroy(m);
    return CLI_EXIT_FAILURE;
  }
  progress p = {isatty(STDERR_FILENO) && !c.quiet, 0, study_simulation_count(s), study_now(), 0};
  s->progress = on_progress;
  s->progress_data = &p;
  g_stop = 0;
  g_signal = 0;
  s->stop = &g_stop;
  /* SIGINT, SIGTERM and SIGHUP stop the study; they stay handled while the
   * report is written (a signal then stops only the figures) */
  struct sigaction sa, old[N_STOP_SIGNALS];
  memset(&sa, 0, sizeof sa);
  sa.sa_handler = on_stop_signal;
  sigemptyset(&sa.sa_mask);
  for (int k = 0; k < N_STOP_SIGNALS; ++k) sigaction(STOP_SIGNALS[k], &sa, &old[k]);

  study_result r;
  rc = study_run(s, &r);
  if (p.tty) fputs("\r\033[K", stderr);
  int status = CLI_EXIT_OK;
  if (rc != 0) {
    fprintf(stderr, "rotorsfd study: %s\n", r.msg);
    status = CLI_EXIT_FAILURE;
  }
  if (r.stopped)
    fprintf(stderr, "rotorsfd study: stopped by %s; the report keeps what was done and says "
                    "it is incomplete\n", signal_name(g_signal) ? signal_name(g_signal) : "a signal");
  char cmdline[2048];
  command_line(argc, argv, cmdline, sizeof cmdline);
  const study_report_info info = {cmdline, c.plots, study_now() - t_start, &g_signal, 0};
  if (!c.quiet) print_summary(&r);
  const int wrc = study_report_write(c.out, &r, &info);
  for (int k = 0; k < N_STOP_SIGNALS; ++k) sigaction(STOP_SIGNALS[k], &old[k], NULL);
  if (wrc == -1) status = CLI_EXIT_FAILURE;
  else if (!c.quiet) printf("report: %s/report.md\n", c.out);
  if (fflush(stdout) != 0 && status == CLI_EXIT_OK) status = CLI_EXIT_FAILURE;
  study_result_free(&r);
  rsfd_model_destroy(m);
  /* as a shell reports a process the signal ended: 128 + its number */
  if ((r.stopped || wrc == STUDY_REPORT_STOPPED) && status == CLI_EXIT_OK)
    status = 128 + (g_signal ? (int)g_signal : SIGINT);
  return status;
}

/* The SQP iteration (Powell 1978; Han 1977): at x_k solve the QP subproblem
 * with the BFGS matrix B_k for the step d and multipliers lambda, stop when
 * the KKT conditions hold, otherwise search along d on the L1 merit
 * function, and update B_k with the change of the Lagrangian's gradient. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "rotorsfd/sfdopt/status.h"
#include "sqp_internal.h"

/* Everything a run allocates, in one block of doubles plus the QP, and the
 * run's results until it publishes them to the handle. */
typedef struct run_work {
  double *block;
  sfdopt_sqp_point pt[2];
  double *B;                   /* n x n BFGS matrix */
  double *w;                   /* m: merit weights */
  double *lambda, *mu_lo, *mu_hi; /* m, n, n: multipliers of the last QP, 0 before it */
  double *gl, *y, *tmp;        /* n each */
  double *kkt_work;            /* SFDOPT_SQP_KKT_WORK(n, m) + m + 2n: the KKT check */
  size_t *kkt_iwork;           /* n */
  size_t iters;
  int restarts;                /* BFGS resets after a stopping test failed the KKT check */
  int fresh_weights;           /* the next merit weights are |lambda| (a start or restart) */
  size_t last_hit;             /* 1 + the last iteration with a false hit, 0 before one */
  double last_step;            /* the last accepted step, |dx|_inf / (1 + |x|_inf); INFINITY
                                  before one and after a restart */
  sfdopt_sqp_eval ev;          /* with the counts and the reason */
  sfdopt_sqp_sub sub;
} run_work;

/* The doubles of run_work's block (within the bound sfdopt_sqp_sub_size
 * checked at create). */
static size_t work_doubles(const sfdopt_sqp *s) {
  const size_t n = s->n, m = s->n_eq + s->n_ineq;
  const size_t per_point = 2 * n + m + m * n;
  return 2 * per_point + n * n + 4 * m + 6 * n + SFDOPT_SQP_KKT_WORK(n, m) + m + 2 * n;
}

static int work_alloc(run_work *r, sfdopt_sqp *s) {
  const size_t n = s->n, m = s->n_eq + s->n_ineq;
  const size_t total = work_doubles(s);
  memset(r, 0, sizeof *r);
  r->block = calloc(total, sizeof *r->block); /* zero multipliers until a QP is solved */
  if (!r->block) return SFDOPT_ENOMEM;
  r->last_step = INFINITY;
  double *p = r->block;
  for (int k = 0; k < 2; ++k) {
    r->pt[k].x = p, p += n;
    r->pt[k].g = p, p += n;
    r->pt[k].c = p, p += m;
    r->pt[k].J = p, p += m * n;
  }
  r->B = p, p += n * n;
  r->w = p, p += m;
  r->lambda = p, p += m;
  r->mu_lo = p, p += n;
  r->mu_hi = p, p += n;
  r->gl = p, p += n;
  r->y = p, p += n;
  r->tmp = p, p += n;
  r->ev.s = s;
  r->ev.xt = p, p += n;
  r->ev.c_plus = p, p += m;
  r->ev.c_minus = p, p += m;
  r->kkt_work = p;
  r->kkt_iwork = malloc(n * sizeof *r->kkt_iwork);
  if (!r->kkt_iwork || sfdopt_sqp_sub_init(&r->sub, n, m)) {
    free(r->kkt_iwork);
    free(r->block);
    return SFDOPT_ENOMEM;
  }
  return SFDOPT_OK;
}

static void work_free(run_work *r) {
  free(r->block);
  free(r->kkt_iwork);
  sfdopt_sqp_sub_free(&r->sub);
}

static int status_of(sfdopt_sqp_reason r) {
  switch (r) {
    case SFDOPT_SQP_CONVERGED_KKT:
    case SFDOPT_SQP_CONVERGED_FTOL:
    case SFDOPT_SQP_CONVERGED_XTOL: return SFDOPT_OK;
    case SFDOPT_SQP_QP_INFEASIBLE: return SFDOPT_EINFEASIBLE;
    case SFDOPT_SQP_QP_FAILED: return SFDOPT_ELINALG;
    case SFDOPT_SQP_CANCELLED: return SFDOPT_ECANCELLED;
    case SFDOPT_SQP_CALLBACK_ERROR: return SFDOPT_ECALLBACK;
    case SFDOPT_SQP_NONFINITE: return SFDOPT_ENONFINITE;
    default: return SFDOPT_ENOCONVERGE;
  }
}


static double norm_inf(size_t n, const double *a) {
  double t = 0;
  for (size_t i = 0; i < n; ++i) t = fmax(t, fabs(a[i]));
  return t;
}

/* gl = grad f - J' lambda (the bound terms are constant, they cancel in y). */
static void lagrangian_gradient(const sfdopt_sqp *s, const sfdopt_sqp_point *p,
                                const double *lambda, double *gl) {
  const size_t n = s->n, m = s->n_eq + s->n_ineq;
  memcpy(gl, p->g, n * sizeof *gl);
  for (size_t i = 0; i < m; ++i)
    for (size_t j = 0; j < n; ++j) gl[j] -= lambda[i] * p->J[i * n + j];
}

/* The QP's measure of the KKT error: predicted change of f plus
 * complementarity, |g'd| + sum |lambda_i c_i| + sum mu_j (slack of bound j). */
static double kkt_error(const sfdopt_sqp *s, const run_work *r, const sfdopt_sqp_point *p,
                        const double *d) {
  const size_t n = s->n, m = s->n_eq + s->n_ineq;
  double e = fabs(sfdopt_dot(p->g, d, n));
  for (size_t i = 0; i < m; ++i) e += fabs(r->lambda[i] * p->c[i]);
  for (size_t j = 0; j < n; ++j) {
    if (r->mu_lo[j] != 0) e += r->mu_lo[j] * (p->x[j] - s->lo[j]);
    if (r->mu_hi[j] != 0) e += r->mu_hi[j] * (s->hi[j] - p->x[j]);
  }
  return e;
}

/* Powell's (1978, eq. 4.4) weights: w = |lambda| first, then
 * max(|lambda|, (w + |lambda|) / 2), so they never fall below |lambda|. */
static void update_weights(size_t m, double *w, const double *lambda, int first) {
  for (size_t i = 0; i < m; ++i) {
    const double a = fabs(lambda[i]);
    w[i] = first ? a : fmax(a, 0.5 * (w[i] + a));
  }
}

/* The penalty part of phi's directional derivative along a QP step that
 * reduces the linearised violation by the factor (1 - delta). */
static double penalty_term(const sfdopt_sqp *s, const double *w, const double *c) {
  return sfdopt_sqp_merit(s, w, 0, c);
}

static int check_start(sfdopt_sqp *s, const double *x) {
  if (!s->obj) {
    sfdopt_errmsg_set(s->errmsg, "sfdopt_sqp_run: no objective (sfdopt_sqp_set_objective)");
    return SFDOPT_EINVAL;
  }
  if (s->n_eq + s->n_ineq && !s->con) {
    sfdopt_errmsg_set(s->errmsg,
                      "sfdopt_sqp_run: %zu constraints but no constraint callback "
                      "(sfdopt_sqp_set_constraints)",
                      s->n_eq + s->n_ineq);
    return SFDOPT_EINVAL;
  }
  for (size_t j = 0; j < s->n; ++j)
    if (!isfinite(x[j])) {
      sfdopt_errmsg_set(s->errmsg, "sfdopt_sqp_run: starting point x[%zu] = %g is not finite",
                        j, x[j]);
      return SFDOPT_EINVAL;
    }
  return SFDOPT_OK;
}

/* The elastic penalty's cap, reached only when |f| or |g|_inf exceeds
 * 1e146: it keeps rho (delta + delta^2 / 2) and the multipliers of order
 * rho it brings finite (f = 1e305 would make 1e4 |f| overflow). */
#define RHO_MAX 1e150

/* Record why the QP at iteration k failed. The QP solver returns
 * SFDOPT_EINVAL only for non-finite data (its sizes always fit), which
 * finite callback values can only give by overflow: SFDOPT_ENONFINITE. */
static void qp_failure(sfdopt_sqp *s, run_work *r, size_t k, int st) {
  if (st == SFDOPT_EINVAL) {
    sfdopt_errmsg_set(s->errmsg,
                      "sfdopt_sqp_run: the QP subproblem at iteration %zu overflowed (a "
                      "non-finite BFGS matrix entry, or a distance x - lo / hi - x to a bound)",
                      k);
    r->ev.reason = SFDOPT_SQP_NONFINITE;
    return;
  }
  const char *why = st == SFDOPT_ELINALG     ? "its Hessian is not positive definite"
                    : st == SFDOPT_ENOCONVERGE ? "the dual active-set method reached its "
                                                 "iteration cap (round-off)"
                    : st == SFDOPT_EINFEASIBLE ? "even its elastic form has no feasible "
                                                 "point (round-off)"
                                               : sfdopt_strerror(st);
  sfdopt_errmsg_set(s->errmsg, "sfdopt_sqp_run: the QP subproblem at iteration %zu failed: %s",
                    k, why);
  r->ev.reason = SFDOPT_SQP_QP_FAILED;
}

/* The QP solve of iteration k at p; on a failed factorisation (B lost
 * positive definiteness to round-off) B is reset to the identity once. */
static int solve_subproblem(sfdopt_sqp *s, run_work *r, const sfdopt_sqp_point *p, size_t k) {
  /* f and g are finite, their sum at worst +inf: fmin keeps rho finite */
  const double rho = fmin(1e4 * (1 + fabs(p->f) + norm_inf(s->n, p->g)), RHO_MAX);
  int st = sfdopt_sqp_sub_solve(&r->sub, s, r->B, p, rho);
  if (st == SFDOPT_ELINALG) {
    sfdopt_sqp_bfgs_reset(s->n, r->B, 1);
    st = sfdopt_sqp_sub_solve(&r->sub, s, r->B, p, rho);
  }
  if (st) {
    qp_failure(s, r, k, st);
    return st;
  }
  sfdopt_sqp_sub_multipliers(&r->sub, r->lambda, r->mu_lo, r->mu_hi);
  return SFDOPT_OK;
}

/* Whether p is a stationary point of the L1 violation
 * v = sum_E |c_i| + sum_I max(0, -c_i) with v > ctol: its (projected)
 * gradient negligible beside v / (1 + |x|). Asked only once a run has
 * failed, so no run that converges can change. Near such a point the
 * linearised constraints are consistent only through an ever longer step
 * (x0^2 + x1^2 + 1 = 0 near 0 asks |d| ~ 1 / |x|), which the line search
 * then cannot use or which overflows the callbacks: the problem is locally
 * infeasible, whatever the failure that showed it. */
static int violation_stationary(const sfdopt_sqp *s, const sfdopt_sqp_point *p, double ctol) {
  const size_t n = s->n, m = s->n_eq + s->n_ineq;
  double v = 0, gmax = 0;
  for (size_t i = 0; i < m; ++i) v += i < s->n_eq ? fabs(p->c[i]) : fmax(0, -p->c[i]);
  if (!(v > ctol)) return 0;
  for (size_t j = 0; j < n; ++j) {
    double gj = 0;
    for (size_t i = 0; i < m; ++i) {
      const double sgn = i < s->n_eq ? (p->c[i] > 0) - (p->c[i] < 0) : -(p->c[i] < 0);
      gj += sgn * p->J[i * n + j];
    }
    /* at a bound, a gradient pushing outward is no descent */
    if ((p->x[j] <= s->lo[j] && gj > 0) || (p->x[j] >= s->hi[j] && gj < 0)) gj = 0;
    gmax = fmax(gmax, fabs(gj));
  }
  /* 1e-6: above a forward difference's error in J (~ sqrt(eps) |c''|) */
  return gmax * (1 + norm_inf(n, p->x)) <= 1e-6 * v;
}

/* A line search that failed, or an overflow (of a callback at a trial point,
 * of the BFGS matrix in the QP), at a stationary point of the violation:
 * SFDOPT_SQP_QP_INFEASIBLE. */
static void diagnose_infeasible(sfdopt_sqp *s, run_work *r, const sfdopt_sqp_point *cur,
                                 size_t k) {
  if (r->ev.reason != SFDOPT_SQP_LINESEARCH_FAILED && r->ev.reason != SFDOPT_SQP_NONFINITE)
    return;
  if (!violation_stationary(s, cur, s->opt[SFDOPT_SQP_CTOL])) return;
  sfdopt_errmsg_set(s->errmsg,
                    "sfdopt_sqp_run: the constraints are locally infeasible: at iteration %zu "
                    "their violation %g is stationary (the linearised constraints are "
                    "inconsistent but for an unbounded step)",
                    k, sfdopt_sqp_violation_of(s, cur->c));
  r->ev.reason = SFDOPT_SQP_QP_INFEASIBLE;
}

/* Resets of the BFGS matrix after a stopping test is met away from a KKT
 * point, per run, before SFDOPT_SQP_STALLED. */
#define MAX_RESTARTS 2

/* Whether the KKT conditions hold at p with least-squares multipliers
 * computed there (sqp_kkt.c), to tau = sqrt(KKT_TOL): stationarity
 * <= tau (1 + |grad f|_inf), complementarity <= tau (1 + |f|), violation
 * <= CTOL. With B = I the QP's |g'd| is the squared projected gradient, so
 * tau is the gradient's share of the QP measure KKT_TOL. */
static int kkt_holds(const sfdopt_sqp *s, run_work *r, const sfdopt_sqp_point *p,
                     sfdopt_sqp_kkt *k) {
  const size_t n = s->n, m = s->n_eq + s->n_ineq;
  const double tau = sqrt(s->opt[SFDOPT_SQP_KKT_TOL]), ctol = s->opt[SFDOPT_SQP_CTOL];
  double *lambda = r->kkt_work + SFDOPT_SQP_KKT_WORK(n, m), *mu_lo = lambda + m,
         *mu_hi = mu_lo + n;
  sfdopt_sqp_kkt_check(s, p, fmax(ctol, tau), k, lambda, mu_lo, mu_hi, r->kkt_work,
                       r->kkt_iwork);
  return k->violation <= ctol && k->stationarity <= tau * (1 + k->grad_norm) &&
         k->complementarity <= tau * (1 + fabs(p->f));
}

/* What a false hit (a stopping test met where the KKT conditions do not
 * hold) leads to. */
enum { HIT_PROCEED, HIT_RESTARTED, HIT_STALLED };

/* A step this small relative to x is no progress: the iteration has
 * stopped moving (sqrt of the double epsilon). */
#define STALL_STEP 1.5e-8

/* A stopping test (what) was met at iteration k where the KKT conditions do
 * not hold. While the iteration still moves, that is no stall and it goes
 * on: near a solution with curvature above 1, |g'd| ~ |grad L|^2 /
 * curvature passes KKT_TOL an iteration before |grad L| passes tau, and
 * where |f| is large beside |grad f|^2 the QP's test (scaled by 1 + |f|)
 * passes on every iteration long before the check does. A stall is a second
 * false hit in a row after a step of no progress (below STALL_STEP): B has
 * grown huge along a direction grad L still points in, so the QP's step and
 * its predicted change vanish there. Then B is reset to I, and the merit
 * weights to the next QP's |lambda| (weights left from the huge multipliers
 * that made B so would hold every step to a crawl on the constraints), at
 * most MAX_RESTARTS times, each counted only once a step after it has
 * stalled again; then SFDOPT_SQP_STALLED. */
static int false_hit(sfdopt_sqp *s, run_work *r, const sfdopt_sqp_kkt *kk, size_t k,
                     const char *what) {
  const int again = r->last_hit == k; /* the previous iteration was one too */
  r->last_hit = k + 1;
  if (!again || !(r->last_step <= STALL_STEP)) return HIT_PROCEED;
  if (r->restarts < MAX_RESTARTS) {
    ++r->restarts;
    sfdopt_sqp_bfgs_reset(s->n, r->B, 1);
    r->fresh_weights = 1;
    r->last_step = INFINITY; /* the next stall needs a step of its own */
    return HIT_RESTARTED;
  }
  sfdopt_errmsg_set(s->errmsg,
                    "sfdopt_sqp_run: stalled at iteration %zu: %s, but the KKT conditions do "
                    "not hold there (stationarity %g, complementarity %g with least-squares "
                    "multipliers), after %d resets of the BFGS matrix",
                    k, what, kk->stationarity, kk->complementarity, MAX_RESTARTS);
  r->ev.reason = SFDOPT_SQP_STALLED;
  return HIT_STALLED;
}

/* The iteration proper; the current point ends in *cur. */
static void iterate(sfdopt_sqp *s, run_work *r, sfdopt_sqp_point **cur_io) {
  const size_t n = s->n, m = s->n_eq + s->n_ineq;
  const double ctol = s->opt[SFDOPT_SQP_CTOL];
  sfdopt_sqp_point *cur = *cur_io, *trial = cur == &r->pt[0] ? &r->pt[1] : &r->pt[0];
  sfdopt_sqp_bfgs_reset(n, r->B, 1);
  r->fresh_weights = 1;
  for (size_t k = 0;; ++k) {
    if (solve_subproblem(s, r, cur, k)) {
      diagnose_infeasible(s, r, cur, k);
      break;
    }
    const double *d = r->sub.sol;
    const double viol = sfdopt_sqp_violation_of(s, cur->c);
    if (!r->sub.relaxed && viol <= ctol &&
        kkt_error(s, r, cur, d) <= s->opt[SFDOPT_SQP_KKT_TOL] * (1 + fabs(cur->f))) {
      sfdopt_sqp_kkt kk;
      if (kkt_holds(s, r, cur, &kk)) {
        r->ev.reason = SFDOPT_SQP_CONVERGED_KKT;
        break;
      }
      const int h = false_hit(s, r, &kk, k, "the QP's KKT measure is below KKT_TOL");
      if (h == HIT_STALLED) break;
      if (h == HIT_RESTARTED) continue; /* the QP again, at the same point with B = I */
    }
    const double delta = r->sub.delta;
    if (r->sub.relaxed && delta >= 1 - 1e-8 &&
        norm_inf(n, d) <= 1e-12 * (1 + norm_inf(n, cur->x))) {
      sfdopt_errmsg_set(s->errmsg,
                        "sfdopt_sqp_run: the linearised constraints are inconsistent and no "
                        "step reduces their violation %g",
                        viol);
      r->ev.reason = SFDOPT_SQP_QP_INFEASIBLE;
      break;
    }
    if (k >= (size_t)s->opt[SFDOPT_SQP_MAX_ITER]) {
      sfdopt_errmsg_set(s->errmsg, "sfdopt_sqp_run: SFDOPT_SQP_MAX_ITER = %g iterations reached",
                        s->opt[SFDOPT_SQP_MAX_ITER]);
      r->ev.reason = SFDOPT_SQP_MAX_ITERATIONS;
      break;
    }
    update_weights(m, r->w, r->lambda, r->fresh_weights);
    r->fresh_weights = 0;
    const double D =
        sfdopt_dot(cur->g, d, n) - (1 - delta) * penalty_term(s, r->w, cur->c);
    double alpha;
    if (sfdopt_sqp_line_search(&r->ev, cur, d, r->w, D, trial, &alpha)) {
      diagnose_infeasible(s, r, cur, k);
      break;
    }
    if (sfdopt_sqp_derivatives(&r->ev, trial)) break;
    ++r->iters;

    /* damped BFGS on the Lagrangian with the new multipliers */
    double *sv = r->tmp;
    for (size_t j = 0; j < n; ++j) sv[j] = trial->x[j] - cur->x[j];
    lagrangian_gradient(s, trial, r->lambda, r->y);
    lagrangian_gradient(s, cur, r->lambda, r->gl);
    for (size_t j = 0; j < n; ++j) r->y[j] -= r->gl[j];
    double *work = r->gl;
    sfdopt_sqp_bfgs_update(n, r->B, sv, r->y, s->opt[SFDOPT_SQP_BFGS_DAMPING], work);

    const double df = fabs(trial->f - cur->f), dx = norm_inf(n, sv);
    sfdopt_sqp_point *t = cur;
    cur = trial;
    trial = t;
    r->last_step = dx / (1 + norm_inf(n, cur->x));
    if (sfdopt_sqp_violation_of(s, cur->c) <= ctol) {
      const int ftol = df < s->opt[SFDOPT_SQP_FTOL] * (1 + fabs(cur->f));
      const int xtol = !ftol && dx < s->opt[SFDOPT_SQP_XTOL] * (1 + norm_inf(n, cur->x));
      if (ftol || xtol) {
        sfdopt_sqp_kkt kk;
        if (kkt_holds(s, r, cur, &kk)) {
          r->ev.reason = ftol ? SFDOPT_SQP_CONVERGED_FTOL : SFDOPT_SQP_CONVERGED_XTOL;
          break;
        }
        if (false_hit(s, r, &kk, k,
                      ftol ? "the change of f is below FTOL" : "the change of x is below XTOL") ==
            HIT_STALLED)
          break;
      }
    }
  }
  *cur_io = cur;
}

/* The results of a run that got past its starting point, all at once: the
 * handle never holds a mix of two runs. */
static void publish(sfdopt_sqp *s, const run_work *r, const sfdopt_sqp_point *cur) {
  const size_t n = s->n, m = s->n_eq + s->n_ineq;
  s->reason = r->ev.reason;
  s->iters = r->iters;
  s->nfev = r->ev.nfev;
  s->ngev = r->ev.ngev;
  s->viol = sfdopt_sqp_violation_of(s, cur->c);
  if (m) memcpy(s->lambda, r->lambda, m * sizeof *s->lambda);
  memcpy(s->mu_lo, r->mu_lo, n * sizeof *s->mu_lo);
  memcpy(s->mu_hi, r->mu_hi, n * sizeof *s->mu_hi);
}

int sfdopt_sqp_run(sfdopt_sqp *s, double *x, double *f) {
  if (!s) return SFDOPT_EINVAL;
  if (!x) {
    sfdopt_errmsg_set(s->errmsg, "sfdopt_sqp_run: x is NULL");
    return SFDOPT_EINVAL;
  }
  int st = check_start(s, x);
  if (st) return st;
  run_work r;
  if (work_alloc(&r, s)) {
    sfdopt_errmsg_set(s->errmsg,
                      "sfdopt_sqp_run: out of memory for the workspace of %zu variables and "
                      "%zu constraints (%zu bytes, and the QP's)",
                      s->n, s->n_eq + s->n_ineq, work_doubles(s) * sizeof(double));
    return SFDOPT_ENOMEM;
  }
  const size_t n = s->n;
  s->stop = 0;
  r.ev.reason = SFDOPT_SQP_NOT_RUN;
  sfdopt_sqp_point *cur = &r.pt[0];
  for (size_t j = 0; j < n; ++j) cur->x[j] = fmin(s->hi[j], fmax(s->lo[j], x[j]));
  st = sfdopt_sqp_evaluate(&r.ev, cur);
  if (!st) st = sfdopt_sqp_derivatives(&r.ev, cur);
  if (st) { /* the start failed: x, f and the previous run's results stay */
    work_free(&r);
    return st;
  }
  iterate(s, &r, &cur);
  memcpy(x, cur->x, n * sizeof *x);
  if (f) *f = cur->f;
  publish(s, &r, cur);
  work_free(&r);
  return status_of(s->reason);
}

/* libsfdopt — sequential quadratic programming (SQP) for smooth nonlinear
 * programs
 *
 *     minimise f(x), x in R^n,
 *     subject to  c_i(x)  = 0,  i = 0 .. n_eq-1          (equalities)
 *                 c_i(x) >= 0,  i = n_eq .. n_eq+n_ineq-1 (inequalities)
 *                 lo <= x <= hi                            (bounds)
 *
 * Inequalities are "c(x) >= 0", the convention of Hock & Schittkowski and of
 * SLSQP. One callback returns all m = n_eq + n_ineq constraint values,
 * equalities first. Gradients come from the callbacks or, when these say
 * they do not supply them, from finite differences.
 *
 * Method (docs/sfdopt-sqp.md): Powell's (1978) damped BFGS approximation of
 * the Lagrangian Hessian; each QP subproblem solved by the dual active-set
 * method of Goldfarb & Idnani (1983) on a LAPACKE Cholesky factor, with an
 * elastic variable when the linearised constraints are inconsistent; an L1
 * exact-penalty (Han 1977, Powell 1978) backtracking line search.
 *
 * A handle is used by one thread at a time; clone it for another thread. */
#ifndef SFDOPT_SQP_H
#define SFDOPT_SQP_H

#include <stddef.h>

#include "rotorsfd/sfdopt/export.h"
#include "rotorsfd/sfdopt/status.h"

SFDOPT_EXTERN_C_BEGIN

typedef struct sfdopt_sqp sfdopt_sqp;

/* Objective: write f(x) to *f and, when grad is not NULL, the gradient
 * (n values) to grad. Return 0, or non-zero to abort the run
 * (SFDOPT_ECALLBACK). grad is only ever non-NULL when the objective was
 * registered as supplying gradients. */
typedef int (*sfdopt_sqp_objective_fn)(void *userdata, const double *x, double *f, double *grad);

/* Constraints: write the m = n_eq + n_ineq values (equalities first) to c
 * and, when jac is not NULL, the m x n Jacobian, row-major
 * (jac[i*n + j] = d c_i / d x_j). Return 0, or non-zero to abort. */
typedef int (*sfdopt_sqp_constraints_fn)(void *userdata, const double *x, double *c,
                                         double *jac);

/* Options (sfdopt_sqp_set / _get / _param_bounds). Values are stable. */
typedef enum sfdopt_sqp_param {
  SFDOPT_SQP_MAX_ITER = 1,      /* major iterations, integer, default 100, [1, 1e9] */
  SFDOPT_SQP_MAX_EVAL = 2,      /* objective calls incl. finite differences, integer,
                                   default 0 = no limit, [0, 1e15] */
  SFDOPT_SQP_KKT_TOL = 3,       /* stop when the QP's predicted change
                                   |g'd| + sum |lambda_i c_i| <= KKT_TOL (1 + |f|)
                                   and violation <= CTOL, and the KKT conditions hold
                                   at the point with least-squares multipliers to
                                   tau = sqrt(KKT_TOL): stationarity <= tau (1 + |g|),
                                   complementarity <= tau (1 + |f|); default 1e-10,
                                   [0, 1] */
  SFDOPT_SQP_FTOL = 4,          /* stop when |f_k - f_k-1| < FTOL (1 + |f|),
                                   violation <= CTOL and the KKT check above holds;
                                   default 0 (off), [0, 1] */
  SFDOPT_SQP_XTOL = 5,          /* stop when |x_k - x_k-1|_inf < XTOL (1 + |x|_inf),
                                   violation <= CTOL and the KKT check above holds;
                                   default 0 (off), [0, 1] */
  SFDOPT_SQP_CTOL = 6,          /* constraint violation accepted as feasible
                                   (max norm), default 1e-9, [0, 1e300] */
  SFDOPT_SQP_FD_METHOD = 7,     /* finite differences: 0 forward (default), 1 central */
  SFDOPT_SQP_FD_STEP = 8,       /* relative FD step h_j = FD_STEP max(1, |x_j|);
                                   default 0 = automatic (sqrt(eps) forward,
                                   cbrt(eps) central), [0, 0.1] */
  SFDOPT_SQP_BFGS_DAMPING = 9   /* Powell's damping threshold: the update keeps
                                   s'y >= DAMPING s'Bs; default 0.2, [0, 0.99];
                                   0 skips updates with s'y <= 0 instead */
} sfdopt_sqp_param;

/* Why the last run ended. Values are stable. */
typedef enum sfdopt_sqp_reason {
  SFDOPT_SQP_NOT_RUN = 0,
  SFDOPT_SQP_CONVERGED_KKT = 1,     /* KKT_TOL and CTOL met (status SFDOPT_OK) */
  SFDOPT_SQP_CONVERGED_FTOL = 2,    /* FTOL and CTOL met (SFDOPT_OK) */
  SFDOPT_SQP_CONVERGED_XTOL = 3,    /* XTOL and CTOL met (SFDOPT_OK) */
  SFDOPT_SQP_MAX_ITERATIONS = 4,    /* SFDOPT_ENOCONVERGE */
  SFDOPT_SQP_MAX_EVALUATIONS = 5,   /* SFDOPT_ENOCONVERGE */
  SFDOPT_SQP_LINESEARCH_FAILED = 6, /* no acceptable step along the QP's
                                       direction (SFDOPT_ENOCONVERGE) */
  SFDOPT_SQP_QP_INFEASIBLE = 7,     /* even the relaxed linearisation cannot
                                       reduce the violation: locally infeasible
                                       (SFDOPT_EINFEASIBLE) */
  SFDOPT_SQP_QP_FAILED = 8,         /* the QP solver failed (SFDOPT_ELINALG) */
  SFDOPT_SQP_CANCELLED = 9,         /* sfdopt_sqp_force_stop (SFDOPT_ECANCELLED) */
  SFDOPT_SQP_CALLBACK_ERROR = 10,   /* a callback returned non-zero (SFDOPT_ECALLBACK) */
  SFDOPT_SQP_NONFINITE = 11,        /* a callback gave NaN/Inf, or the QP subproblem
                                       overflowed from finite values (SFDOPT_ENONFINITE) */
  SFDOPT_SQP_STALLED = 12,          /* a stopping test (KKT_TOL, FTOL or XTOL) was met
                                       where the KKT conditions with least-squares
                                       multipliers do not hold, again after the BFGS
                                       matrix was reset (SFDOPT_ENOCONVERGE) */
  /* Deprecated, kept through 0.x: the old name of SFDOPT_SQP_CANCELLED. */
  SFDOPT_SQP_STOPPED SFDOPT_DEPRECATED_ENUMERATOR("use SFDOPT_SQP_CANCELLED") =
      SFDOPT_SQP_CANCELLED
} sfdopt_sqp_reason;

/* n_vars >= 1 variables, n_eq equalities, n_ineq inequalities, each at most
 * 1e5 (else SFDOPT_EINVAL). SFDOPT_ENOMEM when the run's arrays (about
 * (m + 2n) n doubles) would not fit in size_t, checked before anything is
 * allocated, or when an allocation fails. Defaults: unbounded, no
 * callbacks, the options' defaults above. */
SFDOPT_API int sfdopt_sqp_create(sfdopt_sqp **out, size_t n_vars, size_t n_eq, size_t n_ineq);
SFDOPT_API void sfdopt_sqp_destroy(sfdopt_sqp *s);
/* Deep copy of settings (bounds, callbacks with their userdata, options);
 * the results of the last run are copied too. */
SFDOPT_API int sfdopt_sqp_clone(const sfdopt_sqp *s, sfdopt_sqp **out);

SFDOPT_API int sfdopt_sqp_set(sfdopt_sqp *s, sfdopt_sqp_param p, double value);
SFDOPT_API int sfdopt_sqp_get(const sfdopt_sqp *s, sfdopt_sqp_param p, double *value);
SFDOPT_API int sfdopt_sqp_param_bounds(sfdopt_sqp_param p, double *lo, double *hi);
/* Message of the last call on s that failed (a setter or a run, whatever
 * its status, SFDOPT_ECANCELLED and SFDOPT_ENOMEM included); a call that
 * succeeds leaves it as it was, a run does not clear it when it starts;
 * "" until a call fails. */
SFDOPT_API const char *sfdopt_sqp_errmsg(const sfdopt_sqp *s);

/* Bounds lo[0..n), hi[0..n); -HUGE_VAL / +HUGE_VAL mean unbounded, either
 * array may be NULL (unbounded on that side). lo_j > hi_j or a NaN gives
 * SFDOPT_EINVAL naming the index. */
SFDOPT_API int sfdopt_sqp_set_bounds(sfdopt_sqp *s, const double *lo, const double *hi);
/* has_gradient != 0: f supplies gradients; 0: forward/central differences.
 * f == NULL clears the objective (a run then fails with SFDOPT_EINVAL). */
SFDOPT_API int sfdopt_sqp_set_objective(sfdopt_sqp *s, sfdopt_sqp_objective_fn f,
                                        int has_gradient, void *userdata);
/* Required when n_eq + n_ineq > 0. has_jacobian as for the objective;
 * c == NULL clears the callback. */
SFDOPT_API int sfdopt_sqp_set_constraints(sfdopt_sqp *s, sfdopt_sqp_constraints_fn c,
                                          int has_jacobian, void *userdata);

/* Ask the running sfdopt_sqp_run to return SFDOPT_ECANCELLED (reason
 * SFDOPT_SQP_CANCELLED) at its next check, made before every callback call,
 * with the results so far (the last accepted iterate). It only sets a
 * volatile sig_atomic_t flag, so it may be called from one of the run's own
 * callbacks or from a signal handler (Ctrl-C), not from another thread.
 * Each run clears the request when it starts, so a request made between
 * runs is dropped. */
SFDOPT_API int sfdopt_sqp_force_stop(sfdopt_sqp *s);

/* Minimise from x[0..n) (clipped into the bounds first). Returns SFDOPT_OK
 * on convergence, only ever at a point where the KKT conditions hold with
 * least-squares multipliers computed there (docs/sfdopt-sqp.md,
 * "Termination"), else the status listed with the reason. Once the starting
 * point is evaluated (with its derivatives), the run ends with x and *f
 * (f may be NULL) holding the last accepted iterate and the results below
 * all describing this run. A run that fails before (SFDOPT_EINVAL,
 * SFDOPT_ENOMEM, or a callback failure, non-finite value, cancellation or
 * evaluation limit at the starting point) leaves x, *f and the previous
 * run's results as they were; only the status and errmsg say why. */
SFDOPT_API int sfdopt_sqp_run(sfdopt_sqp *s, double *x, double *f);

/* Results of the last run that got past its starting point (see
 * sfdopt_sqp_run); SFDOPT_SQP_NOT_RUN, zero counts, a NaN violation and zero
 * multipliers before one. */
SFDOPT_API sfdopt_sqp_reason sfdopt_sqp_termination(const sfdopt_sqp *s);
/* Never NULL; static storage ("converged (KKT)", ...). */
SFDOPT_API const char *sfdopt_sqp_reason_to_string(sfdopt_sqp_reason r);
/* Major iterations done. */
SFDOPT_API size_t sfdopt_sqp_iteration_count(const sfdopt_sqp *s);
/* Objective calls (values, including those of finite differences). */
SFDOPT_API size_t sfdopt_sqp_evaluation_count(const sfdopt_sqp *s);
/* Gradients of the objective computed (by the callback or by differences). */
SFDOPT_API size_t sfdopt_sqp_gradient_evaluation_count(const sfdopt_sqp *s);
/* Constraint violation at the returned point: max(|c_eq|, max(0, -c_ineq)). */
SFDOPT_API double sfdopt_sqp_violation(const sfdopt_sqp *s);
/* Lagrange multipliers of the last QP subproblem solved in that run, m
 * values in constraint order, with grad f = sum_i lambda_i grad c_i + mu_lo
 * - mu_hi at the QP's point; lambda_i >= 0 for inequalities. That point is
 * the returned one, except after SFDOPT_SQP_CONVERGED_FTOL / _XTOL (the
 * QP of the step that met the test, at the iterate before the returned
 * one) and after a QP failure in a later iteration (the previous
 * iteration's QP). Zero when the run's first QP failed. */
SFDOPT_API int sfdopt_sqp_multipliers(const sfdopt_sqp *s, double *lambda);
/* Multipliers of the lower and upper bounds from the same QP (n values
 * each, >= 0; either pointer may be NULL). */
SFDOPT_API int sfdopt_sqp_bound_multipliers(const sfdopt_sqp *s, double *mu_lo, double *mu_hi);

/* ---- Deprecated names, kept through 0.x (exported, same behaviour; calls
 * warn). docs/api-conventions.md gives the naming rules. */
SFDOPT_DEPRECATED("use sfdopt_sqp_iteration_count")
SFDOPT_API size_t sfdopt_sqp_iterations(const sfdopt_sqp *s);
SFDOPT_DEPRECATED("use sfdopt_sqp_evaluation_count")
SFDOPT_API size_t sfdopt_sqp_evaluations(const sfdopt_sqp *s);
SFDOPT_DEPRECATED("use sfdopt_sqp_gradient_evaluation_count")
SFDOPT_API size_t sfdopt_sqp_gradient_evaluations(const sfdopt_sqp *s);

SFDOPT_EXTERN_C_END

#endif /* SFDOPT_SQP_H */

/* Internal to the SQP solver (include/rotorsfd/sfdopt/sqp.h): the handle,
 * the general dense QP solver, the BFGS update, the evaluation layer and the
 * line search. Nothing here is exported. */
#ifndef SFDOPT_SQP_INTERNAL_H
#define SFDOPT_SQP_INTERNAL_H

#include <signal.h>
#include <stddef.h>

#include "common/internal.h"
#include "rotorsfd/sfdopt/sqp.h"

/* ---- the handle (sqp.c) --------------------------------------------------- */

#define SFDOPT_SQP_N_PARAMS 10 /* one slot per sfdopt_sqp_param value, [0] unused */

struct sfdopt_sqp {
  size_t n, n_eq, n_ineq;
  double *lo, *hi; /* n each, +-HUGE_VAL when unbounded */
  sfdopt_sqp_objective_fn obj;
  int obj_grad;
  void *obj_ud;
  sfdopt_sqp_constraints_fn con;
  int con_jac;
  void *con_ud;
  double opt[SFDOPT_SQP_N_PARAMS];
  volatile sig_atomic_t stop; /* force_stop request (also from a signal handler) */
  /* results of the last run that got past its starting point, all from
   * that one run (sqp_run.c publishes them together) */
  sfdopt_sqp_reason reason;
  size_t iters, nfev, ngev;
  double viol;
  double *lambda;       /* m */
  double *mu_lo, *mu_hi; /* n each */
  char errmsg[SFDOPT_ERRMSG_LEN];
};

/* ---- dense convex QP, Goldfarb & Idnani (1983) dual active set (sqp_qp.c) ---
 *
 *   minimise 1/2 x'Gx + g'x  subject to  A_i x + b_i = 0 (i < n_eq),
 *                                        A_i x + b_i >= 0 (n_eq <= i < n_eq+n_ineq),
 * G symmetric positive definite (n x n), A row-major (n_eq+n_ineq) x n. */
typedef struct sfdopt_qp sfdopt_qp;

/* Workspace for up to n variables and m constraints; NULL when out of memory. */
sfdopt_qp *sfdopt_qp_create(size_t n, size_t m);
void sfdopt_qp_destroy(sfdopt_qp *q);
/* Solve. x (n) receives the solution, u (n_eq+n_ineq) the multipliers
 * (G x + g = sum_i u_i A_i', u_i >= 0 for inequalities, 0 when inactive).
 * Returns SFDOPT_OK, SFDOPT_EINFEASIBLE (no feasible point),
 * SFDOPT_ELINALG (G not positive definite, or dependent equalities),
 * SFDOPT_ENOCONVERGE (iteration cap, a safeguard) or SFDOPT_EINVAL (sizes
 * beyond the workspace, or a non-finite input). */
int sfdopt_qp_solve(sfdopt_qp *q, size_t n, const double *G, const double *g, size_t n_eq,
                    size_t n_ineq, const double *A, const double *b, double *x, double *u);

/* ---- damped BFGS (sqp_bfgs.c) --------------------------------------------- */

/* B := scale I. */
void sfdopt_sqp_bfgs_reset(size_t n, double *B, double scale);
/* Powell's (1978) damped BFGS update of the symmetric positive definite B
 * with the step s and the change y of the Lagrangian's gradient (y is
 * overwritten by the damped vector). work: n doubles. Returns 1 if B was
 * updated, 0 if the update was skipped. */
int sfdopt_sqp_bfgs_update(size_t n, double *B, const double *s, double *y, double damping,
                           double *work);

/* ---- evaluations: callbacks, finite differences, counts (sqp_eval.c) ------ */

/* A point with its values and, once computed, its derivatives. */
typedef struct sfdopt_sqp_point {
  double *x; /* n */
  double f;
  double *g; /* n, gradient of f (valid when has_g) */
  double *c; /* m */
  double *J; /* m x n row-major Jacobian of c (valid when has_J) */
  int has_g, has_J;
} sfdopt_sqp_point;

/* The evaluation state of one run: its counts and, once it fails, why.
 * They are published to the handle only when the run ends (sqp_run.c). */
typedef struct sfdopt_sqp_eval {
  sfdopt_sqp *s;
  double *xt;               /* n: finite-difference point */
  double *c_plus, *c_minus; /* m each: constraints there */
  size_t nfev, ngev;        /* objective values and gradients so far */
  sfdopt_sqp_reason reason; /* set by a failure */
} sfdopt_sqp_eval;

/* Evaluate f and c at p->x, with the callbacks' own derivatives where they
 * supply them: they are requested with every value, so an accepted trial
 * point needs no second call. Returns SFDOPT_OK or the run's failure status,
 * with e->reason and s->errmsg set. */
int sfdopt_sqp_evaluate(sfdopt_sqp_eval *e, sfdopt_sqp_point *p);
/* Complete the derivatives of an evaluated point (finite differences where
 * the callbacks give none); a no-op when it has them. */
int sfdopt_sqp_derivatives(sfdopt_sqp_eval *e, sfdopt_sqp_point *p);
/* max(|c_eq|, max(0, -c_ineq)). */
double sfdopt_sqp_violation_of(const sfdopt_sqp *s, const double *c);

/* ---- the QP subproblem of one SQP iteration (sqp_subproblem.c) ----------- */

typedef struct sfdopt_sqp_sub {
  size_t n, m;
  double *G, *gq;   /* (n+1)^2, n+1: the QP's Hessian and gradient */
  double *A, *b;    /* rows x (n+1), rows: rows = m + finite bounds (+ 2) */
  double *sol, *u;  /* n+1, rows: solution (d, delta) and multipliers */
  long *bound_var;  /* per row past m: j+1 for lo_j, -(j+1) for hi_j, 0 for delta */
  size_t rows;
  int relaxed;      /* 1 if the elastic form was solved */
  double delta;     /* its elastic variable (0 when not relaxed) */
  sfdopt_qp *qp;
} sfdopt_sqp_sub;

/* The subproblem's sizes for n variables and m constraints: nv = n + 1
 * variables and rows = m + 2n + 2 rows. Returns 0 when 8 rows x nv doubles
 * would overflow size_t: every array of a run, the run's block of
 * sqp_run.c included, is smaller than that, so sfdopt_sqp_create checks this
 * once and the allocations need no further checks. */
int sfdopt_sqp_sub_size(size_t n, size_t m, size_t *nv, size_t *rows);
int sfdopt_sqp_sub_init(sfdopt_sqp_sub *q, size_t n, size_t m);
void sfdopt_sqp_sub_free(sfdopt_sqp_sub *q);
/* Solve the subproblem at p (which has derivatives) with the Hessian B;
 * rho is the elastic penalty. The step is q->sol[0..n). Returns the QP
 * solver's status. */
int sfdopt_sqp_sub_solve(sfdopt_sqp_sub *q, const sfdopt_sqp *s, const double *B,
                         const sfdopt_sqp_point *p, double rho);
/* The constraint (m) and bound (n, n) multipliers of the last solve. */
void sfdopt_sqp_sub_multipliers(const sfdopt_sqp_sub *q, double *lambda, double *mu_lo,
                                double *mu_hi);

/* ---- the KKT conditions with least-squares multipliers (sqp_kkt.c) ------- */

/* The KKT error at a point: max-norm of grad f - J_A' lambda - mu_lo + mu_hi
 * with non-negative least-squares multipliers of the active set A (the
 * equalities, the inequalities with c_i <= act, the bounds within
 * act (1 + |x_j|) of x_j), the complementarity sum |lambda_i c_i| +
 * sum mu_j (slack of bound j), the violation and |grad f|_inf. */
typedef struct sfdopt_sqp_kkt {
  double stationarity, complementarity, violation, grad_norm;
} sfdopt_sqp_kkt;

/* Doubles of workspace sfdopt_sqp_kkt_check needs (size_t: n more). */
#define SFDOPT_SQP_KKT_WORK(n, m) (2 * (n) * (n) + 4 * (n) + 2 * (m))

/* Evaluate the KKT conditions at the evaluated point p (with derivatives):
 * *out, and the multipliers lambda (m), mu_lo, mu_hi (n each). work:
 * SFDOPT_SQP_KKT_WORK(n, m) doubles, iwork: n. */
void sfdopt_sqp_kkt_check(const sfdopt_sqp *s, const sfdopt_sqp_point *p, double act,
                          sfdopt_sqp_kkt *out, double *lambda, double *mu_lo, double *mu_hi,
                          double *work, size_t *iwork);

/* ---- L1 exact-penalty line search (sqp_linesearch.c) ---------------------- */

/* phi(x) = f + sum_i w_i |c_i| (equalities) + sum_i w_i max(0, -c_i) (inequalities). */
double sfdopt_sqp_merit(const sfdopt_sqp *s, const double *w, double f, const double *c);

/* Backtrack from cur along d (directional derivative D < 0 of the merit
 * with weights w) until the Armijo test holds; the accepted point is left
 * evaluated in trial, its step length in *alpha. Returns SFDOPT_OK or a
 * failure status with e->reason and s->errmsg set. */
int sfdopt_sqp_line_search(sfdopt_sqp_eval *e, const sfdopt_sqp_point *cur, const double *d,
                           const double *w, double D, sfdopt_sqp_point *trial, double *alpha);

#endif /* SFDOPT_SQP_INTERNAL_H */

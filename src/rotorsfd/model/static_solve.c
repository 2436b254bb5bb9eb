/* Static equilibrium (docs/model.md, "Rotor": gravity and the cage preload): Newton's method on the nonlinear
 * static problem R(q) = F(q, v = 0, t = 0) = 0 over the free degrees of
 * freedom, the centred stations held at 0. Jacobian: springs and bearings
 * analytic (the Hertz contact has a kink at first contact, where differences
 * would straddle it), other static elements by central differences (the
 * coupling is linear; user elements are opaque). Linear solves by LAPACKE's
 * dgetrf/dgetrs. A ball bearing with clearance leaves the shaft free until it
 * touches, so the first Jacobians are singular: they are regularised by a
 * small diagonal shift (which changes the path, not the solution), and a
 * backtracking line search keeps the residual decreasing. */
#include <float.h>
#include <lapacke.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "system.h"
#include "rotorsfd/status.h"

#define MAX_ITER 200
#define FD_STEP 1e-9 /* m: central-difference step for non-analytic elements */

typedef struct workspace {
  int nd, nf;
  int *free;      /* the free dofs */
  double *q, *qt, *R, *Rt, *Jfull, *J, *dx, *Fp, *Fm, *zero, *qn, *Rn;
  lapack_int *ipiv;
} workspace;

static void ws_free(workspace *w) {
  free(w->free);
  free(w->q);
  free(w->qt);
  free(w->R);
  free(w->Rt);
  free(w->Jfull);
  free(w->J);
  free(w->dx);
  free(w->Fp);
  free(w->Fm);
  free(w->zero);
  free(w->qn);
  free(w->Rn);
  free(w->ipiv);
}

static int ws_alloc(workspace *w, const rsfd_model *m) {
  memset(w, 0, sizeof *w);
  const int nd = 2 * m->nst;
  w->nd = nd;
  for (int i = 0; i < m->nst; ++i)
    if (!m->st[i].centred) w->nf += 2;
  const size_t n = (size_t)(nd > 0 ? nd : 1), nf = (size_t)(w->nf > 0 ? w->nf : 1);
  w->free = malloc(nf * sizeof *w->free);
  w->q = calloc(n, sizeof *w->q);
  w->qt = calloc(n, sizeof *w->qt);
  w->R = malloc(n * sizeof *w->R);
  w->Rt = malloc(n * sizeof *w->Rt);
  w->Jfull = malloc(n * n * sizeof *w->Jfull);
  w->J = malloc(nf * nf * sizeof *w->J);
  w->dx = malloc(nf * sizeof *w->dx);
  w->Fp = malloc(n * sizeof *w->Fp);
  w->Fm = malloc(n * sizeof *w->Fm);
  w->zero = calloc(n, sizeof *w->zero);
  w->qn = malloc(n * sizeof *w->qn);
  w->Rn = malloc(n * sizeof *w->Rn);
  w->ipiv = malloc(nf * sizeof *w->ipiv);
  if (!w->free || !w->q || !w->qt || !w->R || !w->Rt || !w->Jfull || !w->J || !w->dx ||
      !w->Fp || !w->Fm || !w->zero || !w->qn || !w->Rn || !w->ipiv) {
    ws_free(w);
    return RSFD_ENOMEM;
  }
  int k = 0;
  for (int i = 0; i < m->nst; ++i)
    if (!m->st[i].centred) {
      w->free[k++] = 2 * i;
      w->free[k++] = 2 * i + 1;
    }
  return RSFD_OK;
}

/* Euclidean norm of R over the free dofs. */
static double free_norm(const workspace *w, const double *R) {
  double s = 0;
  for (int i = 0; i < w->nf; ++i) s += R[w->free[i]] * R[w->free[i]];
  return sqrt(s);
}

/* Add a 2x2 block k (row major, force on body d0 per displacement of d0
 * relative to d1) to the full Jacobian, column-major nd x nd. */
static void add_pair_block(double *J, int nd, int d0, int d1, const double k[4]) {
  for (int r = 0; r < 2; ++r)
    for (int c = 0; c < 2; ++c) {
      const double v = k[2 * r + c];
      J[(size_t)(d0 + c) * nd + d0 + r] += v;
      if (d1 >= 0) {
        J[(size_t)(d1 + c) * nd + d0 + r] -= v;
        J[(size_t)(d0 + c) * nd + d1 + r] -= v;
        J[(size_t)(d1 + c) * nd + d1 + r] += v;
      }
    }
}

/* append dof a to d[0..*n) unless present (a station listed twice by a user
 * element must not be differenced twice) */
static void add_dof(int *d, int *n, int a) {
  for (int i = 0; i < *n; ++i)
    if (d[i] == a) return;
  d[(*n)++] = a;
}

/* dofs element e acts on, into d[0..*n) */
static void element_dofs(const rsfd_sys_element *e, int *d, int *n) {
  *n = 0;
  if (e->kind == RSFD_ELEMENT_USER) {
    for (int i = 0; i < e->un; ++i)
      if (e->ust[i] >= 0) {
        add_dof(d, n, 2 * e->ust[i]);
        add_dof(d, n, 2 * e->ust[i] + 1);
      }
    return;
  }
  if (e->d0 >= 0) {
    add_dof(d, n, e->d0);
    add_dof(d, n, e->d0 + 1);
  }
  if (e->d1 >= 0) {
    add_dof(d, n, e->d1);
    add_dof(d, n, e->d1 + 1);
  }
}

/* The full Jacobian dR/dq at w->q into w->Jfull. */
static int jacobian(rsfd_system *sys, workspace *w, int *dbuf) {
  const int nd = w->nd;
  double *J = w->Jfull;
  memset(J, 0, (size_t)nd * nd * sizeof *J);
  for (int i = 0; i < sys->nsp; ++i) {
    const double k = sys->spk[i];
    const double blk[4] = {-k, 0, 0, -k};
    add_pair_block(J, nd, sys->spa[i], sys->spb[i], blk);
  }
  for (int i = 0; i < sys->nel; ++i) {
    const rsfd_sys_element *e = &sys->el[i];
    if (e->kind == RSFD_ELEMENT_BEARING) {
      double r[2], f[2], k[4];
      r[0] = w->q[e->d0] - (e->d1 >= 0 ? w->q[e->d1] : 0.0);
      r[1] = w->q[e->d0 + 1] - (e->d1 >= 0 ? w->q[e->d1 + 1] : 0.0);
      int rc = rsfd_bearing_force_jacobian(e->h, r[0], r[1], 0.0, f, k);
      if (rc != RSFD_OK) return rc;
      if (!(isfinite(k[0]) && isfinite(k[1]) && isfinite(k[2]) && isfinite(k[3]))) {
        sys->failed_element = e->index;
        return RSFD_ENONFINITE;
      }
      add_pair_block(J, nd, e->d0, e->d1, k);
      continue;
    }
    int nds;
    element_dofs(e, dbuf, &nds);
    for (int c = 0; c < nds; ++c) {
      const int j = dbuf[c];
      const double q0 = w->q[j];
      memset(w->Fp, 0, (size_t)nd * sizeof *w->Fp);
      memset(w->Fm, 0, (size_t)nd * sizeof *w->Fm);
      w->q[j] = q0 + FD_STEP;
      int rc = rsfd_system_element_force(sys, i, 0.0, w->q, w->zero, w->Fp);
      w->q[j] = q0 - FD_STEP;
      if (rc == RSFD_OK) rc = rsfd_system_element_force(sys, i, 0.0, w->q, w->zero, w->Fm);
      w->q[j] = q0;
      if (rc != RSFD_OK) return rc;
      for (int r = 0; r < nds; ++r) {
        const int ir = dbuf[r];
        /* a force that turns non-finite a differencing step away from an
         * accepted iterate is the element's fault, not a singular problem */
        if (!isfinite(w->Fp[ir]) || !isfinite(w->Fm[ir])) {
          sys->failed_element = e->index;
          return RSFD_ENONFINITE;
        }
        J[(size_t)j * nd + ir] += (w->Fp[ir] - w->Fm[ir]) / (2 * FD_STEP);
      }
    }
  }
  return RSFD_OK;
}

/* x := A^-1 x for the nf x nf column-major A (overwritten by its LU factor);
 * LAPACK's info. dgetrf then dgetrs rather than dgesv: OpenBLAS 0.3.21's
 * dgesv takes its threaded path at any size (20 x 20 rounds otherwise on 4
 * threads than on 1), while its dgetrf stays on one thread below m n =
 * 10,000 and its dgetrs below 64 rows: for fewer than 64 free dofs the bits
 * are a one-thread dgesv's on any OPENBLAS_NUM_THREADS. */
static lapack_int lu_solve(int nf, double *A, lapack_int *ipiv, double *x) {
  lapack_int info = LAPACKE_dgetrf(LAPACK_COL_MAJOR, nf, nf, A, nf, ipiv);
  return info != 0 ? info : LAPACKE_dgetrs(LAPACK_COL_MAJOR, 'N', nf, 1, A, nf, ipiv, x, nf);
}

/* Solve J_ff dx = -R_f, shifting the diagonal by -mu (J is negative
 * semi-definite for a stable structure) when J_ff is singular. *singular is
 * set when the shift was needed; *pivot is the 0-based free index of the first
 * zero pivot then. */
static int newton_step(workspace *w, int *singular, int *pivot) {
  const int nf = w->nf, nd = w->nd;
  double scale = 0;
  for (int a = 0; a < nf; ++a) {
    const double d = fabs(w->Jfull[(size_t)w->free[a] * nd + w->free[a]]);
    if (d > scale) scale = d;
  }
  if (scale == 0) scale = 1.0;
  *singular = 0;
  for (int attempt = 0; attempt < 8; ++attempt) {
    const double mu = attempt == 0 ? 0.0 : scale * pow(10.0, -12.0 + 2.0 * attempt);
    for (int a = 0; a < nf; ++a) {
      for (int b = 0; b < nf; ++b)
        w->J[(size_t)b * nf + a] = w->Jfull[(size_t)w->free[b] * nd + w->free[a]];
      w->J[(size_t)a * nf + a] -= mu;
      w->dx[a] = -w->R[w->free[a]];
    }
    lapack_int info = lu_solve(nf, w->J, w->ipiv, w->dx);
    if (info == 0) {
      int ok = 1;
      for (int a = 0; a < nf; ++a) ok &= isfinite(w->dx[a]);
      if (ok) return RSFD_OK;
    }
    if (attempt == 0) {
      *singular = 1;
      *pivot = info > 0 ? (int)info - 1 : 0;
    }
  }
  return RSFD_ESINGULAR;
}

/* A Levenberg–Marquardt step: (J^T J + lambda diag(J^T J)) dx = -J^T R over
 * the free dofs, a descent direction for |R|^2 whatever J's conditioning
 * (a bearing with one ball touching leaves J nearly singular sideways, and
 * its Newton step is then rounding noise). J_ff is read from w->Jfull, the
 * normal matrix built in w->J. */
static int lm_step(workspace *w, double lambda) {
  const int nf = w->nf, nd = w->nd;
  double *N = w->J;
  for (int a = 0; a < nf; ++a) {
    double g = 0;
    for (int r = 0; r < nf; ++r) g += w->Jfull[(size_t)w->free[a] * nd + w->free[r]] * w->R[w->free[r]];
    w->dx[a] = -g;
    for (int b = 0; b < nf; ++b) {
      double sum = 0;
      for (int r = 0; r < nf; ++r)
        sum += w->Jfull[(size_t)w->free[a] * nd + w->free[r]] *
               w->Jfull[(size_t)w->free[b] * nd + w->free[r]];
      N[(size_t)b * nf + a] = sum;
    }
  }
  double dmax = 0;
  for (int a = 0; a < nf; ++a) dmax = fmax(dmax, N[(size_t)a * nf + a]);
  if (!(dmax > 0)) return RSFD_ESINGULAR;
  for (int a = 0; a < nf; ++a)
    N[(size_t)a * nf + a] += lambda * fmax(N[(size_t)a * nf + a], 1e-12 * dmax);
  lapack_int info = lu_solve(nf, N, w->ipiv, w->dx);
  if (info != 0) return RSFD_ESINGULAR;
  for (int a = 0; a < nf; ++a)
    if (!isfinite(w->dx[a])) return RSFD_ESINGULAR;
  return RSFD_OK;
}

static double max_abs(const double *x, int n) {
  double s = 0;
  for (int i = 0; i < n; ++i)
    if (fabs(x[i]) > s) s = fabs(x[i]);
  return s;
}

static int fail(rsfd_model *m, int rc, const char *why, int dof) {
  const char *nm = dof >= 0 ? m->st[dof / 2].name : "";
  if (dof >= 0)
    rsfd_errmsg_set(m->msg, "rsfd_model_solve_static: %s (first found at station %d%s%s%s)",
                    why, dof / 2, nm[0] ? " \"" : "", nm, nm[0] ? "\"" : "");
  else
    rsfd_errmsg_set(m->msg, "rsfd_model_solve_static: %s", why);
  return rc;
}

/* " \"name\"" of model element i, or "" when it has none. */
static const char *quoted_name(const rsfd_model *m, int i, char buf[RSFD_NAME_MAX + 4]) {
  const char *nm = i >= 0 && i < m->nel ? m->el[i].name : "";
  buf[0] = 0;
  if (nm[0]) snprintf(buf, RSFD_NAME_MAX + 4, " \"%s\"", nm);
  return buf;
}

/* The representative of a's group (union-find, with path halving). */
static int find_root(int *up, int a) {
  while (up[a] != a) a = up[a] = up[up[a]];
  return a;
}

/* A free group of stations: stations tied to one another (by springs and
 * elements between them) but to neither the ground nor a centred station
 * move as one rigid body, and as the forces between them cancel in pairs,
 * such a group has an equilibrium only if its net constant load (gravity,
 * forces) is zero. Found from the model's structure before Newton starts,
 * because the iteration cannot find it promptly: its regularised steps send
 * the group off while the stations on bearings settle, and |R| (the group's
 * weight) then falls by round-off at every step, neither stalling nor
 * converging. The ground ties counted are springs with k > 0 and every
 * element on one station or with the ground as its second body (a user
 * element counts as tying all its stations to ground: it is opaque), so a
 * group is only reported when no force can hold it. Returns RSFD_OK,
 * RSFD_ESINGULAR (message set) or RSFD_ENOMEM. */
static int free_group_check(rsfd_model *m, const rsfd_system *sys, double load) {
  const int nst = m->nst, ground = nst;
  if (nst < 1 || !(load > 0)) return RSFD_OK;
  int *up = malloc((size_t)(nst + 1) * sizeof *up);
  double *net = calloc((size_t)(2 * (nst + 1)), sizeof *net);
  if (!up || !net) {
    free(up);
    free(net);
    return RSFD_ENOMEM;
  }
  for (int i = 0; i <= nst; ++i) up[i] = i;
  for (int i = 0; i < nst; ++i)
    if (m->st[i].centred) up[i] = ground;
  for (int i = 0; i < sys->nsp; ++i) {
    if (!(sys->spk[i] > 0)) continue;
    const int a = find_root(up, sys->spa[i] >= 0 ? sys->spa[i] / 2 : ground);
    const int b = find_root(up, sys->spb[i] >= 0 ? sys->spb[i] / 2 : ground);
    up[a] = b;
  }
  for (int i = 0; i < sys->nel; ++i) {
    const rsfd_sys_element *e = &sys->el[i];
    if (e->kind == RSFD_ELEMENT_USER) {
      for (int k = 0; k < e->un; ++k)
        if (e->ust[k] >= 0) up[find_root(up, e->ust[k])] = find_root(up, ground);
      continue;
    }
    if (e->d0 < 0) continue;
    const int pair = e->d1 >= 0 && (e->kind == RSFD_ELEMENT_BEARING ||
                                    e->kind == RSFD_ELEMENT_SFD ||
                                    e->kind == RSFD_ELEMENT_COUPLING);
    up[find_root(up, e->d0 / 2)] = find_root(up, pair ? e->d1 / 2 : ground);
  }
  for (int i = 0; i < nst; ++i) {
    const int r = find_root(up, i);
    net[2 * r] += sys->f0[2 * i];
    net[2 * r + 1] += sys->f0[2 * i + 1];
  }
  /* far above the round-off of a converged solve (|R| <= 1e-12 load) */
  const double tol = 1e-9 * load;
  const int gr = find_root(up, ground);
  int rc = RSFD_OK;
  for (int i = 0; i < nst && rc == RSFD_OK; ++i) {
    const int r = find_root(up, i);
    if (r == gr || (fabs(net[2 * r]) <= tol && fabs(net[2 * r + 1]) <= tol)) continue;
    int n = 0;
    for (int j = 0; j < nst; ++j) n += find_root(up, j) == r;
    const char *nm = m->st[i].name;
    char more[48] = "";
    if (n > 1) snprintf(more, sizeof more, " and the %d stations tied to it", n - 1);
    rsfd_errmsg_set(m->msg,
                    "rsfd_model_solve_static: singular static problem: a free rigid mode under "
                    "load (station %d%s%s%s%s: no support, a net load of (%g, %g) N)",
                    i, nm[0] ? " \"" : "", nm, nm[0] ? "\"" : "", more, net[2 * r],
                    net[2 * r + 1]);
    rc = RSFD_ESINGULAR;
  }
  free(up);
  free(net);
  return rc;
}

/* The static load at q = 0 is not finite: name the constant forces or the
 * element that make it so. */
static int nonfinite_static(rsfd_model *m, rsfd_system *sys, workspace *w) {
  for (int i = 0; i < w->nd; ++i)
    if (!isfinite(sys->f0[i])) {
      rsfd_errmsg_set(m->msg,
                      "rsfd_model_solve_static: the constant load on station %d (gravity and "
                      "forces) is not finite",
                      i / 2);
      return RSFD_ENONFINITE;
    }
  for (int e = 0; e < sys->nel; ++e) {
    memset(w->Fp, 0, (size_t)w->nd * sizeof *w->Fp);
    if (rsfd_system_element_force(sys, e, 0.0, w->q, w->zero, w->Fp) != RSFD_OK) continue;
    for (int i = 0; i < w->nd; ++i)
      if (!isfinite(w->Fp[i])) {
        char nb[RSFD_NAME_MAX + 4];
        rsfd_errmsg_set(m->msg, "rsfd_model_solve_static: element %d%s gives a non-finite force",
                        sys->el[e].index, quoted_name(m, sys->el[e].index, nb));
        return RSFD_ENONFINITE;
      }
  }
  rsfd_errmsg_set(m->msg, "rsfd_model_solve_static: the static load is not finite");
  return RSFD_ENONFINITE;
}

/* |R| at q + alpha dx (into w->qt, w->Rt); infinity if an element fails
 * there (e.g. a damper pushed out of its clearance) or R is not finite. */
static double trial(rsfd_system *sys, workspace *w, double alpha) {
  memcpy(w->qt, w->q, (size_t)w->nd * sizeof *w->qt);
  for (int a = 0; a < w->nf; ++a) w->qt[w->free[a]] += alpha * w->dx[a];
  if (rsfd_system_forces(sys, 0.0, w->qt, w->zero, w->Rt) != RSFD_OK) return INFINITY;
  const double r = free_norm(w, w->Rt);
  return isfinite(r) ? r : INFINITY;
}

/* A step length along dx that lowers |R| (Armijo), into *alpha and *rnt;
 * 0 if there is none. Halving from the full step, as usual; but a ball
 * bearing with clearance makes |R| flat (no ball touching) for short steps
 * and large (balls pressed far in) for long ones, with the decrease only in
 * a band between — under a light load narrower than a factor of 2, which
 * halving can jump over. So once a step has overshot and a shorter one is
 * flat, the band is bracketed and found by bisection. */
static int line_search(rsfd_system *sys, workspace *w, double rn, double *alpha,
                       double *rnt) {
  const double flat = 1e-12 * rn;
  double a = 1.0, hi = -1.0;
  for (int k = 0; k < 100; ++k) {
    double r = trial(sys, w, a);
    if (r <= (1.0 - 1e-4 * a) * rn && r < rn) {
      *alpha = a, *rnt = r;
      return 1;
    }
    if (r > rn + flat) { /* overshot: shorter */
      hi = a;
      a *= 0.5;
      continue;
    }
    if (hi < 0) { /* flat, with nothing longer that overshot: shorter still */
      a *= 0.5;
      continue;
    }
    /* flat here, overshooting at hi: bisect the bracket */
    double lo = a;
    for (int j = 0; j < 60; ++j) {
      const double mid = 0.5 * (lo + hi);
      r = trial(sys, w, mid);
      if (r <= (1.0 - 1e-4 * mid) * rn && r < rn) {
        *alpha = mid, *rnt = r;
        return 1;
      }
      if (r > rn + flat)
        hi = mid;
      else
        lo = mid;
    }
    return 0;
  }
  return 0;
}

int rsfd_model_solve_static(rsfd_model *m) {
  if (!m) return RSFD_EINVAL;
  rsfd_system sys;
  int rc = rsfd_system_build(&sys, m, RSFD_SYS_STATIC);
  if (rc != RSFD_OK) return rc;
  workspace w;
  int *dbuf = NULL;
  int maxd = 4;
  for (int i = 0; i < sys.nel; ++i)
    if (sys.el[i].kind == RSFD_ELEMENT_USER && 2 * sys.el[i].un > maxd) maxd = 2 * sys.el[i].un;
  if ((rc = ws_alloc(&w, m)) != RSFD_OK || !(dbuf = malloc((size_t)maxd * sizeof *dbuf))) {
    if (rc == RSFD_OK) ws_free(&w);
    free(dbuf);
    rsfd_system_free(&sys);
    return RSFD_ENOMEM;
  }
  /* force scale: the total static load */
  double load = 0;
  for (int i = 0; i < w.nd; ++i) load += fabs(sys.f0[i]);
  const double ftol = 1e-12 * (load > 0 ? load : 1.0);

  rc = rsfd_system_forces(&sys, 0.0, w.q, w.zero, w.R);
  if (rc == RSFD_OK && !isfinite(free_norm(&w, w.R))) rc = nonfinite_static(m, &sys, &w);
  if (rc == RSFD_OK) rc = free_group_check(m, &sys, load);
  int converged = 0, iter = 0, singular = 0, pivot = 0;
  while (rc == RSFD_OK && iter++ < MAX_ITER) {
    double rn = free_norm(&w, w.R);
    if (rn <= ftol) {
      converged = 1;
      break;
    }
    if ((rc = jacobian(&sys, &w, dbuf)) != RSFD_OK) {
      if (rc == RSFD_ENONFINITE) {
        char nb[RSFD_NAME_MAX + 4];
        rsfd_errmsg_set(m->msg,
                        "rsfd_model_solve_static: element %d%s returned a non-finite force "
                        "during the solve (iteration %d)",
                        sys.failed_element, quoted_name(m, sys.failed_element, nb), iter);
      }
      break;
    }
    if ((rc = newton_step(&w, &singular, &pivot)) != RSFD_OK) {
      rc = fail(m, RSFD_ESINGULAR, "singular static problem", w.free[pivot]);
      break;
    }
    double alpha = 0.0, rnt = INFINITY, newton_size = 0;
    for (int a = 0; a < w.nf; ++a) newton_size = fmax(newton_size, fabs(w.dx[a]));
    int accepted = line_search(&sys, &w, rn, &alpha, &rnt);
    if (!accepted || alpha < 1e-3) {
      /* the Newton direction gave little or nothing (an ill-conditioned J:
       * balls at the edge of contact): Levenberg–Marquardt steps, from nearly
       * Gauss–Newton to nearly steepest descent, and the best of them */
      double best = accepted ? rnt : rn;
      if (accepted) {
        memcpy(w.qn, w.qt, (size_t)w.nd * sizeof *w.qn);
        memcpy(w.Rn, w.Rt, (size_t)w.nd * sizeof *w.Rn);
      }
      int from_lm = 0;
      for (double lambda = 1e-10; lambda < 1e10; lambda *= 10) {
        double al, rl;
        if (lm_step(&w, lambda) != RSFD_OK || !line_search(&sys, &w, rn, &al, &rl)) continue;
        if (rl < best) {
          best = rl, rnt = rl, alpha = al, from_lm = 1;
          memcpy(w.qn, w.qt, (size_t)w.nd * sizeof *w.qn);
          memcpy(w.Rn, w.Rt, (size_t)w.nd * sizeof *w.Rn);
          if (al == 1.0) break; /* a full step that helps: good enough */
        }
      }
      if (from_lm || accepted) {
        memcpy(w.qt, w.qn, (size_t)w.nd * sizeof *w.qt);
        memcpy(w.Rt, w.Rn, (size_t)w.nd * sizeof *w.Rt);
        accepted = 1;
        if (from_lm) singular = 1; /* not a Newton step: no convergence test on it */
      }
    }
    if (!accepted) {
      /* no decrease along the Newton direction: converged to round-off if the
       * step was negligible, otherwise stuck */
      if (newton_size <= 1e-13 * max_abs(w.q, w.nd) + 1e-18) {
        converged = 1;
        break;
      }
      rc = singular ? fail(m, RSFD_ESINGULAR,
                           "singular static problem: a free rigid mode under load",
                           w.free[pivot])
                    : fail(m, RSFD_ENOCONVERGE, "Newton iteration stalled", -1);
      break;
    }
    memcpy(w.q, w.qt, (size_t)w.nd * sizeof *w.q);
    memcpy(w.R, w.Rt, (size_t)w.nd * sizeof *w.R);
    double step = 0;
    for (int a = 0; a < w.nf; ++a) step = fmax(step, fabs(alpha * w.dx[a]));
    if (!singular && alpha == 1.0 && step <= 1e-15 * max_abs(w.q, w.nd)) {
      converged = 1;
      break;
    }
  }
  if (rc == RSFD_OK && !converged)
    rc = fail(m, RSFD_ENOCONVERGE, "Newton iteration did not converge", -1);
  else if (rc != RSFD_OK && rc != RSFD_ESINGULAR && rc != RSFD_ENOCONVERGE &&
           rc != RSFD_ENONFINITE)
    rsfd_errmsg_set(m->msg, "rsfd_model_solve_static: element %d failed: %s",
                    sys.failed_element, rsfd_strerror(rc));
  if (rc == RSFD_OK) {
    if (w.nd > 0) memcpy(m->qstatic, w.q, (size_t)w.nd * sizeof *w.q);
    for (int i = 0; i < m->nst; ++i) {
      rsfd_station *s = &m->st[i];
      s->preload[0] = s->centred ? -w.R[2 * i] : 0.0;
      s->preload[1] = s->centred ? -w.R[2 * i + 1] : 0.0;
    }
  }
  free(dbuf);
  ws_free(&w);
  rsfd_system_free(&sys);
  return rc;
}

int rsfd_model_get_static(const rsfd_model *m, double *q, int n) {
  if (!m || !q || n != 2 * m->nst) return RSFD_EINVAL;
  if (n > 0) memcpy(q, m->qstatic, (size_t)n * sizeof *q);
  return RSFD_OK;
}

int rsfd_model_get_preload(const rsfd_model *m, int station, double f[2]) {
  if (!m || !f || station < 0 || station >= m->nst) return RSFD_EINVAL;
  f[0] = m->st[station].preload[0];
  f[1] = m->st[station].preload[1];
  return RSFD_OK;
}

int rsfd_model_get_static_element_force(const rsfd_model *m, int index, double f[2]) {
  if (!m || !f || index < 0 || index >= m->nel) return RSFD_EINVAL;
  /* evaluate the element alone, enabled, at the stored solution */
  rsfd_model tmp = *m; /* shallow: only read through the one-element system */
  rsfd_element e = m->el[index];
  e.enabled = 1;
  tmp.el = &e;
  tmp.nel = 1;
  rsfd_system sys;
  int rc = rsfd_system_build(&sys, &tmp, RSFD_SYS_DYNAMIC);
  if (rc != RSFD_OK) return rc;
  double *F = calloc((size_t)(sys.ndof > 0 ? sys.ndof : 1), sizeof *F);
  double *z = calloc((size_t)(sys.ndof > 0 ? sys.ndof : 1), sizeof *z);
  if (!F || !z) rc = RSFD_ENOMEM;
  if (rc == RSFD_OK) rc = rsfd_system_element_force(&sys, 0, 0.0, m->qstatic, z, F);
  if (rc == RSFD_OK) {
    const int d0 = 2 * e.st[0];
    const double fx = d0 >= 0 ? F[d0] : 0.0, fy = d0 >= 0 ? F[d0 + 1] : 0.0;
    /* an element outside the static problem (e.g. a coupling at extreme
     * parameters) can overflow here: say so rather than return it */
    if (isfinite(fx) && isfinite(fy)) {
      f[0] = fx;
      f[1] = fy;
    } else {
      rc = RSFD_ENONFINITE;
    }
  }
  free(F);
  free(z);
  rsfd_system_free(&sys);
  return rc;
}

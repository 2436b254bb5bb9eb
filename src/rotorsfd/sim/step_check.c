/* Whether a failed RK4 run failed because of its step (step_check.h,
 * docs/simulation.md "When a fixed-step run fails").
 *
 * The stability check linearises the dynamic system at the start state by
 * central differences of rsfd_system_forces (jacobian_fd.h, shared with
 * rsfd_sim_jacobian): RSFD_FD_DQ = 1e-9 m on every displacement, RSFD_FD_DV =
 * 1e-6 m/s on every velocity. The model's displacements
 * are of the order of its clearances (1e-6 .. 1e-4 m) and its velocities of
 * w times those (1e-3 .. 1e-1 m/s at w ~ 1e3 rad/s), so both steps are 1e-3
 * or less of what they perturb (the forces are linear to that accuracy, and
 * a kink such as the first ball contact is averaged across, which is what an
 * estimate wants), and large enough that rounding stays far below the
 * coefficients: eps |F| / DQ ~ 2e-16 * 1e3 N / 1e-9 m = 2e-4 N/m against
 * stiffnesses of 1e5 N/m and more, eps |F| / DV ~ 2e-7 N s/m against damping
 * of 1 N s/m and more. The eigenvalues of A = [[0, I], [M^-1 dF/dq,
 * M^-1 dF/dv]] come from LAPACK's dgeev (through LAPACKE_dgeev_work, column
 * major, with its own workspace: no allocation inside LAPACKE, so nothing
 * there can print). */
#include "step_check.h"

#include <complex.h>
#include <lapacke.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "integrator.h"
#include "jacobian_fd.h"
#include "core/mathconst.h"
#include "rotorsfd/status.h"

/* A mode with Re lambda <= TOL_RE |lambda| is physically stable: an undamped
 * mode has Re lambda = 0, which the differences and dgeev reproduce to
 * rounding (1e-10 |lambda| or less, from the figures above); a mode growing
 * faster than that is the model's own instability, not the step's. */
#define TOL_RE 1e-6
/* |R(h lambda)| beyond 1 + TOL_R is outside RK4's stability region. Near
 * |R| = 1 two errors move it: the eigenvalues' rounding (relative 1e-8 or
 * less) by |z R'(z)| times that, under 1e-7 at the region's edge (|z| < 3,
 * |R'| < 4 there); and a mode counted as stable with Re lambda up to
 * TOL_RE |lambda| by up to |R'| h Re lambda < 4 * 3 * TOL_RE ~ 1.2e-5. Both
 * are well below TOL_R, which moves the least step count by a fraction
 * of 1e-4 / (d|R| / d(h |lambda|) ~ 2.5) / 2.8, i.e. 1.4e-5. */
#define TOL_R 1e-4
/* A mode outside the region is blamed only if it can have grown by GROWTH
 * in the steps the run made up to its failure: a mode amplified by 1.0002
 * per step (1.2 over 1000 steps) did not end a run of 1000 steps. */
#define GROWTH 10.0
/* The suggestion: MARGIN times the least steps per revolution that bring
 * every mode inside the region, rounded up to a round number. The margin
 * covers modes that stiffen during the run beyond the start state's
 * linearisation (Hertz contacts under load, dampers away from their centre). */
#define MARGIN 1.25
#define SPR_MAX 65536 /* RSFD_SIM_STEPS_PER_REV's upper bound */
/* The largest A, 2 x dofs (128 stations): 2 MB, and a dgeev of about
 * 10 n^3 = 1.3e9 flops. Larger models leave the failure to the rerun. */
#define MAX_ORDER 512

/* |R(z)|, R(z) = 1 + z + z^2/2 + z^3/6 + z^4/24, RK4's amplification. */
static double amplification(double complex z) {
  return cabs(1.0 + z * (1.0 + z * (0.5 + z * (1.0 / 6.0 + z * (1.0 / 24.0)))));
}

typedef struct modes {
  int n;
  double *re, *im; /* the physically stable eigenvalues */
  double omega;    /* shaft speed */
} modes;

/* The largest |R(h lambda)| over the modes at spr steps per revolution
 * (index of its mode in *which). */
static double worst(const modes *md, long long spr, int *which) {
  const double h = RSFD_TWO_PI / (md->omega * (double)spr);
  double a = 0;
  int w = -1;
  for (int i = 0; i < md->n; ++i) {
    const double r = amplification(h * (md->re[i] + I * md->im[i]));
    if (r > a) a = r, w = i;
  }
  if (which) *which = w;
  return a;
}

static int inside(const modes *md, long long spr) { return worst(md, spr, NULL) <= 1.0 + TOL_R; }

/* The least round number of steps per revolution >= n: 4, 5, 6, 8, then
 * {10, 12, 15, 20, 25, 30, 40, 50, 60, 80} x 10^k; SPR_MAX at most. */
static long long round_up(double n) {
  static const int SMALL[] = {4, 5, 6, 8};
  static const int MANT[] = {10, 12, 15, 20, 25, 30, 40, 50, 60, 80};
  for (int i = 0; i < 4; ++i)
    if (SMALL[i] >= n) return SMALL[i];
  for (long long p = 1; p <= SPR_MAX; p *= 10)
    for (int i = 0; i < 10; ++i)
      if (MANT[i] * p >= n) return MANT[i] * p > SPR_MAX ? SPR_MAX : MANT[i] * p;
  return SPR_MAX;
}

/* The physically stable eigenvalues of the system linearised at the start
 * state into *md (arrays allocated); RSFD_OK, or an error: no estimate. */
static int linearise(const rsfd_step_run *r, modes *md) {
  rsfd_system *sys = r->sys;
  const int nd = sys->ndof, n = 2 * nd;
  if (n > MAX_ORDER) return RSFD_ERANGE;
  const size_t N = (size_t)n;
  double *A = malloc(N * N * sizeof *A), *y = malloc(N * sizeof *y);
  double *Fp = malloc((size_t)nd * sizeof *Fp), *Fm = malloc((size_t)nd * sizeof *Fm);
  double *wr = malloc(N * sizeof *wr), *wi = malloc(N * sizeof *wi), *work = NULL;
  int rc = A && y && Fp && Fm && wr && wi ? RSFD_OK : RSFD_ENOMEM;
  if (rc == RSFD_OK) {
    memcpy(y, r->y0, N * sizeof *y);
    rc = rsfd_fd_jacobian(sys, 0.0, y, Fp, Fm, A, 1, N); /* column major, for dgeev */
  }
  double dummy = 0, q = 0;
  lapack_int info = 0;
  if (rc == RSFD_OK) {
    info = LAPACKE_dgeev_work(LAPACK_COL_MAJOR, 'N', 'N', n, A, n, wr, wi, &dummy, 1, &dummy, 1,
                              &q, -1);
    const size_t lw = info == 0 && q >= 3.0 * n ? (size_t)q : 4 * N;
    if (info != 0 || !(work = malloc(lw * sizeof *work))) rc = RSFD_ENOMEM;
    if (rc == RSFD_OK)
      info = LAPACKE_dgeev_work(LAPACK_COL_MAJOR, 'N', 'N', n, A, n, wr, wi, &dummy, 1, &dummy,
                                1, work, (lapack_int)lw);
    if (info != 0) rc = RSFD_ENOCONVERGE;
  }
  if (rc == RSFD_OK) {
    md->n = 0;
    for (int i = 0; i < n; ++i) {
      const double mag = hypot(wr[i], wi[i]);
      if (mag > 0 && isfinite(mag) && wr[i] <= TOL_RE * mag) {
        wr[md->n] = wr[i];
        wi[md->n] = wi[i];
        md->n++;
      }
    }
    md->re = wr;
    md->im = wi;
    md->omega = sys->omega;
    wr = wi = NULL;
  }
  free(A);
  free(y);
  free(Fp);
  free(Fm);
  free(wr);
  free(wi);
  free(work);
  return rc;
}

/* The stability check: 1 with the verdict filled in if it blames the step. */
static int stability(const rsfd_step_run *r, rsfd_step_verdict *v) {
  modes md = {0, NULL, NULL, 0};
  if (linearise(r, &md) != RSFD_OK) return 0;
  int found = 0;
  const double a = worst(&md, r->spr, NULL);
  if (a > 1.0 + TOL_R && (double)(r->kfail + 1) * log(a) >= log(GROWTH)) {
    /* doubling to a step count inside the region, then bisection between the
     * last one outside (lo) and it (hi) */
    long long lo = r->spr, hi = r->spr;
    int ok = 0;
    while (!ok && hi < SPR_MAX) {
      lo = hi;
      hi = 2 * hi > SPR_MAX ? SPR_MAX : 2 * hi;
      ok = inside(&md, hi);
    }
    if (ok) {
      while (hi - lo > 1) {
        const long long mid = lo + (hi - lo) / 2;
        if (inside(&md, mid))
          hi = mid;
        else
          lo = mid;
      }
      int which;
      worst(&md, lo, &which); /* the mode that bounds the least count */
      long long n = round_up(ceil(MARGIN * (double)hi));
      if (n < hi) n = hi;
      v->steps_per_rev = (int)n;
      v->check = RSFD_STEP_CHECK_STABILITY;
      v->mode = hypot(md.re[which], md.im[which]);
      found = 1;
    }
  }
  free(md.re);
  free(md.im);
  return found;
}

/* The rerun check: 1 with the verdict filled in if the half-step run passes
 * the failure. */
static int rerun(const rsfd_step_run *r, rsfd_step_verdict *v) {
  rsfd_system *sys = r->sys;
  const int nd = sys->ndof, n = 2 * nd;
  const long long spr2 = 2 * r->spr;
  if (spr2 > SPR_MAX || !r->yc) return 0;
  long long j1 = 2 * (r->kfail + 1 + r->spr);
  if (j1 > 2 * r->ktotal) j1 = 2 * r->ktotal;
  const double dt2 = RSFD_TWO_PI / (sys->omega * (double)spr2);
  rsfd_rk4 rk = {0};
  double *y = malloc((size_t)n * sizeof *y);
  int rc = y ? rsfd_rk4_alloc(&rk, n) : RSFD_ENOMEM;
  if (rc == RSFD_OK) memcpy(y, r->yc, (size_t)n * sizeof *y);
  for (long long j = 2 * r->kc; rc == RSFD_OK && j < j1; ++j) {
    double tf;
    rc = rsfd_rk4_step(&rk, sys, (double)j * dt2, (double)(j + 1) * dt2, y, &tf);
    if (rc == RSFD_OK && !rsfd_state_within(y, nd, r->maxdisp)) rc = RSFD_EDIVERGED;
  }
  rsfd_rk4_free(&rk);
  free(y);
  if (rc != RSFD_OK) return 0;
  v->steps_per_rev = (int)spr2;
  v->check = RSFD_STEP_CHECK_RERUN;
  v->tpass = (double)j1 * dt2;
  return 1;
}

void rsfd_step_check(const rsfd_step_run *run, rsfd_step_verdict *verdict) {
  rsfd_system *sys = run->sys;
  const long long nrhs = sys->nrhs;
  const int failed = sys->failed_element;
  memset(verdict, 0, sizeof *verdict);
  if (!stability(run, verdict)) rerun(run, verdict);
  sys->nrhs = nrhs;
  sys->failed_element = failed;
}

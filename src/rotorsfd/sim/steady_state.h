/* Internal: the steady state detected from the once-per-revolution samples
 * of the state (the Poincaré section), for RSFD_SIM_TRANSIENT_AUTO
 * (docs/simulation.md, "Steady state detected").
 *
 * Each revolution adds the state y = (q, v). Once three windows of w
 * revolutions are held (C, A, B, the last w), the statistics of each degree
 * of freedom over a window, its mean and its RMS spread about the mean, are
 * compared between consecutive windows: the drift d1 from A to B and d0 from
 * C to A, each the largest change of any statistic over its kind's scale in
 * the later window (displacements: the largest |mean| + spread of a
 * displacement; velocities likewise). A period-1 motion's samples converge to a point
 * (spread to 0), a period-n one's and a quasi-periodic one's to a fixed
 * cloud or closed curve (their statistics to constants, up to the scatter of
 * w samples of an incommensurate motion), so the drift goes to 0 or to that
 * scatter. A transient decays geometrically, d1 / d0 = rho per window, and
 * the statistics of B are still d1 rho / (1 - rho) from their limit: the
 * motion counts as settled when d1 <= tol and, where rho < 1, also
 * d1 / (1 - rho) <= tol, so that a slowly decaying transient (rho near 1)
 * is not taken for a steady state. */
#ifndef RSFD_SIM_STEADY_STATE_H
#define RSFD_SIM_STEADY_STATE_H

#include <stddef.h>

typedef struct rsfd_steady {
  size_t n;      /* state size: nd displacements, then nd velocities */
  size_t nd;
  size_t w;      /* revolutions per window */
  double tol;
  double *ring;  /* 3 w samples of n values, sample i at slot i % (3 w) */
  double *stat;  /* 3 x 2 n: the windows' means and spreads (scratch) */
  long long count;
  double d0, d1; /* the last check's drifts (NaN before the first) */
} rsfd_steady;

/* For nd displacements (and as many velocities), windows of w >= 1
 * revolutions, tolerance tol > 0. RSFD_OK or RSFD_ENOMEM. */
int rsfd_steady_init(rsfd_steady *st, size_t nd, size_t w, double tol);
void rsfd_steady_free(rsfd_steady *st);
/* Adds the sample y (2 nd values); 1 when the motion has settled by the
 * criterion above, else 0. */
int rsfd_steady_add(rsfd_steady *st, const double *y);

#endif /* RSFD_SIM_STEADY_STATE_H */

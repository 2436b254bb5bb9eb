/* Multi-objective test problems with known Pareto fronts, shared by the
 * NSGA-II tests and benchmark: ZDT1-4, 6 (Zitzler, Deb & Thiele,
 * "Comparison of multiobjective evolutionary algorithms: empirical results",
 * Evol. Comput. 8(2), 2000), DTLZ2 (Deb, Thiele, Laumanns & Zitzler,
 * "Scalable test problems for evolutionary multiobjective optimization",
 * 2005), and the constrained TNK (Tanaka et al. 1995) and CTP1 (Deb, Pratap
 * & Meyarivan, "Constrained test problems for multi-objective evolutionary
 * optimization", EMO 2001), in the forms of Deb's NSGA-II code and pagmo.
 *
 * Each problem's exact front hypervolume is for the reference point 1.1 in
 * every objective, derived in closed form (ZDT3 needs the ends of its five
 * front pieces, found as roots to machine precision). Constraints are
 * g_j(x) <= 0. */
#ifndef MOO_PROBLEMS_H
#define MOO_PROBLEMS_H

#include <math.h>
#include <stddef.h>

#define MOO_PI 3.14159265358979323846

typedef struct moo_problem {
  const char *name;
  size_t n_vars, n_objs, n_cons;
  /* an sfdopt_nsga2_objective_fn; userdata is the moo_problem */
  int (*eval)(void *userdata, const double *x, double *f, double *g);
  double lo0, hi0, lo, hi; /* bounds of x_0, and of the other variables */
  double (*front_hv)(void);
  /* k >= 2 points of the front into out (k x n_objs); returns how many */
  size_t (*front)(size_t k, double *out);
} moo_problem;

/* ---- ZDT: f1 = x0 (or ZDT6's), f2 = g h(f1, g), front at g = 1 ---- */

static inline double moo_zdt_sum(const double *x, size_t n) {
  double s = 0;
  for (size_t i = 1; i < n; ++i) s += x[i];
  return s;
}

static inline int moo_zdt1(void *ud, const double *x, double *f, double *g) {
  size_t n = ((const moo_problem *)ud)->n_vars;
  double gg = 1 + 9 * moo_zdt_sum(x, n) / (double)(n - 1);
  (void)g;
  f[0] = x[0];
  f[1] = gg * (1 - sqrt(x[0] / gg));
  return 0;
}

static inline int moo_zdt2(void *ud, const double *x, double *f, double *g) {
  size_t n = ((const moo_problem *)ud)->n_vars;
  double gg = 1 + 9 * moo_zdt_sum(x, n) / (double)(n - 1);
  (void)g;
  f[0] = x[0];
  f[1] = gg * (1 - (x[0] / gg) * (x[0] / gg));
  return 0;
}

static inline int moo_zdt3(void *ud, const double *x, double *f, double *g) {
  size_t n = ((const moo_problem *)ud)->n_vars;
  double gg = 1 + 9 * moo_zdt_sum(x, n) / (double)(n - 1);
  (void)g;
  f[0] = x[0];
  f[1] = gg * (1 - sqrt(x[0] / gg) - x[0] / gg * sin(10 * MOO_PI * x[0]));
  return 0;
}

static inline int moo_zdt4(void *ud, const double *x, double *f, double *g) {
  size_t n = ((const moo_problem *)ud)->n_vars;
  double gg = 1 + 10 * (double)(n - 1);
  for (size_t i = 1; i < n; ++i) gg += x[i] * x[i] - 10 * cos(4 * MOO_PI * x[i]);
  (void)g;
  f[0] = x[0];
  f[1] = gg * (1 - sqrt(x[0] / gg));
  return 0;
}

static inline int moo_zdt6(void *ud, const double *x, double *f, double *g) {
  size_t n = ((const moo_problem *)ud)->n_vars;
  double gg = 1 + 9 * pow(moo_zdt_sum(x, n) / (double)(n - 1), 0.25);
  double s = sin(6 * MOO_PI * x[0]);
  (void)g;
  f[0] = 1 - exp(-4 * x[0]) * s * s * s * s * s * s;
  f[1] = gg * (1 - (f[0] / gg) * (f[0] / gg));
  return 0;
}

/* ZDT1, ZDT4: f2 = 1 - sqrt(f1) on [0, 1]; HV = 1.1^2 - int_0^1 f2 df1. */
static inline double moo_zdt1_hv(void) { return 1.21 - 1.0 / 3.0; }
/* ZDT2: f2 = 1 - f1^2. */
static inline double moo_zdt2_hv(void) { return 1.21 - 2.0 / 3.0; }

/* ZDT6: the smallest f1 = 1 - exp(-4x) sin^6(6 pi x) is at
 * d/dx [exp(-4x) sin^6(6 pi x)] = 0, i.e. tan(6 pi x) = 9 pi. */
static inline double moo_zdt6_f1min(void) {
  double x = atan(9 * MOO_PI) / (6 * MOO_PI), s = sin(6 * MOO_PI * x);
  return 1 - exp(-4 * x) * s * s * s * s * s * s;
}
/* f2 = 1 - f1^2 on [a, 1]: HV = 1.1 (1.1 - a) - int_a^1 (1 - t^2) dt. */
static inline double moo_zdt6_hv(void) {
  double a = moo_zdt6_f1min();
  return 1.1 * (1.1 - a) - ((1 - a) - (1 - a * a * a) / 3);
}

/* ZDT3: the curve h(t) = 1 - sqrt(t) - t sin(10 pi t), t in [0, 1]; the
 * front is where h equals its running minimum: pieces [s_k, e_k] from where
 * h falls back to the last piece's end value to h's next local minimum. */
static inline double moo_zdt3_h(double t) { return 1 - sqrt(t) - t * sin(10 * MOO_PI * t); }
static inline double moo_zdt3_dh(double t) {
  double k = 10 * MOO_PI;
  return -0.5 / sqrt(t) - sin(k * t) - k * t * cos(k * t);
}
/* int h = t - (2/3) t^(3/2) + t cos(kt)/k - sin(kt)/k^2 */
static inline double moo_zdt3_H(double t) {
  double k = 10 * MOO_PI;
  return t - 2.0 / 3.0 * t * sqrt(t) + t * cos(k * t) / k - sin(k * t) / (k * k);
}
/* Root of fn(t) - c on [a, b] (sign change), by bisection to the last bit. */
static inline double moo_bisect(double (*fn)(double), double c, double a, double b) {
  double fa = fn(a) - c;
  for (int i = 0; i < 200 && a < b; ++i) {
    double m = 0.5 * (a + b);
    if (m <= a || m >= b) break;
    double fm = fn(m) - c;
    if ((fm < 0) == (fa < 0)) {
      a = m;
      fa = fm;
    } else {
      b = m;
    }
  }
  return 0.5 * (a + b);
}
/* The pieces' ends into s[], e[] (at most 8); returns how many. */
static inline int moo_zdt3_pieces(double s[8], double e[8]) {
  const int grid = 20000;
  int k = 0;
  double level = INFINITY; /* the running minimum at the last piece's end */
  for (int i = 1; i < grid && k < 8; ++i) {
    double a = (double)i / grid, b = (double)(i + 1) / grid;
    if (moo_zdt3_dh(a) < 0 && moo_zdt3_dh(b) >= 0) { /* a local minimum of h */
      double m = moo_bisect(moo_zdt3_dh, 0, a, b);
      if (moo_zdt3_h(m) >= level) continue;
      /* the piece starts where h last came down through the level */
      double st = 0;
      if (k > 0) {
        int j = i;
        while (moo_zdt3_h((double)j / grid) < level) --j;
        st = moo_bisect(moo_zdt3_h, level, (double)j / grid, (double)(j + 1) / grid);
      }
      s[k] = st;
      e[k] = m;
      level = moo_zdt3_h(m);
      ++k;
    }
  }
  return k;
}
/* HV = 1.1^2 - int_0^1.1 R, R the running minimum: h on the pieces,
 * constant between them and after the last. */
static inline double moo_zdt3_hv(void) {
  double s[8], e[8], area = 0;
  int k = moo_zdt3_pieces(s, e);
  for (int i = 0; i < k; ++i) {
    area += moo_zdt3_H(e[i]) - moo_zdt3_H(s[i]);
    double next = i + 1 < k ? s[i + 1] : 1.1;
    area += (next - e[i]) * moo_zdt3_h(e[i]);
  }
  return 1.21 - area;
}

static inline size_t moo_zdt_front(size_t k, double *out, double (*f2)(double), double a, double b) {
  for (size_t i = 0; i < k; ++i) {
    double t = a + (b - a) * (double)i / (double)(k - 1);
    out[2 * i] = t;
    out[2 * i + 1] = f2(t);
  }
  return k;
}
static inline double moo_sqrt_front(double t) { return 1 - sqrt(t); }
static inline double moo_square_front(double t) { return 1 - t * t; }
static inline size_t moo_zdt1_front(size_t k, double *out) {
  return moo_zdt_front(k, out, moo_sqrt_front, 0, 1);
}
static inline size_t moo_zdt2_front(size_t k, double *out) {
  return moo_zdt_front(k, out, moo_square_front, 0, 1);
}
static inline size_t moo_zdt6_front(size_t k, double *out) {
  return moo_zdt_front(k, out, moo_square_front, moo_zdt6_f1min(), 1);
}
/* k points spread over the five pieces in proportion to their length. */
static inline size_t moo_zdt3_front(size_t k, double *out) {
  double s[8], e[8], total = 0;
  int np = moo_zdt3_pieces(s, e);
  for (int i = 0; i < np; ++i) total += e[i] - s[i];
  size_t c = 0;
  for (int i = 0; i < np; ++i) {
    size_t ki = (size_t)((double)k * (e[i] - s[i]) / total);
    if (ki < 2) ki = 2;
    for (size_t j = 0; j < ki && c < k; ++j, ++c) {
      double t = s[i] + (e[i] - s[i]) * (double)j / (double)(ki - 1);
      out[2 * c] = t;
      out[2 * c + 1] = moo_zdt3_h(t);
    }
  }
  return c;
}

/* ---- DTLZ2, 3 objectives: front the unit sphere's positive octant ---- */

static inline int moo_dtlz2(void *ud, const double *x, double *f, double *g) {
  size_t n = ((const moo_problem *)ud)->n_vars;
  double gg = 0;
  (void)g;
  for (size_t i = 2; i < n; ++i) gg += (x[i] - 0.5) * (x[i] - 0.5);
  double a = x[0] * MOO_PI / 2, b = x[1] * MOO_PI / 2;
  f[0] = (1 + gg) * cos(a) * cos(b);
  f[1] = (1 + gg) * cos(a) * sin(b);
  f[2] = (1 + gg) * sin(a);
  return 0;
}
/* A point of the box [0, 1.1]^3 is dominated by the front iff |f| >= 1. */
static inline double moo_dtlz2_hv(void) { return 1.331 - MOO_PI / 6; }
static inline size_t moo_dtlz2_front(size_t k, double *out) {
  size_t side = (size_t)sqrt((double)k), c = 0;
  for (size_t i = 0; i < side; ++i)
    for (size_t j = 0; j < side; ++j, ++c) {
      double a = MOO_PI / 2 * (double)i / (double)(side - 1);
      double b = MOO_PI / 2 * (double)j / (double)(side - 1);
      out[3 * c] = cos(a) * cos(b);
      out[3 * c + 1] = cos(a) * sin(b);
      out[3 * c + 2] = sin(a);
    }
  return c;
}

/* ---- TNK: x in [0, pi]^2, f = x, outside a wavy circle, inside another ---- */

static inline int moo_tnk(void *ud, const double *x, double *f, double *g) {
  (void)ud;
  f[0] = x[0];
  f[1] = x[1];
  g[0] = -x[0] * x[0] - x[1] * x[1] + 1 + 0.1 * cos(16 * atan2(x[0], x[1]));
  g[1] = (x[0] - 0.5) * (x[0] - 0.5) + (x[1] - 0.5) * (x[1] - 0.5) - 0.5;
  return 0;
}
/* The front lies on g0 = 0, which in polar form x = r (cos t, sin t) is
 * r^2 = 1 + 0.1 cos(16 t) (atan(x0/x1) = pi/2 - t); it is the part of that
 * curve inside g1 <= 0 that no other part dominates. */
static inline size_t moo_tnk_front(size_t k, double *out) {
  enum { FINE = 4000 };
  double cand[2 * FINE], nd[2 * FINE];
  size_t c = 0, kept = 0;
  for (size_t i = 0; i < FINE; ++i) {
    double t = MOO_PI / 2 * (double)i / (FINE - 1), r = sqrt(1 + 0.1 * cos(16 * t));
    double x0 = r * cos(t), x1 = r * sin(t);
    if ((x0 - 0.5) * (x0 - 0.5) + (x1 - 0.5) * (x1 - 0.5) - 0.5 > 0) continue;
    cand[2 * c] = x0;
    cand[2 * c + 1] = x1;
    ++c;
  }
  for (size_t i = 0; i < c; ++i) {
    size_t j = 0;
    while (j < c && !(cand[2 * j] <= cand[2 * i] && cand[2 * j + 1] <= cand[2 * i + 1] &&
                      (cand[2 * j] < cand[2 * i] || cand[2 * j + 1] < cand[2 * i + 1])))
      ++j;
    if (j == c) {
      nd[2 * kept] = cand[2 * i];
      nd[2 * kept + 1] = cand[2 * i + 1];
      ++kept;
    }
  }
  /* k of them, evenly by index along the curve */
  size_t m = kept < k ? kept : k;
  for (size_t i = 0; i < m; ++i) {
    size_t j = m > 1 ? i * (kept - 1) / (m - 1) : 0;
    out[2 * i] = nd[2 * j];
    out[2 * i + 1] = nd[2 * j + 1];
  }
  return m;
}

/* ---- CTP1: f1 = x0, f2 = (1 + x1) exp(-f1 / (1 + x1)), x in [0, 1]^2,
 * f2 >= a_j exp(-b_j f1) with a = (0.858, 0.728), b = (0.541, 0.295) ---- */

static inline int moo_ctp1(void *ud, const double *x, double *f, double *g) {
  (void)ud;
  double gg = 1 + x[1];
  f[0] = x[0];
  f[1] = gg * exp(-f[0] / gg);
  g[0] = 0.858 * exp(-0.541 * f[0]) - f[1];
  g[1] = 0.728 * exp(-0.295 * f[0]) - f[1];
  return 0;
}
/* g exp(-f1/g) grows with g, so the least feasible f2 at f1 is the largest
 * of exp(-f1) (g = 1) and the two constraint curves; all three fall with
 * f1, so every such point is Pareto-optimal. */
static inline double moo_ctp1_f2(double f1) {
  return fmax(exp(-f1), fmax(0.858 * exp(-0.541 * f1), 0.728 * exp(-0.295 * f1)));
}
static inline size_t moo_ctp1_front(size_t k, double *out) {
  return moo_zdt_front(k, out, moo_ctp1_f2, 0, 1);
}

/* The benchmark's six problems (issue 5), then the constrained two. */
static const moo_problem moo_problems[] = {
    {"ZDT1", 30, 2, 0, moo_zdt1, 0, 1, 0, 1, moo_zdt1_hv, moo_zdt1_front},
    {"ZDT2", 30, 2, 0, moo_zdt2, 0, 1, 0, 1, moo_zdt2_hv, moo_zdt2_front},
    {"ZDT3", 30, 2, 0, moo_zdt3, 0, 1, 0, 1, moo_zdt3_hv, moo_zdt3_front},
    {"ZDT4", 10, 2, 0, moo_zdt4, 0, 1, -5, 5, moo_zdt1_hv, moo_zdt1_front},
    {"ZDT6", 10, 2, 0, moo_zdt6, 0, 1, 0, 1, moo_zdt6_hv, moo_zdt6_front},
    {"DTLZ2", 12, 3, 0, moo_dtlz2, 0, 1, 0, 1, moo_dtlz2_hv, moo_dtlz2_front},
    {"TNK", 2, 2, 2, moo_tnk, 0, MOO_PI, 0, MOO_PI, NULL, moo_tnk_front},
    {"CTP1", 2, 2, 2, moo_ctp1, 0, 1, 0, 1, NULL, moo_ctp1_front},
};
#define MOO_N_BENCH 6

/* lo/hi of problem p (n_vars entries each). */
static inline void moo_bounds(const moo_problem *p, double *lo, double *hi) {
  for (size_t i = 0; i < p->n_vars; ++i) {
    lo[i] = i ? p->lo : p->lo0;
    hi[i] = i ? p->hi : p->hi0;
  }
}

#endif /* MOO_PROBLEMS_H */

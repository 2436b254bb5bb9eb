/* Hock–Schittkowski test problems for nonlinear programming, with their
 * standard starting points, optimal values f*, optimal points x*, analytic
 * gradients and Jacobians.
 *
 * Source: W. Hock, K. Schittkowski (1981), "Test Examples for Nonlinear
 * Programming Codes", Lecture Notes in Economics and Mathematical Systems
 * 187, Springer; numbers as in the book. Where the book's f* has fewer
 * digits than the 1e-6 check needs, or is known to be misprinted, the value
 * is the closed form or f(x*) (noted at the problem).
 *
 * Conventions as libsfdopt's SQP (rotorsfd/sfdopt_sqp.h): equalities
 * c(x) = 0 first, then inequalities c(x) >= 0; Jacobians row-major m x n;
 * lo/hi NULL when unbounded on that side. Shared by
 * tests/unit/test_sfdopt_sqp_hs.c, examples/sfdopt_bench_sqp.c and (through
 * examples/peers/sqp_hs_shim.c) the scipy/NLopt peers. */
#ifndef SFDOPT_EXAMPLES_HS_PROBLEMS_H
#define SFDOPT_EXAMPLES_HS_PROBLEMS_H

#include <math.h>
#include <stddef.h>
#include <string.h>

#define HS_NMAX 10
#define HS_INF HUGE_VAL
#define HS_SQRT2 1.41421356237309504880
#define HS_PI 3.14159265358979323846

typedef struct hs_problem {
  const char *name;
  int n, n_eq, n_ineq;
  int (*obj)(void *ud, const double *x, double *f, double *g);
  int (*con)(void *ud, const double *x, double *c, double *J); /* NULL when m = 0 */
  double x0[HS_NMAX];
  const double *lo, *hi; /* n values or NULL */
  double fstar;
  double xstar[HS_NMAX];
} hs_problem;

/* ---- shared pieces ------------------------------------------------------- */

static int hs_rosenbrock(void *ud, const double *x, double *f, double *g) {
  (void)ud;
  const double a = x[1] - x[0] * x[0], b = 1 - x[0];
  *f = 100 * a * a + b * b;
  if (g) {
    g[0] = -400 * x[0] * a - 2 * b;
    g[1] = 200 * a;
  }
  return 0;
}

/* Constraints of HS078 and HS080. */
static int hs078_c(void *ud, const double *x, double *c, double *J) {
  (void)ud;
  c[0] = x[0] * x[0] + x[1] * x[1] + x[2] * x[2] + x[3] * x[3] + x[4] * x[4] - 10;
  c[1] = x[1] * x[2] - 5 * x[3] * x[4];
  c[2] = x[0] * x[0] * x[0] + x[1] * x[1] * x[1] + 1;
  if (J) {
    memset(J, 0, 15 * sizeof *J);
    for (int j = 0; j < 5; ++j) J[j] = 2 * x[j];
    J[5 + 1] = x[2];
    J[5 + 2] = x[1];
    J[5 + 3] = -5 * x[4];
    J[5 + 4] = -5 * x[3];
    J[10 + 0] = 3 * x[0] * x[0];
    J[10 + 1] = 3 * x[1] * x[1];
  }
  return 0;
}

/* gradient of the product x0 x1 ... x(n-1) */
static double hs_product(int n, const double *x, double *g) {
  double p = 1;
  for (int i = 0; i < n; ++i) p *= x[i];
  if (g)
    for (int i = 0; i < n; ++i) {
      double q = 1;
      for (int j = 0; j < n; ++j)
        if (j != i) q *= x[j];
      g[i] = q;
    }
  return p;
}

/* ---- the problems -------------------------------------------------------- */

static const double hs001_lo[] = {-HS_INF, -1.5};
static const double hs002_lo[] = {-HS_INF, 1.5};

static int hs003_f(void *ud, const double *x, double *f, double *g) {
  (void)ud;
  const double d = x[1] - x[0];
  *f = x[1] + 1e-5 * d * d;
  if (g) {
    g[0] = -2e-5 * d;
    g[1] = 1 + 2e-5 * d;
  }
  return 0;
}
static const double hs003_lo[] = {-HS_INF, 0};

static int hs004_f(void *ud, const double *x, double *f, double *g) {
  (void)ud;
  const double a = x[0] + 1;
  *f = a * a * a / 3 + x[1];
  if (g) {
    g[0] = a * a;
    g[1] = 1;
  }
  return 0;
}
static const double hs004_lo[] = {1, 0};

static int hs005_f(void *ud, const double *x, double *f, double *g) {
  (void)ud;
  const double d = x[0] - x[1];
  *f = sin(x[0] + x[1]) + d * d - 1.5 * x[0] + 2.5 * x[1] + 1;
  if (g) {
    const double cs = cos(x[0] + x[1]);
    g[0] = cs + 2 * d - 1.5;
    g[1] = cs - 2 * d + 2.5;
  }
  return 0;
}
static const double hs005_lo[] = {-1.5, -3}, hs005_hi[] = {4, 3};

static int hs006_f(void *ud, const double *x, double *f, double *g) {
  (void)ud;
  *f = (1 - x[0]) * (1 - x[0]);
  if (g) {
    g[0] = -2 * (1 - x[0]);
    g[1] = 0;
  }
  return 0;
}
static int hs006_c(void *ud, const double *x, double *c, double *J) {
  (void)ud;
  c[0] = 10 * (x[1] - x[0] * x[0]);
  if (J) {
    J[0] = -20 * x[0];
    J[1] = 10;
  }
  return 0;
}

static int hs007_f(void *ud, const double *x, double *f, double *g) {
  (void)ud;
  *f = log(1 + x[0] * x[0]) - x[1];
  if (g) {
    g[0] = 2 * x[0] / (1 + x[0] * x[0]);
    g[1] = -1;
  }
  return 0;
}
static int hs007_c(void *ud, const double *x, double *c, double *J) {
  (void)ud;
  const double a = 1 + x[0] * x[0];
  c[0] = a * a + x[1] * x[1] - 4;
  if (J) {
    J[0] = 4 * x[0] * a;
    J[1] = 2 * x[1];
  }
  return 0;
}

static int hs008_f(void *ud, const double *x, double *f, double *g) {
  (void)ud;
  (void)x;
  *f = -1;
  if (g) g[0] = g[1] = 0;
  return 0;
}
static int hs008_c(void *ud, const double *x, double *c, double *J) {
  (void)ud;
  c[0] = x[0] * x[0] + x[1] * x[1] - 25;
  c[1] = x[0] * x[1] - 9;
  if (J) {
    J[0] = 2 * x[0];
    J[1] = 2 * x[1];
    J[2] = x[1];
    J[3] = x[0];
  }
  return 0;
}

static int hs009_f(void *ud, const double *x, double *f, double *g) {
  (void)ud;
  const double a = HS_PI * x[0] / 12, b = HS_PI * x[1] / 16;
  *f = sin(a) * cos(b);
  if (g) {
    g[0] = HS_PI / 12 * cos(a) * cos(b);
    g[1] = -HS_PI / 16 * sin(a) * sin(b);
  }
  return 0;
}
static int hs009_c(void *ud, const double *x, double *c, double *J) {
  (void)ud;
  c[0] = 4 * x[0] - 3 * x[1];
  if (J) {
    J[0] = 4;
    J[1] = -3;
  }
  return 0;
}

static int hs010_f(void *ud, const double *x, double *f, double *g) {
  (void)ud;
  *f = x[0] - x[1];
  if (g) {
    g[0] = 1;
    g[1] = -1;
  }
  return 0;
}
static int hs010_c(void *ud, const double *x, double *c, double *J) {
  (void)ud;
  c[0] = -3 * x[0] * x[0] + 2 * x[0] * x[1] - x[1] * x[1] + 1;
  if (J) {
    J[0] = -6 * x[0] + 2 * x[1];
    J[1] = 2 * x[0] - 2 * x[1];
  }
  return 0;
}

static int hs011_f(void *ud, const double *x, double *f, double *g) {
  (void)ud;
  *f = (x[0] - 5) * (x[0] - 5) + x[1] * x[1] - 25;
  if (g) {
    g[0] = 2 * (x[0] - 5);
    g[1] = 2 * x[1];
  }
  return 0;
}
static int hs011_c(void *ud, const double *x, double *c, double *J) {
  (void)ud;
  c[0] = -x[0] * x[0] + x[1];
  if (J) {
    J[0] = -2 * x[0];
    J[1] = 1;
  }
  return 0;
}

static int hs012_f(void *ud, const double *x, double *f, double *g) {
  (void)ud;
  *f = 0.5 * x[0] * x[0] + x[1] * x[1] - x[0] * x[1] - 7 * x[0] - 7 * x[1];
  if (g) {
    g[0] = x[0] - x[1] - 7;
    g[1] = 2 * x[1] - x[0] - 7;
  }
  return 0;
}
static int hs012_c(void *ud, const double *x, double *c, double *J) {
  (void)ud;
  c[0] = 25 - 4 * x[0] * x[0] - x[1] * x[1];
  if (J) {
    J[0] = -8 * x[0];
    J[1] = -2 * x[1];
  }
  return 0;
}

static int hs013_f(void *ud, const double *x, double *f, double *g) {
  (void)ud;
  *f = (x[0] - 2) * (x[0] - 2) + x[1] * x[1];
  if (g) {
    g[0] = 2 * (x[0] - 2);
    g[1] = 2 * x[1];
  }
  return 0;
}
static int hs013_c(void *ud, const double *x, double *c, double *J) {
  (void)ud;
  const double a = 1 - x[0];
  c[0] = a * a * a - x[1];
  if (J) {
    J[0] = -3 * a * a;
    J[1] = -1;
  }
  return 0;
}
static const double hs_zero2[] = {0, 0};

static int hs014_f(void *ud, const double *x, double *f, double *g) {
  (void)ud;
  *f = (x[0] - 2) * (x[0] - 2) + (x[1] - 1) * (x[1] - 1);
  if (g) {
    g[0] = 2 * (x[0] - 2);
    g[1] = 2 * (x[1] - 1);
  }
  return 0;
}
static int hs014_c(void *ud, const double *x, double *c, double *J) {
  (void)ud;
  c[0] = x[0] - 2 * x[1] + 1;
  c[1] = -0.25 * x[0] * x[0] - x[1] * x[1] + 1;
  if (J) {
    J[0] = 1;
    J[1] = -2;
    J[2] = -0.5 * x[0];
    J[3] = -2 * x[1];
  }
  return 0;
}

static int hs015_c(void *ud, const double *x, double *c, double *J) {
  (void)ud;
  c[0] = x[0] * x[1] - 1;
  c[1] = x[0] + x[1] * x[1];
  if (J) {
    J[0] = x[1];
    J[1] = x[0];
    J[2] = 1;
    J[3] = 2 * x[1];
  }
  return 0;
}
static const double hs015_hi[] = {0.5, HS_INF};

static int hs021_f(void *ud, const double *x, double *f, double *g) {
  (void)ud;
  *f = 0.01 * x[0] * x[0] + x[1] * x[1] - 100;
  if (g) {
    g[0] = 0.02 * x[0];
    g[1] = 2 * x[1];
  }
  return 0;
}
static int hs021_c(void *ud, const double *x, double *c, double *J) {
  (void)ud;
  c[0] = 10 * x[0] - x[1] - 10;
  if (J) {
    J[0] = 10;
    J[1] = -1;
  }
  return 0;
}
static const double hs021_lo[] = {2, -50}, hs021_hi[] = {50, 50};

static int hs028_f(void *ud, const double *x, double *f, double *g) {
  (void)ud;
  const double a = x[0] + x[1], b = x[1] + x[2];
  *f = a * a + b * b;
  if (g) {
    g[0] = 2 * a;
    g[1] = 2 * a + 2 * b;
    g[2] = 2 * b;
  }
  return 0;
}
static int hs028_c(void *ud, const double *x, double *c, double *J) {
  (void)ud;
  c[0] = x[0] + 2 * x[1] + 3 * x[2] - 1;
  if (J) {
    J[0] = 1;
    J[1] = 2;
    J[2] = 3;
  }
  return 0;
}

static int hs035_f(void *ud, const double *x, double *f, double *g) {
  (void)ud;
  *f = 9 - 8 * x[0] - 6 * x[1] - 4 * x[2] + 2 * x[0] * x[0] + 2 * x[1] * x[1] + x[2] * x[2] +
       2 * x[0] * x[1] + 2 * x[0] * x[2];
  if (g) {
    g[0] = -8 + 4 * x[0] + 2 * x[1] + 2 * x[2];
    g[1] = -6 + 4 * x[1] + 2 * x[0];
    g[2] = -4 + 2 * x[2] + 2 * x[0];
  }
  return 0;
}
static int hs035_c(void *ud, const double *x, double *c, double *J) {
  (void)ud;
  c[0] = 3 - x[0] - x[1] - 2 * x[2];
  if (J) {
    J[0] = -1;
    J[1] = -1;
    J[2] = -2;
  }
  return 0;
}
static const double hs_zero10[HS_NMAX] = {0};

static int hs039_f(void *ud, const double *x, double *f, double *g) {
  (void)ud;
  *f = -x[0];
  if (g) {
    g[0] = -1;
    g[1] = g[2] = g[3] = 0;
  }
  return 0;
}
static int hs039_c(void *ud, const double *x, double *c, double *J) {
  (void)ud;
  c[0] = x[1] - x[0] * x[0] * x[0] - x[2] * x[2];
  c[1] = x[0] * x[0] - x[1] - x[3] * x[3];
  if (J) {
    J[0] = -3 * x[0] * x[0];
    J[1] = 1;
    J[2] = -2 * x[2];
    J[3] = 0;
    J[4] = 2 * x[0];
    J[5] = -1;
    J[6] = 0;
    J[7] = -2 * x[3];
  }
  return 0;
}

static int hs040_f(void *ud, const double *x, double *f, double *g) {
  (void)ud;
  *f = -hs_product(4, x, g);
  if (g)
    for (int i = 0; i < 4; ++i) g[i] = -g[i];
  return 0;
}
static int hs040_c(void *ud, const double *x, double *c, double *J) {
  (void)ud;
  c[0] = x[0] * x[0] * x[0] + x[1] * x[1] - 1;
  c[1] = x[0] * x[0] * x[3] - x[2];
  c[2] = x[3] * x[3] - x[1];
  if (J) {
    memset(J, 0, 12 * sizeof *J);
    J[0] = 3 * x[0] * x[0];
    J[1] = 2 * x[1];
    J[4] = 2 * x[0] * x[3];
    J[6] = -1;
    J[7] = x[0] * x[0];
    J[9] = -1;
    J[11] = 2 * x[3];
  }
  return 0;
}

static int hs043_f(void *ud, const double *x, double *f, double *g) {
  (void)ud;
  *f = x[0] * x[0] + x[1] * x[1] + 2 * x[2] * x[2] + x[3] * x[3] - 5 * x[0] - 5 * x[1] -
       21 * x[2] + 7 * x[3];
  if (g) {
    g[0] = 2 * x[0] - 5;
    g[1] = 2 * x[1] - 5;
    g[2] = 4 * x[2] - 21;
    g[3] = 2 * x[3] + 7;
  }
  return 0;
}
static int hs043_c(void *ud, const double *x, double *c, double *J) {
  (void)ud;
  const double a = x[0], b = x[1], e = x[2], d = x[3];
  c[0] = 8 - a * a - b * b - e * e - d * d - a + b - e + d;
  c[1] = 10 - a * a - 2 * b * b - e * e - 2 * d * d + a + d;
  c[2] = 5 - 2 * a * a - b * b - e * e - 2 * a + b + d;
  if (J) {
    const double r[12] = {-2 * a - 1, -2 * b + 1, -2 * e - 1, -2 * d + 1,
                          -2 * a + 1, -4 * b,     -2 * e,     -4 * d + 1,
                          -4 * a - 2, -2 * b + 1, -2 * e,     1};
    memcpy(J, r, sizeof r);
  }
  return 0;
}

static int hs044_f(void *ud, const double *x, double *f, double *g) {
  (void)ud;
  *f = x[0] - x[1] - x[2] - x[0] * x[2] + x[0] * x[3] + x[1] * x[2] - x[1] * x[3];
  if (g) {
    g[0] = 1 - x[2] + x[3];
    g[1] = -1 + x[2] - x[3];
    g[2] = -1 - x[0] + x[1];
    g[3] = x[0] - x[1];
  }
  return 0;
}
static int hs044_c(void *ud, const double *x, double *c, double *J) {
  (void)ud;
  static const double A[24] = {-1, -2, 0, 0,  -4, -1, 0, 0,  -3, -4, 0,  0,
                               0,  0,  -2, -1, 0, 0, -1, -2, 0,  0,  -1, -1};
  static const double b[6] = {8, 12, 12, 8, 8, 5};
  for (int i = 0; i < 6; ++i)
    c[i] = b[i] + A[4 * i] * x[0] + A[4 * i + 1] * x[1] + A[4 * i + 2] * x[2] +
           A[4 * i + 3] * x[3];
  if (J) memcpy(J, A, sizeof A);
  return 0;
}

static int hs048_f(void *ud, const double *x, double *f, double *g) {
  (void)ud;
  const double a = x[0] - 1, b = x[1] - x[2], e = x[3] - x[4];
  *f = a * a + b * b + e * e;
  if (g) {
    g[0] = 2 * a;
    g[1] = 2 * b;
    g[2] = -2 * b;
    g[3] = 2 * e;
    g[4] = -2 * e;
  }
  return 0;
}
static int hs048_c(void *ud, const double *x, double *c, double *J) {
  (void)ud;
  static const double A[10] = {1, 1, 1, 1, 1, 0, 0, 1, -2, -2};
  c[0] = x[0] + x[1] + x[2] + x[3] + x[4] - 5;
  c[1] = x[2] - 2 * (x[3] + x[4]) + 3;
  if (J) memcpy(J, A, sizeof A);
  return 0;
}

static int hs050_f(void *ud, const double *x, double *f, double *g) {
  (void)ud;
  const double a = x[0] - x[1], b = x[1] - x[2], e = x[2] - x[3], d = x[3] - x[4];
  *f = a * a + b * b + e * e * e * e + d * d;
  if (g) {
    g[0] = 2 * a;
    g[1] = -2 * a + 2 * b;
    g[2] = -2 * b + 4 * e * e * e;
    g[3] = -4 * e * e * e + 2 * d;
    g[4] = -2 * d;
  }
  return 0;
}
static int hs050_c(void *ud, const double *x, double *c, double *J) {
  (void)ud;
  static const double A[15] = {1, 2, 3, 0, 0, 0, 1, 2, 3, 0, 0, 0, 1, 2, 3};
  for (int i = 0; i < 3; ++i) c[i] = x[i] + 2 * x[i + 1] + 3 * x[i + 2] - 6;
  if (J) memcpy(J, A, sizeof A);
  return 0;
}

/* HS051 and HS052 share the last three terms and the form of the constraints. */
static double hs05x_tail(const double *x, double *g) {
  const double b = x[1] + x[2] - 2, e = x[3] - 1, d = x[4] - 1;
  if (g) {
    g[1] = 2 * b;
    g[2] = 2 * b;
    g[3] = 2 * e;
    g[4] = 2 * d;
  }
  return b * b + e * e + d * d;
}
static int hs051_f(void *ud, const double *x, double *f, double *g) {
  (void)ud;
  const double a = x[0] - x[1];
  *f = a * a + hs05x_tail(x, g);
  if (g) {
    g[0] = 2 * a;
    g[1] -= 2 * a;
  }
  return 0;
}
static int hs052_f(void *ud, const double *x, double *f, double *g) {
  (void)ud;
  const double a = 4 * x[0] - x[1];
  *f = a * a + hs05x_tail(x, g);
  if (g) {
    g[0] = 8 * a;
    g[1] -= 2 * a;
  }
  return 0;
}
static int hs05x_c(double rhs, const double *x, double *c, double *J) {
  static const double A[15] = {1, 3, 0, 0, 0, 0, 0, 1, 1, -2, 0, 1, 0, 0, -1};
  c[0] = x[0] + 3 * x[1] - rhs;
  c[1] = x[2] + x[3] - 2 * x[4];
  c[2] = x[1] - x[4];
  if (J) memcpy(J, A, sizeof A);
  return 0;
}
static int hs051_c(void *ud, const double *x, double *c, double *J) {
  (void)ud;
  return hs05x_c(4, x, c, J);
}
static int hs052_c(void *ud, const double *x, double *c, double *J) {
  (void)ud;
  return hs05x_c(0, x, c, J);
}

static int hs065_f(void *ud, const double *x, double *f, double *g) {
  (void)ud;
  const double a = x[0] - x[1], b = x[0] + x[1] - 10, e = x[2] - 5;
  *f = a * a + b * b / 9 + e * e;
  if (g) {
    g[0] = 2 * a + 2 * b / 9;
    g[1] = -2 * a + 2 * b / 9;
    g[2] = 2 * e;
  }
  return 0;
}
static int hs065_c(void *ud, const double *x, double *c, double *J) {
  (void)ud;
  c[0] = 48 - x[0] * x[0] - x[1] * x[1] - x[2] * x[2];
  if (J)
    for (int j = 0; j < 3; ++j) J[j] = -2 * x[j];
  return 0;
}
static const double hs065_lo[] = {-4.5, -4.5, -5}, hs065_hi[] = {4.5, 4.5, 5};

static int hs071_f(void *ud, const double *x, double *f, double *g) {
  (void)ud;
  const double s = x[0] + x[1] + x[2];
  *f = x[0] * x[3] * s + x[2];
  if (g) {
    g[0] = x[3] * (s + x[0]);
    g[1] = x[0] * x[3];
    g[2] = x[0] * x[3] + 1;
    g[3] = x[0] * s;
  }
  return 0;
}
static int hs071_c(void *ud, const double *x, double *c, double *J) {
  (void)ud;
  c[0] = x[0] * x[0] + x[1] * x[1] + x[2] * x[2] + x[3] * x[3] - 40;
  c[1] = hs_product(4, x, J ? J + 4 : NULL) - 25;
  if (J)
    for (int j = 0; j < 4; ++j) J[j] = 2 * x[j];
  return 0;
}
static const double hs071_lo[] = {1, 1, 1, 1}, hs071_hi[] = {5, 5, 5, 5};

static int hs076_f(void *ud, const double *x, double *f, double *g) {
  (void)ud;
  *f = x[0] * x[0] + 0.5 * x[1] * x[1] + x[2] * x[2] + 0.5 * x[3] * x[3] - x[0] * x[2] +
       x[2] * x[3] - x[0] - 3 * x[1] + x[2] - x[3];
  if (g) {
    g[0] = 2 * x[0] - x[2] - 1;
    g[1] = x[1] - 3;
    g[2] = 2 * x[2] - x[0] + x[3] + 1;
    g[3] = x[3] + x[2] - 1;
  }
  return 0;
}
static int hs076_c(void *ud, const double *x, double *c, double *J) {
  (void)ud;
  static const double A[12] = {-1, -2, -1, -1, -3, -1, -2, 1, 0, 1, 4, 0};
  c[0] = 5 - x[0] - 2 * x[1] - x[2] - x[3];
  c[1] = 4 - 3 * x[0] - x[1] - 2 * x[2] + x[3];
  c[2] = x[1] + 4 * x[2] - 1.5;
  if (J) memcpy(J, A, sizeof A);
  return 0;
}

static int hs077_f(void *ud, const double *x, double *f, double *g) {
  (void)ud;
  const double a = x[0] - 1, b = x[0] - x[1], e = x[2] - 1, d = x[3] - 1, h = x[4] - 1;
  *f = a * a + b * b + e * e + d * d * d * d + h * h * h * h * h * h;
  if (g) {
    g[0] = 2 * a + 2 * b;
    g[1] = -2 * b;
    g[2] = 2 * e;
    g[3] = 4 * d * d * d;
    g[4] = 6 * h * h * h * h * h;
  }
  return 0;
}
static int hs077_c(void *ud, const double *x, double *c, double *J) {
  (void)ud;
  const double x3_2 = x[2] * x[2], x3_4 = x3_2 * x3_2;
  c[0] = x[0] * x[0] * x[3] + sin(x[3] - x[4]) - 2 * HS_SQRT2;
  c[1] = x[1] + x3_4 * x[3] * x[3] - 8 - HS_SQRT2;
  if (J) {
    const double cs = cos(x[3] - x[4]);
    memset(J, 0, 10 * sizeof *J);
    J[0] = 2 * x[0] * x[3];
    J[3] = x[0] * x[0] + cs;
    J[4] = -cs;
    J[5 + 1] = 1;
    J[5 + 2] = 4 * x3_2 * x[2] * x[3] * x[3];
    J[5 + 3] = 2 * x3_4 * x[3];
  }
  return 0;
}

static int hs078_f(void *ud, const double *x, double *f, double *g) {
  (void)ud;
  *f = hs_product(5, x, g);
  return 0;
}

static int hs079_f(void *ud, const double *x, double *f, double *g) {
  (void)ud;
  const double a = x[0] - 1, b = x[0] - x[1], e = x[1] - x[2], d = x[2] - x[3], h = x[3] - x[4];
  *f = a * a + b * b + e * e + d * d * d * d + h * h * h * h;
  if (g) {
    g[0] = 2 * a + 2 * b;
    g[1] = -2 * b + 2 * e;
    g[2] = -2 * e + 4 * d * d * d;
    g[3] = -4 * d * d * d + 4 * h * h * h;
    g[4] = -4 * h * h * h;
  }
  return 0;
}
static int hs079_c(void *ud, const double *x, double *c, double *J) {
  (void)ud;
  c[0] = x[0] + x[1] * x[1] + x[2] * x[2] * x[2] - 2 - 3 * HS_SQRT2;
  c[1] = x[1] - x[2] * x[2] + x[3] + 2 - 2 * HS_SQRT2;
  c[2] = x[0] * x[4] - 2;
  if (J) {
    memset(J, 0, 15 * sizeof *J);
    J[0] = 1;
    J[1] = 2 * x[1];
    J[2] = 3 * x[2] * x[2];
    J[5 + 1] = 1;
    J[5 + 2] = -2 * x[2];
    J[5 + 3] = 1;
    J[10 + 0] = x[4];
    J[10 + 4] = x[0];
  }
  return 0;
}

static int hs080_f(void *ud, const double *x, double *f, double *g) {
  (void)ud;
  *f = exp(hs_product(5, x, g));
  if (g)
    for (int i = 0; i < 5; ++i) g[i] *= *f;
  return 0;
}
static const double hs080_lo[] = {-2.3, -2.3, -3.2, -3.2, -3.2},
                    hs080_hi[] = {2.3, 2.3, 3.2, 3.2, 3.2};

static int hs100_f(void *ud, const double *x, double *f, double *g) {
  (void)ud;
  const double a = x[0] - 10, b = x[1] - 12, d = x[3] - 11;
  const double x3 = x[2] * x[2], x5 = x[4] * x[4] * x[4], x7 = x[6] * x[6];
  *f = a * a + 5 * b * b + x3 * x3 + 3 * d * d + 10 * x5 * x5 + 7 * x[5] * x[5] + x7 * x7 -
       4 * x[5] * x[6] - 10 * x[5] - 8 * x[6];
  if (g) {
    g[0] = 2 * a;
    g[1] = 10 * b;
    g[2] = 4 * x3 * x[2];
    g[3] = 6 * d;
    g[4] = 60 * x5 * x[4] * x[4];
    g[5] = 14 * x[5] - 4 * x[6] - 10;
    g[6] = 4 * x7 * x[6] - 4 * x[5] - 8;
  }
  return 0;
}
static int hs100_c(void *ud, const double *x, double *c, double *J) {
  (void)ud;
  const double x2 = x[1] * x[1];
  c[0] = 127 - 2 * x[0] * x[0] - 3 * x2 * x2 - x[2] - 4 * x[3] * x[3] - 5 * x[4];
  c[1] = 282 - 7 * x[0] - 3 * x[1] - 10 * x[2] * x[2] - x[3] + x[4];
  c[2] = 196 - 23 * x[0] - x2 - 6 * x[5] * x[5] + 8 * x[6];
  c[3] = -4 * x[0] * x[0] - x2 + 3 * x[0] * x[1] - 2 * x[2] * x[2] - 5 * x[5] + 11 * x[6];
  if (J) {
    const double r[28] = {-4 * x[0], -12 * x2 * x[1], -1, -8 * x[3], -5, 0, 0,
                          -7, -3, -20 * x[2], -1, 1, 0, 0,
                          -23, -2 * x[1], 0, 0, 0, -12 * x[5], 8,
                          -8 * x[0] + 3 * x[1], -2 * x[1] + 3 * x[0], -4 * x[2], 0, 0, -5, 11};
    memcpy(J, r, sizeof r);
  }
  return 0;
}

static int hs113_f(void *ud, const double *x, double *f, double *g) {
  (void)ud;
  /* sum of w_i (x_i - t_i)^2 for x3..x10 */
  static const double w[8] = {1, 4, 1, 2, 5, 7, 2, 1}, t[8] = {10, 5, 3, 1, 0, 11, 10, 7};
  double s = x[0] * x[0] + x[1] * x[1] + x[0] * x[1] - 14 * x[0] - 16 * x[1] + 45;
  for (int i = 0; i < 8; ++i) s += w[i] * (x[i + 2] - t[i]) * (x[i + 2] - t[i]);
  *f = s;
  if (g) {
    g[0] = 2 * x[0] + x[1] - 14;
    g[1] = 2 * x[1] + x[0] - 16;
    for (int i = 0; i < 8; ++i) g[i + 2] = 2 * w[i] * (x[i + 2] - t[i]);
  }
  return 0;
}
static int hs113_c(void *ud, const double *x, double *c, double *J) {
  (void)ud;
  c[0] = 105 - 4 * x[0] - 5 * x[1] + 3 * x[6] - 9 * x[7];
  c[1] = -10 * x[0] + 8 * x[1] + 17 * x[6] - 2 * x[7];
  c[2] = 8 * x[0] - 2 * x[1] - 5 * x[8] + 2 * x[9] + 12;
  c[3] = -3 * (x[0] - 2) * (x[0] - 2) - 4 * (x[1] - 3) * (x[1] - 3) - 2 * x[2] * x[2] +
         7 * x[3] + 120;
  c[4] = -5 * x[0] * x[0] - 8 * x[1] - (x[2] - 6) * (x[2] - 6) + 2 * x[3] + 40;
  c[5] = -x[0] * x[0] - 2 * (x[1] - 2) * (x[1] - 2) + 2 * x[0] * x[1] - 14 * x[4] + 6 * x[5];
  c[6] = -0.5 * (x[0] - 8) * (x[0] - 8) - 2 * (x[1] - 4) * (x[1] - 4) - 3 * x[4] * x[4] + x[5] +
         30;
  c[7] = 3 * x[0] - 6 * x[1] - 12 * (x[8] - 8) * (x[8] - 8) + 7 * x[9];
  if (J) {
    memset(J, 0, 80 * sizeof *J);
    double *r = J;
    r[0] = -4, r[1] = -5, r[6] = 3, r[7] = -9;
    r += 10;
    r[0] = -10, r[1] = 8, r[6] = 17, r[7] = -2;
    r += 10;
    r[0] = 8, r[1] = -2, r[8] = -5, r[9] = 2;
    r += 10;
    r[0] = -6 * (x[0] - 2), r[1] = -8 * (x[1] - 3), r[2] = -4 * x[2], r[3] = 7;
    r += 10;
    r[0] = -10 * x[0], r[1] = -8, r[2] = -2 * (x[2] - 6), r[3] = 2;
    r += 10;
    r[0] = -2 * x[0] + 2 * x[1], r[1] = -4 * (x[1] - 2) + 2 * x[0], r[4] = -14, r[5] = 6;
    r += 10;
    r[0] = -(x[0] - 8), r[1] = -4 * (x[1] - 4), r[4] = -6 * x[4], r[5] = 1;
    r += 10;
    r[0] = 3, r[1] = -6, r[8] = -24 * (x[8] - 8), r[9] = 7;
  }
  return 0;
}

/* ---- the table ------------------------------------------------------------ */

static const hs_problem hs_problems[] = {
    {"HS001", 2, 0, 0, hs_rosenbrock, NULL, {-2, 1}, hs001_lo, NULL, 0, {1, 1}},
    /* the book prints f* = 0.04941229402; f(x*) = 0.0504261879 (a known erratum) */
    {"HS002", 2, 0, 0, hs_rosenbrock, NULL, {-2, 1}, hs002_lo, NULL, 0.0504261879428,
     {1.2243707487363527, 1.5}},
    {"HS003", 2, 0, 0, hs003_f, NULL, {10, 1}, hs003_lo, NULL, 0, {0, 0}},
    {"HS004", 2, 0, 0, hs004_f, NULL, {1.125, 0.125}, hs004_lo, NULL, 8.0 / 3, {1, 0}},
    /* f* = -sqrt(3)/2 - pi/3 at (-pi/3 + 1/2, -pi/3 - 1/2) */
    {"HS005", 2, 0, 0, hs005_f, NULL, {0, 0}, hs005_lo, hs005_hi, -1.9132229549810367,
     {-0.5471975511965976, -1.5471975511965976}},
    {"HS006", 2, 1, 0, hs006_f, hs006_c, {-1.2, 1}, NULL, NULL, 0, {1, 1}},
    {"HS007", 2, 1, 0, hs007_f, hs007_c, {2, 2}, NULL, NULL, -1.7320508075688772,
     {0, 1.7320508075688772}},
    /* x* = ((sqrt 43 + sqrt 7) / 2, (sqrt 43 - sqrt 7) / 2) */
    {"HS008", 2, 2, 0, hs008_f, hs008_c, {2, 1}, NULL, NULL, -1,
     {4.6015947892650135, 1.9558436939256541}},
    {"HS009", 2, 1, 0, hs009_f, hs009_c, {0, 0}, NULL, NULL, -0.5, {-3, -4}},
    {"HS010", 2, 0, 1, hs010_f, hs010_c, {-10, 10}, NULL, NULL, -1, {0, 1}},
    {"HS011", 2, 0, 1, hs011_f, hs011_c, {4.9, 0.1}, NULL, NULL, -8.498464223,
     {1.234679, 1.524432}},
    {"HS012", 2, 0, 1, hs012_f, hs012_c, {0, 0}, NULL, NULL, -30, {2, 3}},
    {"HS013", 2, 0, 1, hs013_f, hs013_c, {-2, -2}, hs_zero2, NULL, 1, {1, 0}},
    /* f* = 9 - 23 sqrt(7) / 8 at ((sqrt 7 - 1) / 2, (sqrt 7 + 1) / 4) */
    {"HS014", 2, 1, 1, hs014_f, hs014_c, {2, 2}, NULL, NULL, 1.3934649806878405,
     {0.8228756555322953, 0.9114378277661477}},
    {"HS015", 2, 0, 2, hs_rosenbrock, hs015_c, {-2, 1}, NULL, hs015_hi, 306.5, {0.5, 2}},
    {"HS021", 2, 0, 1, hs021_f, hs021_c, {-1, -1}, hs021_lo, hs021_hi, -99.96, {2, 0}},
    {"HS028", 3, 1, 0, hs028_f, hs028_c, {-4, 1, 1}, NULL, NULL, 0, {0.5, -0.5, 0.5}},
    {"HS035", 3, 0, 1, hs035_f, hs035_c, {0.5, 0.5, 0.5}, hs_zero10, NULL, 1.0 / 9,
     {4.0 / 3, 7.0 / 9, 4.0 / 9}},
    {"HS039", 4, 2, 0, hs039_f, hs039_c, {2, 2, 2, 2}, NULL, NULL, -1, {1, 1, 0, 0}},
    /* x* = (2^-1/3, 2^-1/2, 2^-11/12, 2^-1/4) */
    {"HS040", 4, 3, 0, hs040_f, hs040_c, {0.8, 0.8, 0.8, 0.8}, NULL, NULL, -0.25,
     {0.7937005259840998, 0.7071067811865476, 0.5297315471796477, 0.8408964152537145}},
    {"HS043", 4, 0, 3, hs043_f, hs043_c, {0, 0, 0, 0}, NULL, NULL, -44, {0, 1, 2, -1}},
    {"HS044", 4, 0, 6, hs044_f, hs044_c, {0, 0, 0, 0}, hs_zero10, NULL, -15, {0, 3, 0, 4}},
    {"HS048", 5, 2, 0, hs048_f, hs048_c, {3, 5, -3, 2, -2}, NULL, NULL, 0, {1, 1, 1, 1, 1}},
    {"HS050", 5, 3, 0, hs050_f, hs050_c, {35, -31, 11, 5, -5}, NULL, NULL, 0,
     {1, 1, 1, 1, 1}},
    {"HS051", 5, 3, 0, hs051_f, hs051_c, {2.5, 0.5, 2, -1, 0.5}, NULL, NULL, 0,
     {1, 1, 1, 1, 1}},
    /* f* = 1859/349 at (-33, 11, 180, -158, 11)/349 */
    {"HS052", 5, 3, 0, hs052_f, hs052_c, {2, 2, 2, 2, 2}, NULL, NULL, 1859.0 / 349,
     {-33.0 / 349, 11.0 / 349, 180.0 / 349, -158.0 / 349, 11.0 / 349}},
    {"HS065", 3, 0, 1, hs065_f, hs065_c, {-5, 5, 0}, hs065_lo, hs065_hi, 0.9535288567,
     {3.650461821, 3.65046169, 4.6204170507}},
    {"HS071", 4, 1, 1, hs071_f, hs071_c, {1, 5, 5, 1}, hs071_lo, hs071_hi, 17.0140173,
     {1, 4.7429994, 3.8211503, 1.3794082}},
    /* f* = -103/22 at (3/11, 23/11, 0, 6/11) */
    {"HS076", 4, 0, 3, hs076_f, hs076_c, {0.5, 0.5, 0.5, 0.5}, hs_zero10, NULL, -103.0 / 22,
     {3.0 / 11, 23.0 / 11, 0, 6.0 / 11}},
    {"HS077", 5, 2, 0, hs077_f, hs077_c, {2, 2, 2, 2, 2}, NULL, NULL, 0.24150513,
     {1.166172, 1.182111, 1.380257, 1.506036, 0.6109203}},
    {"HS078", 5, 3, 0, hs078_f, hs078_c, {-2, 1.5, 2, -1, -1}, NULL, NULL, -2.91970041,
     {-1.717143, 1.595709, 1.827247, -0.7636413, -0.7636450}},
    {"HS079", 5, 3, 0, hs079_f, hs079_c, {2, 2, 2, 2, 2}, NULL, NULL, 0.0787768209,
     {1.191127, 1.362603, 1.472818, 1.635017, 1.679081}},
    {"HS080", 5, 3, 0, hs080_f, hs078_c, {-2, 2, 2, -1, -1}, hs080_lo, hs080_hi, 0.0539498478,
     {-1.717143, 1.595709, 1.827247, -0.7636413, -0.7636450}},
    {"HS100", 7, 0, 4, hs100_f, hs100_c, {1, 2, 0, 4, 0, 1, 1}, NULL, NULL, 680.6300573,
     {2.330499, 1.951372, -0.4775414, 4.365726, -0.6244870, 1.038131, 1.594227}},
    {"HS113", 10, 0, 8, hs113_f, hs113_c, {2, 3, 5, 5, 1, 2, 7, 3, 6, 10}, NULL, NULL,
     24.3062091,
     {2.171996, 2.363683, 8.773926, 5.095984, 0.9906548, 1.430574, 1.321644, 9.828726,
      8.280092, 8.375927}},
};
#define HS_COUNT (sizeof hs_problems / sizeof hs_problems[0])

#endif /* SFDOPT_EXAMPLES_HS_PROBLEMS_H */

/* The rules that pick one design from the front (step 6;
 * docs/sfdopt-study.md, "Choice rules"). The objectives are the front's
 * predicted values, each scaled to [0, 1] over the front:
 *   rule 0, IDEAL:   least sum_k w_k z_k^2 (the weighted Euclidean distance
 *                    to the ideal point, squared);
 *   rule 1, IMPROVE: as IDEAL among the designs predicted no worse than the
 *                    start in every objective (all, if none is);
 *   rule 2 + k, MIN: least z_k, ties broken by the other objectives in
 *                    their order.
 * Ties: the first design in front order. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "study/study_internal.h"

size_t study_objective_count(const sfdopt_study *h) {
  size_t n = 0;
  for (size_t k = 0; k < h->no; ++k) n += h->out[k].role == SFDOPT_STUDY_OBJECTIVE;
  return n;
}

size_t study_objective_output(const sfdopt_study *h, size_t i) {
  for (size_t k = 0; k < h->no; ++k)
    if (h->out[k].role == SFDOPT_STUDY_OBJECTIVE && i-- == 0) return k;
  return h->no;
}

size_t study_constraint_count(const sfdopt_study *h) {
  size_t n = 0;
  for (size_t k = 0; k < h->no; ++k)
    n += h->out[k].role == SFDOPT_STUDY_UPPER || h->out[k].role == SFDOPT_STUDY_LOWER;
  return n;
}

/* Whether front design p is predicted no worse than the start in every
 * objective. */
static int no_worse(const sfdopt_study *h, const double *p, const double *start) {
  for (size_t k = 0; k < h->no; ++k)
    if (h->out[k].role == SFDOPT_STUDY_OBJECTIVE && !(p[k] <= start[k])) return 0;
  return 1;
}

int study_choose(const sfdopt_study *h, size_t rule, size_t n, const double *pred,
                 const double *start, size_t *pick) {
  const size_t no = h->no, nobj = study_objective_count(h);
  size_t *obj = malloc(sizeof *obj * nobj);
  double *lo = malloc(sizeof *lo * nobj), *span = malloc(sizeof *span * nobj);
  double *z = malloc(sizeof *z * nobj), *v = malloc(sizeof *v * nobj);
  double *bestv = malloc(sizeof *bestv * nobj);
  if (!obj || !lo || !span || !z || !v || !bestv) {
    free(obj), free(lo), free(span), free(z), free(v), free(bestv);
    return SFDOPT_ENOMEM;
  }
  for (size_t i = 0; i < nobj; ++i) obj[i] = study_objective_output(h, i);
  int any_better = 0;
  for (size_t i = 0; i < n && rule == SFDOPT_STUDY_CHOICE_IMPROVE; ++i)
    any_better |= no_worse(h, &pred[no * i], start);
  for (size_t k = 0; k < nobj; ++k) {
    double a = INFINITY, b = -INFINITY;
    for (size_t i = 0; i < n; ++i) {
      a = fmin(a, pred[no * i + obj[k]]);
      b = fmax(b, pred[no * i + obj[k]]);
    }
    lo[k] = a;
    span[k] = b > a ? b - a : 1;
    bestv[k] = INFINITY;
  }
  size_t best = 0;
  for (size_t i = 0; i < n; ++i) {
    for (size_t k = 0; k < nobj; ++k) z[k] = (pred[no * i + obj[k]] - lo[k]) / span[k];
    if (any_better && !no_worse(h, &pred[no * i], start)) continue;
    if (rule < 2) {
      v[0] = 0;
      for (size_t k = 0; k < nobj; ++k) v[0] += h->out[obj[k]].weight * z[k] * z[k];
      for (size_t k = 1; k < nobj; ++k) v[k] = 0;
    } else { /* lexicographic: the chosen objective, then the others in order */
      const size_t first = rule - 2;
      v[0] = z[first];
      for (size_t k = 0, m = 1; k < nobj; ++k)
        if (k != first) v[m++] = z[k];
    }
    int better = 0;
    for (size_t k = 0; k < nobj; ++k)
      if (v[k] != bestv[k]) {
        better = v[k] < bestv[k];
        break;
      }
    if (better) {
      best = i;
      memcpy(bestv, v, sizeof *v * nobj);
    }
  }
  free(obj), free(lo), free(span), free(z), free(v), free(bestv);
  *pick = best;
  return SFDOPT_OK;
}

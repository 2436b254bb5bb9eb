/* The paper's figures (Appl. Sci. 2019, 9, 3628, Tables 4-7 and Section 4),
 * set beside the study's own in its report. NAN where the paper gives none. */
#ifndef ROTORSFD_STUDY_PAPER_H
#define ROTORSFD_STUDY_PAPER_H

#include "study.h"

typedef struct study_paper_state {
  int state;                    /* rsfd_reference_state */
  double before[STUDY_NH], after[STUDY_NH], change[STUDY_NH]; /* unitless amplitudes, % */
  double optimum[STUDY_NV];     /* CS (m), Ka (N/m), mu_s (Pa s) */
  double err_mean[STUDY_NH], err_max[STUDY_NH]; /* surrogate errors, % */
} study_paper_state;

/* The paper's state st, or NULL. */
const study_paper_state *study_paper(int st);
/* The paper's design before optimisation. */
extern const double study_paper_initial[STUDY_NV];
/* The bound the paper asks of its surrogates' relative errors (10%). */
extern const double study_paper_error_bound;

#endif /* ROTORSFD_STUDY_PAPER_H */

/* The paper's figures (Appl. Sci. 2019, 9, 3628, Tables 4-7 and Section 4),
 * set beside the study's own in its report: only for the paper's reference
 * model (study_settings.reference), whose variables are the paper's (CS, Ka,
 * mu_s), whose outputs 1X, 2X, 3X and whose states the paper's. NAN where
 * the paper gives none. */
#ifndef ROTORSFD_STUDY_PAPER_H
#define ROTORSFD_STUDY_PAPER_H

#include "study.h"

/* The paper's variables and harmonics: the reference model's first three
 * variables and outputs, in its order. */
enum { STUDY_PAPER_NV = 3, STUDY_PAPER_NH = 3 };

typedef struct study_paper_state {
  int state;                    /* rsfd_reference_state */
  double before[STUDY_PAPER_NH], after[STUDY_PAPER_NH], change[STUDY_PAPER_NH]; /* unitless, % */
  double optimum[STUDY_PAPER_NV]; /* CS (m), Ka (N/m), mu_s (Pa s) */
  double err_mean[STUDY_PAPER_NH], err_max[STUDY_PAPER_NH]; /* surrogate errors, % */
} study_paper_state;

/* The paper's figures for state i of the study s (its name one of the
 * paper's states), or NULL: always NULL unless s is the reference study. */
const study_paper_state *study_paper(const study_settings *s, size_t i);
/* The paper's figures of an rsfd_reference_state, or NULL. */
const study_paper_state *study_paper_of(int state);
/* The paper's state of that name ("normal", "misalignment",
 * "misalignment-rubbing"): its rsfd_reference_state, or -1. */
int study_paper_state_of(const char *name);
/* The paper's design before optimisation. */
extern const double study_paper_initial[STUDY_PAPER_NV];
/* The bound the paper asks of its surrogates' relative errors (10%); the
 * report holds every model's surrogates to it. */
extern const double study_paper_error_bound;

#endif /* ROTORSFD_STUDY_PAPER_H */

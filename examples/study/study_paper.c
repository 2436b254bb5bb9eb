/* The paper's figures, transcribed from its Tables 4-7 and the text of its
 * Section 4 (docs/study.md sets them beside ours). */
#include <math.h>
#include <stddef.h>
#include <string.h>

#include "study_paper.h"

const double study_paper_initial[STUDY_PAPER_NV] = {8e-5, 3e6, 0.02};
const double study_paper_error_bound = 0.10; /* "controlled within 10%" (Secs. 3.2-3.4) */

static const study_paper_state PAPER[] = {
    {RSFD_STATE_NORMAL,
     {0.8913, NAN, NAN}, {0.6858, NAN, NAN}, {-23, NAN, NAN},
     {4e-5, 8008000, 0.038},
     {0.9, NAN, NAN}, {2.7, NAN, NAN}},
    {RSFD_STATE_MISALIGNMENT,
     {0.6916, 0.0766, 0.2591}, {0.3913, 0.0555, 0.0863}, {-43.4, -27.5, -66.7},
     {2e-4, 6e5, 5e-3},
     {1.2, 1.8, 0.6}, {6.8, 8.4, 2.1}},
    {RSFD_STATE_MISALIGNMENT_RUBBING,
     {1.116, 0.099, 0.214}, {1.033, 0.048, 0.178}, {-7.4, -51.5, -16.8},
     {8e-5, 6e5, 5e-2},
     {0.56, 1.47, 0.47}, {1.44, 4.10, 1.2}},
};

int study_paper_state_of(const char *name) {
  for (size_t i = 0; name && i < sizeof PAPER / sizeof PAPER[0]; ++i) {
    const char *n = rsfd_reference_state_name((rsfd_reference_state)PAPER[i].state);
    if (n && strcmp(n, name) == 0) return PAPER[i].state;
  }
  return -1;
}

const study_paper_state *study_paper_of(int state) {
  for (size_t k = 0; k < sizeof PAPER / sizeof PAPER[0]; ++k)
    if (PAPER[k].state == state) return &PAPER[k];
  return NULL;
}

const study_paper_state *study_paper(const study_settings *s, size_t i) {
  if (!s || !s->reference || i >= s->n_states) return NULL;
  return study_paper_of(study_paper_state_of(s->state[i].name));
}

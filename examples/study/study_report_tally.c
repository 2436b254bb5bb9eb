/* What the study's simulations did (study_sim_tally): the sum over the
 * states, and the counts in words for report.md. */
#include <stdio.h>
#include <string.h>

#include "study_report.h"

void study_tally_total(const study_result *r, study_sim_tally *t) {
  memset(t, 0, sizeof *t);
  for (size_t i = 0; i < r->n_states; ++i) {
    const study_sim_tally *a = &r->st[i].tally;
    t->runs += a->runs;
    t->unmet += a->unmet;
    t->rhs += a->rhs;
    for (int k = 0; k < STUDY_TALLY_BINS; ++k) {
      if (a->steps[k].count) study_tally_count(t->steps, a->steps[k].value, a->steps[k].count);
      if (a->revs[k].count) study_tally_count(t->revs, a->revs[k].value, a->revs[k].count);
    }
  }
}

void study_tally_text(const study_tally_bin *b, char *buf, size_t n) {
  size_t len = 0;
  buf[0] = '\0';
  for (int k = 0; k < STUDY_TALLY_BINS && b[k].count && len < n; ++k) {
    const int w = snprintf(buf + len, n - len, "%s%ld (%zu)", len ? ", " : "", b[k].value,
                           b[k].count);
    if (w < 0) break;
    len += (size_t)w;
  }
}

/* study_report_write: the study's report directory (study_report.h), every
 * part in order. */
#include <stdio.h>

#include "path_util.h"
#include "study_plot.h"
#include "study_report.h"

int study_report_write(const char *dir, const study_result *r, const study_report_info *info) {
  if (path_make_dir(dir, "the report directory") || study_report_csv(dir, r) || study_report_json(dir, r, info) ||
      study_report_timings(dir, r, info))
    return -1;
  for (size_t i = 0; info->plots && i < r->n_states; ++i) {
    const study_state_result *R = &r->st[i];
    if (!R->complete || R->before.status != RSFD_OK || R->after.status != RSFD_OK) continue;
    char sub[4200], title[256];
    if (path_join(sub, sizeof sub, dir, rsfd_reference_state_name(R->state))) return -1;
    snprintf(title, sizeof title, "%s, %s", rsfd_reference_state_name(R->state),
             r->settings.model_label);
    const study_plot_info pi = {sub, title, R->n_front > 0, R->after_rec.vc_order,
                                R->after_rec.direction, R->after_rec.steps_per_rev};
    if (study_plot_state(&pi)) return -1;
  }
  return study_report_markdown(dir, r, info);
}

/* rotorsfd — what the commands change on a model and how they name its
 * parts (rotorsfd_cli.h). */
#include <stdio.h>

#include "rotorsfd_cli.h"

int cli_set_coupling(rsfd_model *m, const char *cmd, const char *opt, int kinematics) {
  int n = 0;
  for (int i = 0; i < rsfd_model_element_count(m); ++i) {
    rsfd_coupling *c = rsfd_model_coupling(m, i);
    if (!c) continue;
    if (rsfd_coupling_set(c, RSFD_COUPLING_KINEMATICS, kinematics) != RSFD_OK) {
      fprintf(stderr, "rotorsfd %s: %s: %s\n", cmd, opt, rsfd_coupling_errmsg(c));
      return CLI_EXIT_USAGE;
    }
    ++n;
  }
  if (n == 0) {
    fprintf(stderr, "rotorsfd %s: %s: the model has no coupling element\n", cmd, opt);
    return CLI_EXIT_USAGE;
  }
  return 0;
}

const char *cli_element_label(const rsfd_model *m, int i, char *buf) {
  const char *nm = rsfd_model_get_name(m, RSFD_ITEM_ELEMENT, i);
  if (nm && nm[0]) return nm;
  snprintf(buf, CLI_NAME_LEN, "element%d", i);
  return buf;
}

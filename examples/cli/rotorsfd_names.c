/* rotorsfd — the names of enum values as the command line spells them, and
 * their parsing (rotorsfd_cli.h). The fault states are the library's
 * (rsfd_reference_state_name), the coupling kinematics model_util.h's. */
#include <stddef.h>

#include "model_util.h"
#include "rotorsfd_cli.h"

/* in the order of rsfd_integrator and rsfd_window */
static const char *const INTEGRATORS[CLI_N_INTEGRATORS] = {"rk4", "rkf45", "rk8pd"};
static const char *const WINDOWS[CLI_N_WINDOWS] = {"rectangular", "hann"};

const char *cli_integrator_name(int integrator) {
  return integrator >= 0 && integrator < CLI_N_INTEGRATORS ? INTEGRATORS[integrator] : "?";
}

const char *cli_window_name(int window) {
  return window >= 0 && window < CLI_N_WINDOWS ? WINDOWS[window] : "?";
}

int cli_parse_integrator(const char *cmd, const char *opt, const char *s, int *out) {
  return cli_parse_choice(cmd, opt, s, INTEGRATORS, CLI_N_INTEGRATORS, out);
}

int cli_parse_window(const char *cmd, const char *opt, const char *s, int *out) {
  return cli_parse_choice(cmd, opt, s, WINDOWS, CLI_N_WINDOWS, out);
}

int cli_parse_state(const char *cmd, const char *opt, const char *s, int *out) {
  const char *names[CLI_N_STATES];
  for (int i = 0; i < CLI_N_STATES; ++i) names[i] = rsfd_reference_state_name((rsfd_reference_state)i);
  return cli_parse_choice(cmd, opt, s, names, CLI_N_STATES, out);
}

int cli_parse_coupling(const char *cmd, const char *opt, const char *s, int *out) {
  return cli_parse_choice(cmd, opt, s, model_coupling_kinds, MODEL_N_COUPLING_KINDS, out);
}

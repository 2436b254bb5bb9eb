/* What the programs read off a model (model_util.h). */
#include <math.h>
#include <stdio.h>

#include "model_util.h"

const char *const model_coupling_kinds[MODEL_N_COUPLING_KINDS] = {"sleeve", "projection"};

const char *model_coupling_kind_name(int kinematics) {
  return kinematics >= 0 && kinematics < MODEL_N_COUPLING_KINDS ? model_coupling_kinds[kinematics]
                                                                : "?";
}

int model_coupling_of(const rsfd_model *m) {
  for (int i = 0; i < rsfd_model_element_count(m); ++i) {
    const rsfd_coupling *c = rsfd_model_coupling((rsfd_model *)m, i);
    double v;
    if (c && rsfd_coupling_get(c, RSFD_COUPLING_KINEMATICS, &v) == RSFD_OK) return (int)v;
  }
  return -1;
}

int model_element_is(const rsfd_model *m, int i, rsfd_element_kind k) {
  rsfd_element_kind kind;
  return rsfd_model_get_element_kind(m, i, &kind) == RSFD_OK && kind == k;
}

double model_vc_order(const rsfd_model *m, int *bearing) {
  const int nel = rsfd_model_element_count(m);
  for (int i = 0; i < nel; ++i)
    if (model_element_is(m, i, RSFD_ELEMENT_BEARING)) {
      const rsfd_bearing *b = rsfd_model_bearing((rsfd_model *)m, i);
      double balls = NAN, ratio = NAN;
      rsfd_bearing_get(b, RSFD_BEARING_BALLS, &balls);
      rsfd_bearing_get_cage_ratio(b, &ratio);
      if (bearing) *bearing = i;
      return balls * ratio;
    }
  if (bearing) *bearing = -1;
  return -1;
}

void model_station_label(const rsfd_model *m, int station, char *buf, size_t n) {
  const char *nm = rsfd_model_get_name(m, RSFD_ITEM_STATION, station);
  if (nm && nm[0])
    snprintf(buf, n, "%s", nm);
  else
    snprintf(buf, n, "station%d", station);
}

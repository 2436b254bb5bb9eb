/* The force-model handles' operations by element kind (element_kinds.h):
 * typed wrappers, one set per kind, so that calls through the table use the
 * handles' own types. */
#include "element_kinds.h"

#include "core/param_access.h"
#include "rotorsfd/model.h"
#include "rotorsfd/status.h"

#define KIND_OPS(T)                                                                  \
  static int create_##T(void **out) {                                                \
    rsfd_##T *h = NULL;                                                              \
    int rc = rsfd_##T##_create(&h);                                                  \
    *out = h;                                                                        \
    return rc;                                                                       \
  }                                                                                  \
  static void destroy_##T(void *h) { rsfd_##T##_destroy(h); }                        \
  static int clone_##T(const void *h, void **out) {                                  \
    rsfd_##T *c = NULL;                                                              \
    int rc = rsfd_##T##_clone(h, &c);                                                \
    *out = c;                                                                        \
    return rc;                                                                       \
  }                                                                                  \
  static int set_##T(void *h, int p, double v) {                                     \
    return rsfd_##T##_set(h, (rsfd_##T##_param)p, v);                                \
  }                                                                                  \
  static int get_##T(const void *h, int p, double *v) {                              \
    return rsfd_##T##_get(h, (rsfd_##T##_param)p, v);                                \
  }                                                                                  \
  static const char *errmsg_##T(const void *h) { return rsfd_##T##_errmsg(h); }      \
  static const rsfd_kind_ops OPS_##T = {create_##T, destroy_##T, clone_##T, set_##T, \
                                        get_##T,    errmsg_##T,  rsfd_##T##_param_specs};
KIND_OPS(bearing)
KIND_OPS(sfd)
KIND_OPS(coupling)
KIND_OPS(rub)
KIND_OPS(misalign2x)
#undef KIND_OPS

const rsfd_kind_ops *rsfd_kind_ops_of(int kind) {
  switch (kind) {
    case RSFD_ELEMENT_BEARING: return &OPS_bearing;
    case RSFD_ELEMENT_SFD: return &OPS_sfd;
    case RSFD_ELEMENT_COUPLING: return &OPS_coupling;
    case RSFD_ELEMENT_RUB: return &OPS_rub;
    case RSFD_ELEMENT_MISALIGN2X: return &OPS_misalign2x;
    default: return NULL;
  }
}

/* Internal: the gear coupling's force (paper eqs. 9–12, docs/model.md "Gear
 * coupling"), written once. The element's own call (rsfd_coupling_eval in
 * coupling.c) and the right-hand side's inlined copy (single_kernels.h) both
 * call rsfd_coupling_kernel_force, so the force a simulation uses is the one in
 * coupling.c's file, to the bit.
 *
 * Everything is summed over the teeth once, when a parameter changes: in the
 * frame turning with the shaft the tooth angles a_i are fixed, and eqs. 10–12
 * summed over the teeth are exactly F_rot = phi Li b + S s, with
 *     S = sum KLi (cos^2, cos sin, sin^2)(a_i),  b = sum KLi (cos, sin)(a_i),
 * and s the misalignment vector of eq. 9 in that frame: O(1) per call
 * instead of O(z), for any tooth stiffnesses (the tooth sum stays the
 * definition; docs/model.md gives its closed form for identical teeth). */
#ifndef RSFD_COUPLING_KERNEL_H
#define RSFD_COUPLING_KERNEL_H

typedef struct rsfd_coupling_kernel {
  double e0x, e0y;         /* static misalignment e0 (m) */
  double tb_c, tb_s;       /* phi Li b, the torque's share (N) */
  double s_cc, s_cs, s_ss; /* the tooth moments S (N/m) */
  double nb_c, nb_s;       /* the sleeve line in the shaft frame: cos, sin beta0 */
  double sn_c, sn_s;       /* S (nb_c, nb_s): the moments along that line (N/m) */
  int sleeve;              /* 1: rev 3, the floating sleeve; 0: rev 2, the projection */
} rsfd_coupling_kernel;

/* The force on hub A for the hubs' relative displacement (x, y) = (xA - xB,
 * yA - yB) (e0 is added here); cr, sr: the shaft angle's cosine and sine. */
static inline void rsfd_coupling_kernel_force(const rsfd_coupling_kernel *k, double x, double y,
                                              double cr, double sr, double f[2]) {
  const double dx = x + k->e0x, dy = y + k->e0y;
  /* d in the shaft frame */
  const double u = dx * cr + dy * sr, w = dy * cr - dx * sr;
  double fu, fw;
  if (k->sleeve) {
    /* rev 3: the sleeve centre is (d . n) n, n the sleeve line turning with
     * the shaft (fixed, nb, in this frame), so S s = (d . n) S nb */
    const double p = u * k->nb_c + w * k->nb_s;
    fu = k->tb_c + k->sn_c * p;
    fw = k->tb_s + k->sn_s * p;
  } else {
    /* rev 2: the misalignment vector is d itself */
    fu = k->tb_c + k->s_cc * u + k->s_cs * w;
    fw = k->tb_s + k->s_cs * u + k->s_ss * w;
  }
  f[0] = -(cr * fu - sr * fw); /* back to the fixed frame; hub A receives -F */
  f[1] = -(sr * fu + cr * fw);
}

#endif /* RSFD_COUPLING_KERNEL_H */

/* Internal: atan of both lanes of a two-lane vector for |z| < 2.125 (the
 * damper pair's hot path, where |z| = eps |sin theta1| / beta < 2.07), in
 * fewer instructions and less latency than two libm calls (which also force
 * every live vector through the stack): with c = j / 16 the nearest
 * sixteenth to |z|,
 *   atan |z| = atan c + atan t,  t = (|z| - c) / (1 + |z| c),  |t| <= 1/32,
 * atan c from a table and atan t = t - t^3/3 + ... + t^11/11, whose next
 * term is below 1e-19 t. |z| - c is exact, so t carries three roundings:
 * within 2 ulp of the correctly rounded atan (1.64 over a sweep of
 * [-2.1, 2.1] against long double; test_sfd checks 2). The caller takes libm
 * for lanes beyond the table. */
#ifndef RSFD_SIMD2_ATAN_H
#define RSFD_SIMD2_ATAN_H

#include "simd2.h"

#if RSFD_HAVE_V2
/* atan(j / 16), j = 0 .. 34, correctly rounded */
static const double RSFD_ATAN_SIXTEENTHS[35] = {
    0,    0.06241880999595735,    0.12435499454676144,
    0.18534794999569476,    0.24497866312686414,    0.30288486837497142,
    0.35877067027057225,    0.41241044159738732,    0.46364760900080609,
    0.51238946031073773,    0.55859931534356244,    0.60228734613496415,
    0.64350110879328437,    0.68231655487474807,    0.71882999962162453,
    0.75315128096219441,    0.78539816339744828,    0.81569192331622342,
    0.84415398611317105,    0.87090345707565298,    0.89605538457134393,
    0.91971960535041686,    0.94200004037946361,    0.96299433068093621,
    0.98279372324732905,    1.0014831356942346,    1.0191413442663497,
    1.0358412530088001,    1.0516502125483738,    1.0666303653157436,
    1.0808390005411683,    1.0943289073211899,    1.1071487177940904,
    1.1193432352423422,    1.1309537439791604,
};

/* The largest |z| the table covers: j = floor(16 |z| + 1/2) <= 34. */
#define RSFD_V2_ATAN_MAX 2.125

static inline rsfd_v2 rsfd_v2_atan_small(rsfd_v2 z) {
  typedef rsfd_v2 v2;
  const rsfd_v2i sign = (rsfd_v2i)rsfd_v2_dup(-0.0);
  const v2 a = (v2)((rsfd_v2i)z & ~sign), one = rsfd_v2_dup(1.0);
  const v2 jv = a * rsfd_v2_dup(16.0) + rsfd_v2_dup(0.5);
  /* truncation: the nearest sixteenths (built in registers: two stores read
   * back as one vector would stall store-to-load forwarding) */
  const int j0 = (int)jv[0], j1 = (int)jv[1];
  const v2 c = rsfd_v2_set(j0, j1) * rsfd_v2_dup(0.0625);
  const v2 base = rsfd_v2_set(RSFD_ATAN_SIXTEENTHS[j0], RSFD_ATAN_SIXTEENTHS[j1]);
  const v2 t = (a - c) / (one + a * c), t2 = t * t, t4 = t2 * t2;
  /* -t^2/3 + t^4/5 - ... - t^10/11, in Estrin's order for latency */
  const v2 p = t2 * ((rsfd_v2_dup(-1.0 / 3.0) + t2 * rsfd_v2_dup(1.0 / 5.0)) +
                     t4 * ((rsfd_v2_dup(-1.0 / 7.0) + t2 * rsfd_v2_dup(1.0 / 9.0)) +
                           t4 * rsfd_v2_dup(-1.0 / 11.0)));
  const v2 r = base + (t + t * p);
  return (v2)((rsfd_v2i)r | ((rsfd_v2i)z & sign));
}
#endif

#endif /* RSFD_SIMD2_ATAN_H */

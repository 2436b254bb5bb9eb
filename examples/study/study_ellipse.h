/* The ellipse a station traces at one harmonic, from its x and y phasors:
 * what the study's orbit outputs and the paper's findings both measure. */
#ifndef ROTORSFD_STUDY_ELLIPSE_H
#define ROTORSFD_STUDY_ELLIPSE_H

/* The ellipse (x, y) = (Re X e^(i th), Re Y e^(i th)) of the phasors X, Y
 * (c[0] + i c[1], as rsfd_spectrum_phasor_at gives them): its semi-axes are
 * a_f + a_b and |a_f - a_b|, a_f = |X + iY| / 2 and a_b = |X - iY| / 2 being
 * its forward and backward circular parts. Returns minor / major (1 a
 * circle, 0 a line), the semi-major axis in *major (may be NULL); NaN for
 * a point. */
double study_ellipse_axis_ratio(const double X[2], const double Y[2], double *major);

#endif /* ROTORSFD_STUDY_ELLIPSE_H */

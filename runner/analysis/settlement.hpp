#pragma once
// Surface settlement under a flexible strip load on an elastic half-plane (Poulos & Davis 1974;
// the Flamant solution integrated over the strip; verification note 6). The seed paper's eq. 11
// is a garbled print of this.
#include <vector>

namespace dssi::analysis {

// F(x) = (x + a) ln|x + a| - (x - a) ln|x - a|, the integrated Flamant kernel (0 ln 0 = 0).
double flamant_integral(double x, double a);

// Settlement w(x) - w(D), positive downward, for pressure p on |x| < a:
//   w(x) - w(D) = 2 p / (pi E_2D) [F(D) - F(x)]
// E_2D is the in-plane modulus of the 2D assembly (eqs 9-10); plane-strain constants give the
// same through (1 - nu^2) / E_ps = 1 / E_2D.
double strip_settlement(double x, double a, double p, double young_2d, double reference);

struct ProfileError {
  double rms = 0;        // RMS of (measured - elastic) over the points
  double peak = 0;       // max |elastic| over the points, for scale
  double relative = 0;   // rms / peak
};

// Compares a measured settlement profile (x_i, w_i) with the elastic one. Both are taken
// relative to their values at the reference distance D (the measured one by linear
// interpolation), since a 2D half-plane settlement is defined only up to a constant.
ProfileError compare_with_strip(const std::vector<double>& x, const std::vector<double>& w,
                                double a, double p, double young_2d, double reference);

}  // namespace dssi::analysis

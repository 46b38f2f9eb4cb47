#pragma once
// Angle of repose of a heap's free surface (verification note 9): surface height per x bin,
// flank points between 20 % and 80 % of the heap height, a least-squares line per flank.
#include <limits>
#include <optional>
#include <vector>

namespace dssi::analysis {

struct ReposeAngle {
  double left_deg = 0, right_deg = 0;  // NaN where a flank has fewer than 3 points
  double mean_deg = 0;                 // of the flanks that exist
  int flanks = 0;
};

// x, y, r of the heap's particles; bin width about two diameters; heights measured from `base`.
// Bins start at `x_anchor` (default: the smallest x), so that the binning does not depend on
// which particles happen to lie at the edge.
ReposeAngle angle_of_repose(const std::vector<double>& x, const std::vector<double>& y,
                            const std::vector<double>& r, double bin_width, double base,
                            std::optional<double> x_anchor = std::nullopt);

}  // namespace dssi::analysis

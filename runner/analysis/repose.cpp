#include "runner/analysis/repose.hpp"

#include "runner/analysis/line_fit.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace dssi::analysis {

ReposeAngle angle_of_repose(const std::vector<double>& x, const std::vector<double>& y,
                            const std::vector<double>& r, double bin_width, double base,
                            std::optional<double> x_anchor) {
  ReposeAngle out;
  out.left_deg = out.right_deg = std::numeric_limits<double>::quiet_NaN();
  if (x.empty()) return out;
  const double x_first = *std::min_element(x.begin(), x.end());
  const double x_min = x_anchor ? std::min(*x_anchor, x_first) : x_first;
  const double x_max = *std::max_element(x.begin(), x.end());
  const auto nbins = static_cast<std::size_t>((x_max - x_min) / bin_width) + 1;
  std::vector<double> top(nbins, -std::numeric_limits<double>::infinity());
  for (std::size_t i = 0; i < x.size(); ++i) {
    const auto b = static_cast<std::size_t>((x[i] - x_min) / bin_width);
    top[b] = std::max(top[b], y[i] + r[i] - base);
  }
  std::size_t peak = 0;
  for (std::size_t b = 0; b < nbins; ++b)
    if (top[b] > top[peak]) peak = b;
  const double h = top[peak];
  auto flank = [&](std::size_t from, std::size_t to) {  // [from, to)
    std::vector<double> xs, ys;
    for (std::size_t b = from; b < to; ++b)
      if (top[b] >= 0.2 * h && top[b] <= 0.8 * h) {
        xs.push_back(x_min + (static_cast<double>(b) + 0.5) * bin_width);
        ys.push_back(top[b]);
      }
    if (xs.size() < 3) return std::numeric_limits<double>::quiet_NaN();
    return std::atan(std::abs(least_squares_slope(xs, ys))) * 180 / std::numbers::pi;
  };
  out.left_deg = flank(0, peak);
  out.right_deg = flank(peak + 1, nbins);
  double sum = 0;
  for (double a : {out.left_deg, out.right_deg})
    if (!std::isnan(a)) {
      sum += a;
      ++out.flanks;
    }
  out.mean_deg = out.flanks ? sum / out.flanks : std::numeric_limits<double>::quiet_NaN();
  return out;
}

}  // namespace dssi::analysis

#include "runner/analysis/settlement.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <numeric>
#include <stdexcept>

namespace dssi::analysis {
namespace {
double xlogx(double v) { return v == 0 ? 0.0 : v * std::log(std::abs(v)); }
}  // namespace

double flamant_integral(double x, double a) { return xlogx(x + a) - xlogx(x - a); }

double strip_settlement(double x, double a, double p, double young_2d, double reference) {
  return 2 * p / (std::numbers::pi * young_2d) *
         (flamant_integral(reference, a) - flamant_integral(x, a));
}

ProfileError compare_with_strip(const std::vector<double>& x, const std::vector<double>& w,
                                double a, double p, double young_2d, double reference) {
  if (x.size() != w.size() || x.size() < 2) throw std::invalid_argument("profile needs >= 2 points");
  // measured value at |x| = D: mean of the linear interpolations at -D and +D that lie in range
  std::vector<std::size_t> order(x.size());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](auto i, auto j) { return x[i] < x[j]; });
  auto interp = [&](double xq, double& out) {
    for (std::size_t k = 1; k < order.size(); ++k) {
      const double x0 = x[order[k - 1]], x1 = x[order[k]];
      if (xq >= x0 && xq <= x1 && x1 > x0) {
        out = w[order[k - 1]] + (w[order[k]] - w[order[k - 1]]) * (xq - x0) / (x1 - x0);
        return true;
      }
    }
    return false;
  };
  double sum = 0, v = 0;
  int count = 0;
  for (double xq : {-reference, reference})
    if (interp(xq, v)) {
      sum += v;
      ++count;
    }
  if (count == 0) throw std::invalid_argument("the reference distance lies outside the profile");
  const double w_ref = sum / count;
  ProfileError e;
  double sq = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    const double elastic = strip_settlement(x[i], a, p, young_2d, reference);
    sq += (w[i] - w_ref - elastic) * (w[i] - w_ref - elastic);
    e.peak = std::max(e.peak, std::abs(elastic));
  }
  e.rms = std::sqrt(sq / static_cast<double>(x.size()));
  e.relative = e.peak > 0 ? e.rms / e.peak : 0;
  return e;
}

}  // namespace dssi::analysis

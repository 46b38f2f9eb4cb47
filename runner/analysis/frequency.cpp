#include "runner/analysis/frequency.hpp"

#include <Eigen/Dense>
#include <unsupported/Eigen/FFT>

#include <cmath>
#include <complex>
#include <numbers>
#include <stdexcept>

namespace dssi::analysis {
namespace {

std::vector<double> detrended(const Signal& s) {
  const std::size_t n = s.t.size();
  Eigen::MatrixXd a(n, 2);
  Eigen::VectorXd y(n);
  for (std::size_t i = 0; i < n; ++i) {
    a(i, 0) = 1;
    a(i, 1) = s.t[i] - s.t.front();
    y(i) = s.y[i];
  }
  const Eigen::VectorXd c = a.colPivHouseholderQr().solve(y);
  std::vector<double> out(n);
  for (std::size_t i = 0; i < n; ++i) out[i] = s.y[i] - c(0) - c(1) * (s.t[i] - s.t.front());
  return out;
}

double sample_interval(const Signal& s) {
  if (s.t.size() < 8) throw std::invalid_argument("frequency analysis needs at least 8 samples");
  return (s.t.back() - s.t.front()) / static_cast<double>(s.t.size() - 1);
}

}  // namespace

Signal window(const Signal& s, double t0, double t1) {
  Signal w;
  for (std::size_t i = 0; i < s.t.size(); ++i)
    if (s.t[i] >= t0 && s.t[i] <= t1) {
      w.t.push_back(s.t[i]);
      w.y.push_back(s.y[i]);
    }
  return w;
}

FrequencyEstimate dominant_frequency(const Signal& s) {
  const double dt = sample_interval(s);
  const std::vector<double> y = detrended(s);
  const std::size_t n = y.size();
  FrequencyEstimate out;

  // FFT: Hann window, zero-padded to 8x the next power of two for a fine grid.
  std::size_t m = 1;
  while (m < n) m <<= 1;
  m *= 8;
  std::vector<double> padded(m, 0.0);
  for (std::size_t i = 0; i < n; ++i)
    padded[i] = y[i] * 0.5 * (1 - std::cos(2 * std::numbers::pi * static_cast<double>(i) / static_cast<double>(n - 1)));
  Eigen::FFT<double> fft;
  std::vector<std::complex<double>> spec;
  fft.fwd(spec, padded);
  std::size_t k_best = 1;
  for (std::size_t k = 1; k < m / 2; ++k)
    if (std::abs(spec[k]) > std::abs(spec[k_best])) k_best = k;
  double k_peak = static_cast<double>(k_best);
  if (k_best > 1 && k_best + 1 < m / 2) {
    const double a = std::log(std::abs(spec[k_best - 1])), b = std::log(std::abs(spec[k_best])),
                 c = std::log(std::abs(spec[k_best + 1]));
    const double denom = a - 2 * b + c;
    if (denom < 0) k_peak += 0.5 * (a - c) / denom;
  }
  out.fft_hz = k_peak / (static_cast<double>(m) * dt);

  // Zero crossings (upward), linearly interpolated.
  double first = -1, last = -1;
  for (std::size_t i = 1; i < n; ++i)
    if (y[i - 1] < 0 && y[i] >= 0) {
      const double tc = s.t[i - 1] + (s.t[i] - s.t[i - 1]) * (-y[i - 1]) / (y[i] - y[i - 1]);
      if (first < 0) first = tc;
      last = tc;
      ++out.crossings;
    }
  if (out.crossings >= 2) out.zero_crossing_hz = (out.crossings - 1) / (last - first);

  // Logarithmic decrement over the maxima between crossings.
  std::vector<double> peaks;
  double current = 0;
  bool positive = false;
  for (std::size_t i = 0; i < n; ++i) {
    if (y[i] > 0) {
      positive = true;
      current = std::max(current, y[i]);
    } else if (positive) {
      peaks.push_back(current);
      current = 0;
      positive = false;
    }
  }
  if (peaks.size() >= 3) {
    // skip the first lobe (it may be cut by the window start)
    const double delta = std::log(peaks[1] / peaks.back()) / static_cast<double>(peaks.size() - 2);
    out.damping_ratio = delta / std::sqrt(4 * std::numbers::pi * std::numbers::pi + delta * delta);
  }
  return out;
}

double amplitude_at(const Signal& s, double f) {
  const std::size_t n = s.t.size();
  Eigen::MatrixXd a(n, 3);
  Eigen::VectorXd y(n);
  for (std::size_t i = 0; i < n; ++i) {
    const double ph = 2 * std::numbers::pi * f * s.t[i];
    a(i, 0) = 1;
    a(i, 1) = std::sin(ph);
    a(i, 2) = std::cos(ph);
    y(i) = s.y[i];
  }
  const Eigen::VectorXd c = a.colPivHouseholderQr().solve(y);
  return std::hypot(c(1), c(2));
}

}  // namespace dssi::analysis

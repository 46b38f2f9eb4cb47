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

namespace {

// High-pass: the signal minus its local quadratic fit over `width` samples (a Savitzky-Golay
// smoother, exact for any cubic trend). What varies slower than the window (creep under load, a
// foundation still sinking) is taken out; an oscillation with four or more periods in the window
// is nearly orthogonal to a quadratic there and passes almost unchanged. Ends: left as zero.
std::vector<double> high_passed(const std::vector<double>& y, std::size_t width) {
  const std::size_t n = y.size();
  const auto m = static_cast<long long>(width / 2);
  const double md = static_cast<double>(m);
  std::vector<double> c(static_cast<std::size_t>(2 * m + 1));
  for (long long j = -m; j <= m; ++j)
    c[static_cast<std::size_t>(j + m)] = 3 * (3 * md * md + 3 * md - 1 - 5 * static_cast<double>(j * j)) /
                                          ((4 * md * md - 1) * (2 * md + 3));
  std::vector<double> out(n, 0.0);
  for (std::size_t i = static_cast<std::size_t>(m); i + static_cast<std::size_t>(m) < n; ++i) {
    double smooth = 0;
    for (long long j = -m; j <= m; ++j) smooth += c[static_cast<std::size_t>(j + m)] * y[static_cast<std::size_t>(static_cast<long long>(i) + j)];
    out[i] = y[i] - smooth;
  }
  return out;
}

// Hann-windowed spectrum of y, zero-padded to 8x the next power of two for a fine grid.
std::vector<std::complex<double>> padded_hann_spectrum(const std::vector<double>& y) {
  const std::size_t n = y.size();
  std::size_t m = 1;
  while (m < n) m <<= 1;
  m *= 8;
  std::vector<double> padded(m, 0.0);
  for (std::size_t i = 0; i < n; ++i)
    padded[i] = y[i] * 0.5 * (1 - std::cos(2 * std::numbers::pi * static_cast<double>(i) / static_cast<double>(n - 1)));
  Eigen::FFT<double> fft;
  std::vector<std::complex<double>> spec;
  fft.fwd(spec, padded);
  return spec;
}

// Bin k refined by the parabola through the log-magnitudes of bins k - 1, k, k + 1.
double refined_peak(const std::vector<std::complex<double>>& spec, std::size_t k) {
  double k_peak = static_cast<double>(k);
  const double a = std::log(std::abs(spec[k - 1])), b = std::log(std::abs(spec[k])), c = std::log(std::abs(spec[k + 1]));
  const double denom = a - 2 * b + c;
  if (denom < 0) k_peak += 0.5 * (a - c) / denom;
  return k_peak;
}

}  // namespace

FrequencyEstimate dominant_frequency(const Signal& s, double min_frequency) {
  const double dt = sample_interval(s);
  std::vector<double> y = detrended(s);
  // the crossings and the decrement read only where the high-pass window is whole (its one-sided
  // ends follow a curved trend poorly)
  std::size_t lo = 0, hi = y.size();
  if (min_frequency > 0) {
    const auto width = static_cast<std::size_t>(std::llround(1.0 / (min_frequency * dt)));
    const std::vector<double> hp = high_passed(y, width);
    if (2 * (width / 2) + 8 < y.size()) lo = width / 2, hi = y.size() - width / 2;
    y = hp;
  }
  FrequencyEstimate out;

  // FFT peak above min_frequency
  const std::vector<std::complex<double>> spec = padded_hann_spectrum(y);
  const std::size_t m = spec.size();
  const auto k_min = std::max<std::size_t>(1, static_cast<std::size_t>(min_frequency * static_cast<double>(m) * dt));
  std::size_t k_best = k_min;
  for (std::size_t k = k_min; k < m / 2; ++k)
    if (std::abs(spec[k]) > std::abs(spec[k_best])) k_best = k;
  const double k_peak = k_best > k_min && k_best + 1 < m / 2 ? refined_peak(spec, k_best) : static_cast<double>(k_best);
  out.fft_hz = k_peak / (static_cast<double>(m) * dt);

  // Zero crossings (upward), linearly interpolated.
  double first = -1, last = -1;
  for (std::size_t i = lo + 1; i < hi; ++i)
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
  for (std::size_t i = lo; i < hi; ++i) {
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

namespace {

struct SineFit {
  double a = 0, b = 0, residual = 0;  // y ~ ... + a sin(2 pi f (t - t0)) + b cos(...)
  std::vector<double> rest;           // y minus the fit
};

// Least squares of y on: a quadratic trend, a sinusoid at f, and (f_free > 0) a sinusoid at
// f_free whose sine and cosine amplitudes are quadratics in time, the free vibration a sudden
// load leaves behind, decaying (or beating against a slightly wrong f_free) within the window.
SineFit fit_response(const Signal& s, double f, double t0, double f_free) {
  const std::size_t n = s.t.size();
  const double mid = 0.5 * (s.t.front() + s.t.back()), half = 0.5 * (s.t.back() - s.t.front());
  const int cols = f_free > 0 ? 11 : 5;
  Eigen::MatrixXd a(n, cols);
  Eigen::VectorXd y(n);
  for (std::size_t i = 0; i < n; ++i) {
    const double tau = half > 0 ? (s.t[i] - mid) / half : 0.0;  // in [-1, 1]: a well-conditioned basis
    const double ph = 2 * std::numbers::pi * f * (s.t[i] - t0);
    a(i, 0) = 1;
    a(i, 1) = tau;
    a(i, 2) = tau * tau;
    a(i, 3) = std::sin(ph);
    a(i, 4) = std::cos(ph);
    if (f_free > 0) {
      const double q = 2 * std::numbers::pi * f_free * (s.t[i] - t0);
      const double sq = std::sin(q), cq = std::cos(q);
      a(i, 5) = sq, a(i, 6) = tau * sq, a(i, 7) = tau * tau * sq;
      a(i, 8) = cq, a(i, 9) = tau * cq, a(i, 10) = tau * tau * cq;
    }
    y(i) = s.y[i];
  }
  const Eigen::VectorXd c = a.colPivHouseholderQr().solve(y);
  const Eigen::VectorXd r = y - a * c;
  return {c(3), c(4), r.squaredNorm(), std::vector<double>(r.data(), r.data() + r.size())};
}

// The strongest component of a residual away from f_force (more than 2 / T from it): Hann
// window, 8x zero padding, the peak bin refined by a parabola through the log-magnitudes.
double strongest_other_frequency(const std::vector<double>& y, double dt, double f_force, double span) {
  const std::vector<std::complex<double>> spec = padded_hann_spectrum(y);
  const std::size_t m = spec.size();
  const double bin = 1 / (static_cast<double>(m) * dt);
  std::size_t best = 0;
  for (std::size_t k = 1; k + 1 < m / 2; ++k) {
    if (std::abs(static_cast<double>(k) * bin - f_force) <= 2 / span) continue;
    if (best == 0 || std::abs(spec[k]) > std::abs(spec[best])) best = k;
  }
  return best == 0 ? 0 : refined_peak(spec, best) * bin;
}

}  // namespace

SteadyResponse steady_response(const Signal& s, double f_force, double t0) {
  if (s.t.size() < 16) throw std::invalid_argument("steady-response analysis needs at least 16 samples");
  const double span = s.t.back() - s.t.front();
  const double dt = span / static_cast<double>(s.t.size() - 1);
  SteadyResponse out;
  // The free vibration left in the window leaks into a fit at f_force by about
  // B / (pi T |f_free - f_force|) of its amplitude B (a 2.7 % of B at study 6's 8 Hz against
  // 1.92 Hz over 2 s): taking it into the model removes that, where it lies more than 2 / T
  // from the force (closer, the two cannot be told apart within the window anyway).
  out.free_frequency = strongest_other_frequency(fit_response(s, f_force, t0, 0).rest, dt, f_force, span);
  const SineFit at_force = fit_response(s, f_force, t0, out.free_frequency);
  out.amplitude = std::hypot(at_force.a, at_force.b);
  // A sin(x + phase) = A cos(phase) sin(x) + A sin(phase) cos(x)
  out.phase_deg = std::atan2(at_force.b, at_force.a) * 180 / std::numbers::pi;
  // Golden-section search of the residual over f_force +- 1 / T: within one resolution the
  // residual of a single sinusoid has one minimum (its main lobe).
  const auto residual = [&](double f) { return fit_response(s, f, t0, out.free_frequency).residual; };
  double lo = std::max(0.5 * f_force, f_force - 1 / span), hi = f_force + 1 / span;
  const double g = 0.5 * (std::sqrt(5.0) - 1);
  double x1 = hi - g * (hi - lo), x2 = lo + g * (hi - lo);
  double r1 = residual(x1), r2 = residual(x2);
  while (hi - lo > 1e-10 * f_force) {
    if (r1 < r2) {
      hi = x2, x2 = x1, r2 = r1;
      x1 = hi - g * (hi - lo);
      r1 = residual(x1);
    } else {
      lo = x1, x1 = x2, r1 = r2;
      x2 = lo + g * (hi - lo);
      r2 = residual(x2);
    }
  }
  out.frequency = 0.5 * (lo + hi);
  return out;
}

}  // namespace dssi::analysis

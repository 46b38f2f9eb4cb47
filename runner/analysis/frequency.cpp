#include "runner/analysis/frequency.hpp"

#include <Eigen/Dense>
#include <Eigen/SparseCholesky>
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

// the trend's knot spacing in periods of min_frequency (frequency.hpp: what it passes and removes)
constexpr double kKnotSpacingInMinPeriods = 0.4;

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

// The cubic B-spline basis function of uniform knots on [0, 4), at u in knot spacings from its
// first knot.
double cubic_bspline(double u) {
  if (u < 0 || u >= 4) return 0;
  if (u < 1) return u * u * u / 6;
  if (u < 2) return (-3 * u * u * u + 12 * u * u - 12 * u + 4) / 6;
  if (u < 3) return (3 * u * u * u - 24 * u * u + 60 * u - 44) / 6;
  return (4 - u) * (4 - u) * (4 - u) / 6;
}

// A ringing whose sine and cosine amplitudes are quadratic in time, as least-squares columns: its
// 6 basis functions at time t, phase 2 pi f (t - t0), tau = t's place in the window on [-1, 1].
void quadratic_amplitude_ringing(double f, double t, double t0, double tau, double out[6]) {
  const double ph = 2 * std::numbers::pi * f * (t - t0), sn = std::sin(ph), cs = std::cos(ph);
  out[0] = sn, out[1] = tau * sn, out[2] = tau * tau * sn;
  out[3] = cs, out[4] = tau * cs, out[5] = tau * tau * cs;
}

// The least-squares cubic spline of s with uniform knots `spacing` apart from s.t.front(). With
// f_oscillation > 0 it is fitted jointly with an oscillation at that frequency whose sine and
// cosine amplitudes are quadratic in time (a ringing that decays): the trend then does not take
// a part of the oscillation, as a spline alone does where the oscillation is within a few knot
// spacings of its Nyquist, 1 / (2 spacing). Normal equations, sparse: the B-spline basis is
// well conditioned, each sample touches 4 of its functions, and a long record's thousands of
// knots stay a band plus the oscillation's 6 columns.
std::vector<double> spline_trend(const Signal& s, double spacing, double f_oscillation) {
  const std::size_t n = s.t.size();
  const double t0 = s.t.front(), mid = 0.5 * (s.t.front() + s.t.back()), half = 0.5 * (s.t.back() - s.t.front());
  const auto intervals = std::max<std::size_t>(1, static_cast<std::size_t>(std::ceil((s.t.back() - t0) / spacing)));
  const std::size_t k = intervals + 3;  // basis j starts at knot t0 + (j - 3) spacing
  const std::size_t extra = f_oscillation > 0 ? 6 : 0;
  // sample i's non-zero columns: the 4 basis functions j0 .. j0 + 3, then the oscillation's 6
  auto row = [&](std::size_t i, std::size_t idx[10], double v[10]) {
    const double x = (s.t[i] - t0) / spacing;
    const std::size_t j0 = std::min(static_cast<std::size_t>(std::max(0.0, std::floor(x))), intervals - 1);
    for (std::size_t a = 0; a < 4; ++a) idx[a] = j0 + a, v[a] = cubic_bspline(x - static_cast<double>(j0 + a) + 3);
    if (extra == 0) return std::size_t{4};
    const double tau = half > 0 ? (s.t[i] - mid) / half : 0.0;
    quadratic_amplitude_ringing(f_oscillation, s.t[i], t0, tau, v + 4);
    for (std::size_t a = 0; a < 6; ++a) idx[4 + a] = k + a;
    return std::size_t{10};
  };
  std::vector<Eigen::Triplet<double>> entries;
  entries.reserve(n * (extra ? 100 : 16));
  Eigen::VectorXd aty = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(k + extra));
  std::size_t idx[10];
  double v[10];
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t m = row(i, idx, v);
    for (std::size_t a = 0; a < m; ++a) {
      aty(static_cast<Eigen::Index>(idx[a])) += v[a] * s.y[i];
      for (std::size_t c = 0; c < m; ++c)
        entries.emplace_back(static_cast<Eigen::Index>(idx[a]), static_cast<Eigen::Index>(idx[c]), v[a] * v[c]);
    }
  }
  Eigen::SparseMatrix<double> ata(static_cast<Eigen::Index>(k + extra), static_cast<Eigen::Index>(k + extra));
  ata.setFromTriplets(entries.begin(), entries.end());  // duplicates are summed
  const Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> ldlt(ata);
  if (ldlt.info() != Eigen::Success) throw std::invalid_argument("frequency analysis: the trend fit is singular");
  const Eigen::VectorXd coef = ldlt.solve(aty);
  std::vector<double> trend(n);
  for (std::size_t i = 0; i < n; ++i) {
    row(i, idx, v);
    double sum = 0;
    for (std::size_t a = 0; a < 4; ++a) sum += coef(static_cast<Eigen::Index>(idx[a])) * v[a];
    trend[i] = sum;
  }
  return trend;
}

}  // namespace

// A spline follows what varies slower than about 1 / (2 spacing): a creep, and also the sudden
// slips of a loaded granular bed (a smooth step over 0.1-0.15 s), which a single quadratic over
// a window as wide as 1 / min_frequency cannot follow and whose leakage outweighed the ringing
// in the spectrum (docs/physics.md, "Reading a natural frequency off a loaded bed").
std::vector<double> spline_high_passed(const Signal& s, double spacing) {
  std::vector<double> out = spline_trend(s, spacing, 0);
  for (std::size_t i = 0; i < out.size(); ++i) out[i] = s.y[i] - out[i];
  return out;
}

namespace {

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
  // content below min_frequency is taken out by a spline trend whose knots are 0.4 / min_frequency
  // apart (frequency.hpp)
  const double spacing = min_frequency > 0 ? kKnotSpacingInMinPeriods / min_frequency : 0;
  std::vector<double> y = min_frequency > 0 ? spline_high_passed(s, spacing) : detrended(s);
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

  // The crossings and the decrement read the signal about a trend fitted jointly with a ringing
  // at the FFT's frequency, and only from two knot spacings in from each end, where the spline
  // has fewer samples to hold it.
  std::size_t lo = 0, hi = y.size();
  if (min_frequency > 0) {
    const std::vector<double> trend = spline_trend(s, spacing, out.fft_hz);
    for (std::size_t i = 0; i < y.size(); ++i) y[i] = s.y[i] - trend[i];
    if (s.t.back() - s.t.front() > 6 * spacing) {
      while (s.t[lo] < s.t.front() + 2 * spacing) ++lo;
      while (s.t[hi - 1] > s.t.back() - 2 * spacing) --hi;
    }
  }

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
      double w[6];
      quadratic_amplitude_ringing(f_free, s.t[i], t0, tau, w);
      for (int c = 0; c < 6; ++c) a(i, 5 + c) = w[c];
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
  // only a peak of its own: just outside 2 / T the forced peak's main lobe is still falling, and
  // a parabola through its edge put a free vibration next to the force
  std::size_t best = 0;
  for (std::size_t k = 1; k + 1 < m / 2; ++k) {
    if (std::abs(static_cast<double>(k) * bin - f_force) <= 2 / span) continue;
    const double here = std::abs(spec[k]);
    if (here < std::abs(spec[k - 1]) || here < std::abs(spec[k + 1])) continue;
    if (best == 0 || here > std::abs(spec[best])) best = k;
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

// A bonded (tension-compression) pair: a harmonic oscillator of the gap, the cleanest check of
// the leapfrog scheme itself.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include "scene_builder.hpp"

using namespace dssi;

namespace {

struct Pair {
  double k, m_eff, omega;
};

// Two equal bonded disks, touching, pushed apart at relative speed v0 (no gravity, no damping).
World bonded_pair(double omega_dt, double c_n = 0.0) {
  const double r = 0.01, k = 1e6;
  test::MaterialSpec spec;
  spec.k_n = k;
  spec.c_n = c_n;
  spec.bonded = true;
  const double m_eff = test::disk_mass(r, 2500) / 2;
  Scene s = test::empty_scene(omega_dt / std::sqrt(k / m_eff), {test::material(spec)});
  auto a = test::disk(s, 0, 0, r), b = test::disk(s, 2 * r, 0, r);
  a.vx = -0.5;
  b.vx = 0.5;
  s.particles.add(a);
  s.particles.add(b);
  return World(std::move(s));
}

double gap(const World& w) {
  const auto& p = w.particles();
  return p.x[1] - p.x[0] - p.radius[0] - p.radius[1];
}

}  // namespace

TEST_CASE("bonded pair oscillates at the leapfrog frequency of sqrt(k_n / m_eff) - in tension and compression") {
  const double omega_dt = 0.05;
  World w = bonded_pair(omega_dt);
  REQUIRE(w.bonds().size() == 1);
  const double h = w.dt(), k = 1e6, m_eff = test::disk_mass(0.01, 2500) / 2;
  const double omega = std::sqrt(k / m_eff);
  std::vector<double> up_crossings;  // gap crossing zero upwards, linearly interpolated
  double g_prev = gap(w), g_min = 0, g_max = 0;
  for (int n = 0; n < 20000; ++n) {
    w.step();
    const double g = gap(w);
    g_min = std::min(g_min, g);
    g_max = std::max(g_max, g);
    if (g_prev < 0 && g >= 0) up_crossings.push_back(w.time() - h * g / (g - g_prev));
    g_prev = g;
  }
  REQUIRE(up_crossings.size() > 10);
  const double period = (up_crossings.back() - up_crossings.front()) /
                        static_cast<double>(up_crossings.size() - 1);
  // Leapfrog on a linear spring: Omega = (2 / h) asin(omega h / 2) (verification note 4). The
  // interpolated zero crossings err by O((omega h)^3 / omega) each, far below the difference
  // between Omega and omega, (omega h)^2 / 24 = 1e-4 relative.
  const double Omega = 2 / h * std::asin(omega * h / 2);
  CHECK(2 * std::numbers::pi / period == doctest::Approx(Omega).epsilon(1e-5));
  CHECK(std::abs(2 * std::numbers::pi / period - omega) > 5e-5 * omega);
  // Acts in tension (gap > 0) and compression (gap < 0) with equal amplitude v0 / omega.
  CHECK(g_max == doctest::Approx(1.0 / Omega).epsilon(2e-3));
  CHECK(-g_min == doctest::Approx(1.0 / Omega).epsilon(2e-3));
}

TEST_CASE("undamped bonded pair: no energy drift - and the energy error shrinks as dt^2") {
  const double k = 1e6, m_eff = test::disk_mass(0.01, 2500) / 2;
  std::vector<double> errors;
  for (double omega_dt : {0.1, 0.05}) {
    World w = bonded_pair(omega_dt);
    double e0 = -1, max_dev = 0, inv_min = 1e300, inv_max = -1e300;
    double v_prev = w.particles().vx[1] - w.particles().vx[0];  // v_{-1/2}
    for (int n = 0; n < 40000; ++n) {
      const double du = -gap(w);  // x_n
      w.step();
      const double v_next = w.particles().vx[1] - w.particles().vx[0];  // v_{n+1/2}
      const double v_sync = 0.5 * (v_prev + v_next);
      const double energy = 0.5 * m_eff * v_sync * v_sync + 0.5 * k * du * du;
      if (e0 < 0) e0 = energy;
      max_dev = std::max(max_dev, std::abs(energy - e0) / e0);
      // leapfrog's exact invariant for a linear spring: 1/2 m v_{n+1/2}^2 + 1/2 k x_n x_{n+1}
      const double inv = 0.5 * m_eff * v_next * v_next + 0.5 * k * du * (-gap(w));
      inv_min = std::min(inv_min, inv);
      inv_max = std::max(inv_max, inv);
      v_prev = v_next;
    }
    CAPTURE(omega_dt);
    // The synchronised energy oscillates within (omega h)^2 / (4 - (omega h)^2) of its start
    // (closed form of the leapfrog map) ...
    CHECK(max_dev <= omega_dt * omega_dt / (4 - omega_dt * omega_dt) * (1 + 1e-6));
    // ... and the discrete invariant does not drift beyond rounding over ~640 periods.
    CHECK((inv_max - inv_min) / e0 < 1e-10);
    errors.push_back(max_dev);
  }
  // halving dt divides the energy error by 4
  CHECK(errors[0] / errors[1] == doctest::Approx(4.0).epsilon(0.01));
}

TEST_CASE("damped bonded pair loses energy monotonically") {
  // With a dashpot every cycle dissipates: the gap amplitude decays as exp(-zeta omega t).
  const double k = 1e6, m_eff = test::disk_mass(0.01, 2500) / 2, zeta = 0.05;
  World w = bonded_pair(0.02, test::damping_for(zeta, k, m_eff));
  const double omega = std::sqrt(k / m_eff);
  double peak = 0;
  std::vector<std::pair<double, double>> peaks;  // (time, max gap) per tension half-cycle
  for (int n = 0; n < 30000; ++n) {
    w.step();
    const double g = gap(w);
    if (g > peak) peak = g;
    if (g < 0 && peak > 0) {
      peaks.emplace_back(w.time(), peak);
      peak = 0;
    }
  }
  REQUIRE(peaks.size() > 5);
  for (std::size_t i = 1; i < peaks.size(); ++i) CHECK(peaks[i].second < peaks[i - 1].second);
  // logarithmic decrement over the recorded peaks: zeta omega per unit time (O(omega dt) error)
  const double rate = std::log(peaks.front().second / peaks.back().second) /
                      (peaks.back().first - peaks.front().first);
  CHECK(rate == doctest::Approx(zeta * omega).epsilon(0.03));
}

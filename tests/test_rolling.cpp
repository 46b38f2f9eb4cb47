// Rolling resistance (seed paper eq. 8, verification note 8) for a disk on a flat floor: a fixed
// disk of radius 1e5 m, so R* = r R / (r + R) = r (1 - 1e-7) and the floor is level to 1e-5 rad
// over the distances rolled here.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "runner/analysis/line_fit.hpp"
#include "scene_builder.hpp"

using namespace dssi;

namespace {

constexpr double kR = 0.01, kFloor = 1e5, kG = 9.81, kMuR = 0.1, kDt = 1e-5;

struct Setup {
  test::RollingModel model = test::RollingModel::constant;
  double mu_t = 0.5, tilt = 0.0, v0 = 0.0;
};

// A disk resting on the floor at its static overlap, gravity tilted by `tilt` (the incline).
World floor_scene(const Setup& u) {
  const double m = test::disk_mass(kR, 2500);
  const test::MaterialSpec spec = test::floor_contact(m, u.mu_t, kMuR, u.model);
  Scene s = test::empty_scene(kDt, {test::material(spec)});
  s.gravity = {kG * std::sin(u.tilt), -kG * std::cos(u.tilt)};
  s.particles.add(test::disk(s, 0, -kFloor, kFloor, 0, true));
  auto d = test::disk(s, 0, kR - m * kG * std::cos(u.tilt) / spec.k_n, kR);
  d.vx = u.v0;
  d.omega = -u.v0 / kR;  // rolling without slip
  s.particles.add(d);
  return World(std::move(s));
}

double r_eff() { return kR * kFloor / (kR + kFloor); }

}  // namespace

TEST_CASE("constant rolling torque decelerates a rolling disk at (2/3) mu_r g R*/r") {
  // a = M_r / (m r + I / r) with M_r = mu_r R* m g and I = m r^2 / 2
  const double a = 2.0 / 3.0 * kMuR * kG * r_eff() / kR;
  for (auto model : {test::RollingModel::constant, test::RollingModel::epsd}) {
    CAPTURE(static_cast<int>(model));
    const double v0 = 0.5, t_stop = v0 / a;
    World w = floor_scene({model, 0.5, 0.0, v0});
    std::vector<double> ts, vs;
    while (w.time() < 0.8 * t_stop) {
      w.step();
      if (w.time() > 0.1 * t_stop) {  // the tangential spring has settled (zeta 0.3, ~1 ms)
        ts.push_back(w.time());
        vs.push_back(w.particles().vx[1]);
      }
    }
    // No transient is left in the window, and the floor's tilt is < 1e-5 rad: 1e-4 relative.
    CHECK(-analysis::least_squares_slope(ts, vs) == doctest::Approx(a).epsilon(1e-4));
  }
}

TEST_CASE("at rest: EPSD comes to rest - the constant torque chatters within M_r dt / I") {
  // Type A flips its full moment each time omega changes sign: a limit cycle of amplitude about
  // M_r dt / I that never decays. Type C (EPSD) holds the residual moment in its spring and its
  // dashpot removes the rocking, so |omega| keeps falling (rate ~ 40/s here: the rolling mode
  // carries the inertia I + m r^2, which lowers its damping ratio to ~0.17).
  const double m = test::disk_mass(kR, 2500), inertia = 0.5 * m * kR * kR;
  const double chatter = kMuR * r_eff() * m * kG * kDt / inertia;  // M_r dt / I
  auto window_max = [](World& w, int steps) {
    double w_max = 0;
    for (int n = 0; n < steps; ++n) {
      w.step();
      w_max = std::max(w_max, std::abs(w.particles().omega[1]));
    }
    return w_max;
  };
  for (auto model : {test::RollingModel::constant, test::RollingModel::epsd}) {
    CAPTURE(static_cast<int>(model));
    World w = floor_scene({model, 0.5, 0.0, 0.05});  // stops after about 80 ms
    w.run(static_cast<std::uint64_t>(0.3 / kDt));
    const double first = window_max(w, 5000), second = window_max(w, 5000);
    if (model == test::RollingModel::epsd) {
      CHECK(first < 1e-2 * chatter);
      CHECK(second < 0.5 * first);  // still decaying
    } else {
      CHECK(first <= 2 * chatter);
      CHECK(second > 0.5 * first);  // the limit cycle does not decay
    }
  }
}

TEST_CASE("disk on an incline stays or rolls as tan(theta) against min(mu_t - mu_r R*/r)") {
  const double threshold = kMuR * r_eff() / kR;  // 0.1, below mu_t = 0.5
  SUBCASE("EPSD holds below the threshold") {
    World w = floor_scene({test::RollingModel::epsd, 0.5, std::atan(0.8 * threshold), 0.0});
    w.run(50000);
    const double x_half = w.particles().x[1];
    w.run(50000);
    CHECK(std::abs(w.particles().x[1] - x_half) < 1e-9);
  }
  SUBCASE("both models roll above it, at a = (2/3) g (sin - mu_r R*/r cos)") {
    const double tilt = std::atan(1.2 * threshold);
    const double a = 2.0 / 3.0 * kG * (std::sin(tilt) - threshold * std::cos(tilt));
    for (auto model : {test::RollingModel::constant, test::RollingModel::epsd}) {
      CAPTURE(static_cast<int>(model));
      World w = floor_scene({model, 0.5, tilt, 0.0});
      std::vector<double> ts, vs;
      for (int n = 0; n < 40000; ++n) {
        w.step();
        if (n > 10000) {
          ts.push_back(w.time());
          vs.push_back(w.particles().vx[1]);
        }
      }
      CHECK(analysis::least_squares_slope(ts, vs) == doctest::Approx(a).epsilon(1e-3));
    }
  }
  SUBCASE("sliding friction below the rolling threshold: slides above tan(theta) = mu_t") {
    const double mu_t = 0.05;  // < mu_r R*/r
    World stays = floor_scene({test::RollingModel::epsd, mu_t, std::atan(0.8 * mu_t), 0.0});
    World slides = floor_scene({test::RollingModel::epsd, mu_t, std::atan(1.4 * mu_t), 0.0});
    stays.run(20000);
    slides.run(20000);
    const double x_stays = stays.particles().x[1], x_slides = slides.particles().x[1];
    stays.run(20000);
    slides.run(20000);
    CHECK(std::abs(stays.particles().x[1] - x_stays) < 1e-9);
    // sliding: a = g (sin - mu_t cos) at least, while the contact slips
    const double tilt = std::atan(1.4 * mu_t);
    // v(t) >= a_min t from rest, so x(0.4) - x(0.2) >= a_min (0.4^2 - 0.2^2) / 2
    const double a_min = kG * (std::sin(tilt) - mu_t * std::cos(tilt));
    CHECK(slides.particles().x[1] - x_slides >= 0.5 * a_min * (0.16 - 0.04));
  }
}

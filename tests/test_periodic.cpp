// Periodic cells against what they must reproduce: the hexagonal lattice's elastic constants
// (verification note 5) at every cell size, the stress servo's error recurrence derived from
// the lattice's stiffness, a pair across a seam exactly as inside the cell, wraps that leave the
// branch vectors as they were, and bit-identity over thread counts.
#include <doctest/doctest.h>

#include <cmath>
#include <random>
#include <vector>

#include "runner/analysis/elastic.hpp"
#include "scene_builder.hpp"

using namespace dssi;

namespace {

constexpr double kR = 0.005, kD = 2 * kR;
const double kRowPitch = std::sqrt(3.0) / 2 * kD;

// A hexagonal lattice of equal touching disks filling a cell of cols x rows (rows even, so that
// the lattice is periodic), the cell [0, cols d) x [0, rows pitch).
Scene hex_cell(int cols, int rows, const test::MaterialSpec& spec, double spacing = kD) {
  Scene s = test::empty_scene(5e-5, {test::material(spec)});
  for (int row = 0; row < rows; ++row)
    for (int col = 0; col < cols; ++col)
      s.particles.add(test::disk(s, (0.25 + col + 0.5 * (row % 2)) * spacing, (row + 0.5) * kRowPitch * spacing / kD, kR));
  s.periodic.periodic[0] = s.periodic.periodic[1] = true;
  s.periodic.upper[0] = cols * spacing;
  s.periodic.upper[1] = rows * kRowPitch * spacing / kD;
  return s;
}

test::MaterialSpec bonded_lattice(double kt_ratio, bool damped) {
  test::MaterialSpec spec;
  spec.k_n = 1e6;
  spec.k_t = kt_ratio * spec.k_n;
  spec.mu_t = 0.5;
  spec.bonded = true;
  if (damped) {
    spec.c_n = 300;
    spec.c_t = 150;
  }
  return spec;
}

// rate for t < t_end, then 0
TimeFunction rate_until(double rate, double t_end, double dt) {
  TimeFunction f = TimeFunction::constant(rate);
  TimeTerm off{TimeTerm::Kind::ramp};
  off.t0 = t_end;
  off.t1 = t_end + dt;
  off.value = -rate;
  f.terms.push_back(off);
  return f;
}

struct Stress {
  double xx, yy, strain_y;
};

// Strains a lattice cell along y by `strain` with x held, then holds it; returns the stress
// (the change from the start's, for a pre-compressed lattice: spacing < d).
Stress strained_lattice(int cols, int rows, const test::MaterialSpec& spec, double strain, double spacing = kD) {
  Scene s = hex_cell(cols, rows, spec, spacing);
  const int ramp_steps = 200;
  const double rate = strain / (ramp_steps * s.dt);
  s.periodic.control[1].kind = CellAxisControl::Kind::strain_rate;
  s.periodic.control[1].strain_rate = rate_until(rate, ramp_steps * s.dt, s.dt);
  World w(std::move(s));
  if (spec.bonded) REQUIRE(w.bonds().size() == static_cast<std::size_t>(3 * cols * rows));  // seams included
  w.step();
  const double xx0 = w.cell().stress[0], yy0 = w.cell().stress[3];
  w.run(ramp_steps + 200);  // held: the dashpots' share of the stress is gone
  return {w.cell().stress[0] - xx0, w.cell().stress[3] - yy0, w.cell().strain(1)};
}

}  // namespace

TEST_CASE("a hexagonal lattice in a periodic cell has the lattice's E and nu at every size") {
  // Affine deformation is exact for a centrosymmetric lattice, so a cell of any size must give
  // the formulas; what is left is the strain's own nonlinearity, O(|strain|) relative (the
  // branch lengths and directions change by that much), bounded here by 5 |strain|.
  const double strain = -1e-4, tol = 5 * std::abs(strain);
  for (double kt_ratio : {0.25, 0.5}) {
    const double k_n = 1e6, k_t = kt_ratio * k_n;
    const double nu_hex = analysis::hexagonal_poisson(k_n, k_t), e_hex = analysis::hexagonal_young(k_n, k_t, 1.0);
    for (int n : {6, 12}) {
      CAPTURE(kt_ratio);
      CAPTURE(n);
      const Stress st = strained_lattice(n, n, bonded_lattice(kt_ratio, true), strain);
      CHECK(st.strain_y == doctest::Approx(strain).epsilon(1e-2));
      // x held: sigma_xx = C12 e_yy, sigma_yy = C11 e_yy (compression positive, e extension)
      const double c11 = -st.yy / st.strain_y, c12 = -st.xx / st.strain_y;
      const double nu = c12 / c11, young = c11 * (1 - nu * nu);
      CHECK(nu == doctest::Approx(nu_hex).epsilon(tol));
      CHECK(young == doctest::Approx(e_hex).epsilon(tol));
    }
  }
}

TEST_CASE("a pre-compressed frictional lattice in a periodic cell has the lattice's E and nu") {
  // Compression-only contacts, overlapped by 1e-5 d, strained by -1e-6 (they all stay closed and
  // stick): the tangential springs load only through the cell's streaming velocity. The
  // prestress f0 = k_n delta adds a geometric stiffness -f0 / d across each contact, a share
  // f0 / (k_t d) = (k_n / k_t) delta / d of the tangential one: 4e-5 here, bounded by 4 times it
  // with the strain's own 5 |strain|.
  const double strain = -1e-6, overlap = 1e-5, kt_ratio = 0.25;
  test::MaterialSpec spec;
  spec.k_n = 1e6;
  spec.k_t = kt_ratio * spec.k_n;
  spec.c_n = 300;
  spec.c_t = 150;
  spec.mu_t = 0.5;
  const double tol = 5 * std::abs(strain) + 4 * overlap / kt_ratio;
  const Stress st = strained_lattice(12, 12, spec, strain, (1 - overlap) * kD);
  const double c11 = -st.yy / st.strain_y, c12 = -st.xx / st.strain_y;
  const double nu = c12 / c11, young = c11 * (1 - nu * nu);
  CHECK(nu == doctest::Approx(analysis::hexagonal_poisson(spec.k_n, spec.k_t)).epsilon(tol));
  CHECK(young == doctest::Approx(analysis::hexagonal_young(spec.k_n, spec.k_t, 1.0)).epsilon(tol));
}

TEST_CASE("a stress servo closes its error as its gain derivation predicts") {
  // The servo's K = (1/V) sum k_n d^2 n_x^4 is 9 k_n / (4 sqrt 3) for the lattice; an isotropic
  // strain (no tangential motion) stiffens sigma_xx by C11 + C12 = sqrt(3) k_n = (4/3) K, so the
  // isotropic error obeys e_{n+1} = (1 - 4 alpha / 3) e_n + (4/3) beta e_{n-1}, beta =
  // alpha C / (K dt + C) with C the dashpots' share (zero undamped), up to O(strain) terms: the
  // cell's largest strain is target / (C11 + C12), and the bound is 5 times it, as for the
  // lattice's constants.
  for (bool damped : {false, true}) {
    CAPTURE(damped);
    Scene s = hex_cell(8, 8, bonded_lattice(0.25, damped));
    const double target = 2e3, alpha = 0.5;
    for (int a = 0; a < 2; ++a) {
      CellAxisControl& c = s.periodic.control[a];
      c.kind = CellAxisControl::Kind::stress;
      c.target = TimeFunction::constant(target);
      c.max_strain_rate = 1e3;
      c.alpha = alpha;
    }
    const double dt = s.dt, k_n = 1e6, c_n = damped ? 300.0 : 0.0;
    const double k_servo = 9 * k_n / (4 * std::sqrt(3.0)), c_servo = 9 * c_n / (4 * std::sqrt(3.0));
    const double beta = alpha * c_servo / (k_servo * dt + c_servo);
    const double tol = 5 * target / (std::sqrt(3.0) * k_n);
    World w(std::move(s));
    std::vector<double> e;
    for (int n = 0; n < 12; ++n) {
      w.step();
      e.push_back(w.cell().stress[0] - target);
      CHECK(w.cell().stress[3] - target == doctest::Approx(e.back()).epsilon(tol));  // isotropic
      CHECK(w.cell().response[0] == doctest::Approx(k_servo * dt + c_servo).epsilon(tol));
    }
    // the first step starts from rest: no strain rate before it, so no e_{-1} term
    for (std::size_t n = 0; n + 1 < e.size(); ++n) {
      const double before = n == 0 ? 0.0 : e[n - 1];
      const double predicted = (1 - 4 * alpha / 3) * e[n] + 4.0 / 3 * beta * before;
      CAPTURE(n);
      CHECK(std::abs(e[n + 1] - predicted) <= tol * (std::abs(e[n]) + std::abs(before)) + 1e-9 * target);
    }
    // within its time constant: the undamped servo's error falls by 3 per step
    if (!damped) CHECK(std::abs(e.back()) < std::abs(e[0]) * std::pow(1.0 / 3 + tol, 11.0));
  }
}

namespace {

// Two disks meeting obliquely with spins (friction, EPSD rolling, dashpots), placed at (x, y)
// and (x + 0.9 d cos a, y + 0.9 d sin a) in a 0.1 m cell; returns both disks' velocities and
// spins after the contact, and the positions of the second relative to the first.
std::vector<double> oblique_pair(double x, double y, bool deforming) {
  Scene s = test::empty_scene(2e-5, {test::material(test::oblique_contact_soil())});
  s.periodic.periodic[0] = s.periodic.periodic[1] = true;
  s.periodic.upper[0] = s.periodic.upper[1] = 0.1;
  if (deforming) {
    s.periodic.control[0].kind = s.periodic.control[1].kind = CellAxisControl::Kind::strain_rate;
    s.periodic.control[0].strain_rate = TimeFunction::constant(-0.5);
    s.periodic.control[1].strain_rate = TimeFunction::constant(0.3);
  }
  const double angle = 0.6;
  auto a = test::disk(s, x, y, kR);
  auto b = test::disk(s, std::fmod(x + 1.1 * kD * std::cos(angle), 0.1), std::fmod(y + 1.1 * kD * std::sin(angle), 0.1), kR);
  a.vx = 0.2, a.vy = 0.05, a.omega = 30;
  b.vx = -0.1, b.vy = -0.15, b.omega = -10;
  s.particles.add(a);
  s.particles.add(b);
  World w(std::move(s));
  w.run(1500);
  const Particles& p = w.particles();
  const CellState& c = w.cell();
  double dx = p.x[1] - p.x[0], dy = p.y[1] - p.y[0];
  dx -= c.length[0] * std::nearbyint(dx / c.length[0]);
  dy -= c.length[1] * std::nearbyint(dy / c.length[1]);
  return {p.vx[0], p.vy[0], p.omega[0], p.vx[1], p.vy[1], p.omega[1], dx, dy};
}

}  // namespace

TEST_CASE("two disks across a periodic seam interact as inside the cell") {
  for (bool deforming : {false, true}) {
    CAPTURE(deforming);
    const std::vector<double> inside = oblique_pair(0.04, 0.045, deforming);
    REQUIRE(std::abs(inside[0] - 0.2) > 1e-3);  // they met
    // across the x seam, the y seam, and the corner where both meet; the same pair, shifted: the
    // only difference is the rounding of the shifted coordinates (|x| ~ 0.1 m, so ~1e-17 m),
    // grown through one contact by at most its stiffness ratio: 1e-9 of each value bounds it
    const double shifts[3][2] = {{0.055, 0.0}, {0.0, 0.05}, {0.055, 0.05}};
    for (const auto& sh : shifts) {
      CAPTURE(sh[0]);
      CAPTURE(sh[1]);
      const std::vector<double> seam = oblique_pair(0.04 + sh[0], 0.045 + sh[1], deforming);
      for (std::size_t k = 0; k < inside.size(); ++k) {
        CAPTURE(k);
        CHECK(seam[k] == doctest::Approx(inside[k]).epsilon(1e-9).scale(0));
      }
    }
  }
}

TEST_CASE("a periodic cell wraps particles without moving a branch vector - same bits on 1 and 2 threads") {
  // a pre-compressed lattice of 1,600 disks drifting at 0.5 m/s across the seams (every particle
  // wraps), shaken, with friction and a stress servo on both axes
  test::MaterialSpec spec;
  spec.k_n = 1e6;
  spec.c_n = 30;
  spec.k_t = 3e5;
  spec.mu_t = 0.5;
  spec.mu_r = 0.02;
  spec.rolling = test::RollingModel::epsd;
  auto make = [&] {
    Scene s = hex_cell(40, 40, spec, 0.999 * kD);
    s.skin = 0.2 * kR;
    std::mt19937_64 rng(7);
    std::normal_distribution<double> jitter(0, 0.02);
    for (std::size_t i = 0; i < s.particles.size(); ++i) {
      s.particles.vx[i] = 0.5 + jitter(rng);
      s.particles.vy[i] = 0.3 + jitter(rng);
    }
    for (int a = 0; a < 2; ++a) {
      CellAxisControl& c = s.periodic.control[a];
      c.kind = CellAxisControl::Kind::stress;
      c.target = TimeFunction::constant(a == 0 ? 2e3 : 4e3);
      c.max_strain_rate = 0.5;
    }
    return s;
  };
  World one(make(), 1), two(make(), 2);
  const std::size_t contacts_before = [&] {
    std::size_t n = 0;
    for_each_touching(one.particles(), one.contacts(), [&](auto, auto, auto, double) { ++n; });
    return n;
  }();
  CHECK(contacts_before == 3 * 1600);  // every lattice contact, across the seams too
  // every step, every listed pair's branch (through its stored image) is the nearest image's:
  // the wraps renumbered the images of the pairs of each particle they moved
  std::size_t wrong_images = 0;
  for (int n = 0; n < 1200; ++n) {
    one.step();
    two.step();
    const Particles& p = one.particles();
    const ContactList& l = one.contacts();
    const double lx = one.cell().length[0], ly = one.cell().length[1];
    for_each_pair(l, [&](std::uint32_t i, std::uint32_t j, std::uint32_t c) {
      const double dx = p.x[j] - p.x[i], dy = p.y[j] - p.y[i];
      const double nx = dx - lx * std::nearbyint(dx / lx), ny = dy - ly * std::nearbyint(dy / ly);
      if (std::abs(dx + l.shift_x(c) - nx) > 1e-12 || std::abs(dy + l.shift_y(c) - ny) > 1e-12) ++wrong_images;
    });
  }
  CHECK(wrong_images == 0);
  const Particles &p = one.particles(), &q = two.particles();
  CHECK(p.x == q.x);
  CHECK(p.y == q.y);
  CHECK(p.vx == q.vx);
  CHECK(p.omega == q.omega);
  CHECK(one.cell().image_x == two.cell().image_x);
  for (int k = 0; k < 4; ++k) CHECK(one.cell().stress[k] == two.cell().stress[k]);
  CHECK(one.cell().length[0] == two.cell().length[0]);
  // the drift carried every particle across a seam (0.5 m/s x 0.024 s = 0.03 m > 0.02 m of the
  // cell's width at most): images counted, positions inside the cell
  long wrapped = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    wrapped += std::abs(one.cell().image_x[i]);
    CHECK(p.x[i] >= one.cell().lower(0));
    CHECK(p.x[i] < one.cell().lower(0) + one.cell().length[0]);
  }
  CHECK(wrapped > 0);
  // wrapping left the branch vectors alone: the listed pairs that touch are those a brute-force
  // nearest-image search finds
  std::size_t listed = 0, brute = 0;
  for_each_touching(p, one.contacts(), [&](auto, auto, auto, double) { ++listed; });
  const double lx = one.cell().length[0], ly = one.cell().length[1];
  for (std::size_t i = 0; i < p.size(); ++i)
    for (std::size_t j = i + 1; j < p.size(); ++j) {
      double dx = p.x[j] - p.x[i], dy = p.y[j] - p.y[i];
      dx -= lx * std::nearbyint(dx / lx);
      dy -= ly * std::nearbyint(dy / ly);
      brute += dx * dx + dy * dy < 4 * kR * kR ? 1 : 0;
    }
  CHECK(listed == brute);
  CHECK(listed > 2000);
}

TEST_CASE("a stress servo touching nothing moves at its cap towards its target - not at all at zero") {
  // four separated disks in a 0.1 m cell: no contact, no gain
  auto run = [](double target) {
    Scene s = test::empty_scene(1e-5, {test::material({})});
    for (int k = 0; k < 4; ++k) s.particles.add(test::disk(s, 0.0125 + 0.025 * k, 0.05, kR));
    s.periodic.periodic[0] = s.periodic.periodic[1] = true;
    s.periodic.upper[0] = s.periodic.upper[1] = 0.1;
    for (int a = 0; a < 2; ++a) {
      s.periodic.control[a].kind = CellAxisControl::Kind::stress;
      s.periodic.control[a].target = TimeFunction::constant(target);
      s.periodic.control[a].max_strain_rate = 0.5;
    }
    World w(std::move(s));
    w.run(100);
    return w.cell().strain(0);
  };
  CHECK(run(0.0) == 0.0);
  CHECK(run(1e3) == doctest::Approx(std::pow(1 - 0.5 * 1e-5, 100) - 1).epsilon(1e-9));   // closes
  CHECK(run(-1e3) == doctest::Approx(std::pow(1 + 0.5 * 1e-5, 100) - 1).epsilon(1e-9));  // opens
}

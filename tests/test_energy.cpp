// The energy ledger (engine/energy_ledger.hpp) against what each joule must do: an undamped
// bonded chain keeps its energy to the leapfrog's bound, a disk sliding into rolling dissipates by
// friction the kinetic energy it loses (m v0^2 / 6), and a bed settling under gravity with every
// dissipation on accounts for the work of gravity within its derived bound. The ledger changes
// no trajectory, and its sums do not depend on the thread count.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <random>
#include <sstream>
#include <vector>

#include "runner/run_scene.hpp"
#include "runner/scene_file.hpp"
#include "runner/yaml_reader.hpp"
#include "scene_builder.hpp"
#include "temp_files.hpp"

using namespace dssi;
using namespace dssi::runner;
namespace fs = std::filesystem;

namespace {

constexpr double kR = 0.01, kG = 9.81;

// N bonded disks in a row along x, touching, with random axial velocities (no damping): a
// linear spring chain, exactly (no tangential or rolling motion is excited).
Scene bonded_chain(int n, double omega_dt) {
  test::MaterialSpec spec;
  spec.k_n = 1e6;
  spec.bonded = true;
  const double m = test::disk_mass(kR, 2500);
  // the chain's top frequency is below 2 sqrt(k / m)
  Scene s = test::empty_scene(omega_dt / (2 * std::sqrt(spec.k_n / m)), {test::material(spec)});
  s.energy = true;
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> v(-0.05, 0.05);
  for (int k = 0; k < n; ++k) {
    auto d = test::disk(s, 2 * kR * k, 0, kR);
    d.vx = v(rng);
    s.particles.add(d);
  }
  return s;
}

}  // namespace

TEST_CASE("energy of an undamped bonded chain stays within the leapfrog's bound (omega_max dt)^2 / 2 of its springs' energy") {
  // Per mode k the leapfrog conserves E~ with K_n + U_n = E~ + (omega_k dt)^2 U_k,n / 2 exactly,
  // K_n the mean of the half steps' kinetic energies (docs/physics.md): the total may wander by
  // (omega_max dt)^2 / 2 times the largest spring energy and never drifts.
  for (double omega_dt : {0.1, 0.5}) {
    CAPTURE(omega_dt);
    World w(bonded_chain(8, omega_dt));
    REQUIRE(w.bonds().size() == 7);
    double lo = 1e300, hi = -1e300, u_max = 0;
    for (int n = 0; n < 20000; ++n) {
      w.step();
      const EnergyBalance& e = w.energy();
      lo = std::min(lo, e.total());
      hi = std::max(hi, e.total());
      u_max = std::max(u_max, e.elastic_bonds);
      REQUIRE(e.dissipated() == 0.0);
      REQUIRE(e.work() == 0.0);
    }
    const double bound = 0.5 * omega_dt * omega_dt * u_max;
    CHECK(u_max > 0);
    CHECK(hi - lo <= bound * (1 + 1e-9) + 1e-14 * hi);
  }
}

TEST_CASE("a disk sliding on a wall into rolling dissipates by friction the m v0^2 / 6 it loses") {
  // A solid disk launched at v0 without spin slides until v = 2 v0 / 3, omega r = v: it keeps
  // m v^2 / 2 + I omega^2 / 2 = m v0^2 / 3 of its m v0^2 / 2. The tangential spring's compliance
  // changes that by its energy at the cap, (mu N)^2 / (2 k_t), and the leapfrog by one step's
  // slip, mu N v0 dt.
  const double m = test::disk_mass(kR, 2500), v0 = 1.0, mu = 0.3;
  test::MaterialSpec spec = test::floor_contact(m, mu, 0.0, test::RollingModel::none);
  spec.c_t = 0;  // every joule of the slide is friction's
  const double omega = std::sqrt(spec.k_n / m);
  Scene s = test::empty_scene(0.02 / omega, {test::material(spec)});
  s.energy = true;
  s.gravity.y = -kG;
  auto d = test::disk(s, 0.0, kR - m * kG / spec.k_n, kR);  // at rest on its spring
  d.vx = v0;
  s.particles.add(d);
  Wall floor;
  floor.name = "floor";
  floor.kind = Wall::Kind::half_plane;
  s.walls.push_back(floor);
  World w(std::move(s));
  const double mu_n = mu * m * kG;
  double e0 = 0, worst = 0, u_max = 0;
  for (int n = 0; n < 10000; ++n) {
    w.step();
    const EnergyBalance& e = w.energy();
    if (n == 0) e0 = e.total();
    worst = std::max(worst, std::abs(e.total() - e0));
    u_max = std::max(u_max, e.elastic_contacts);
  }
  const EnergyBalance& e = w.energy();
  const auto& p = w.particles();
  // rolling, the slide over: the undamped tangential spring, caught at its cap, swings the
  // contact point by up to mu N / sqrt(k_t m / 3) (its energy over the mode's mass m / 3)
  REQUIRE(std::abs(p.vx[0] - 2 * v0 / 3) < mu_n / std::sqrt(spec.k_t * m / 3));
  CHECK(std::abs(e.friction - m * v0 * v0 / 6) <= mu_n * mu_n / spec.k_t + mu_n * v0 * w.dt());
  CHECK(e.tangential_damping == 0.0);
  CHECK(e.rolling == 0.0);
  // the walls do not move, and gravity does no work on a disk rolling level
  CHECK(e.walls == 0.0);
  CHECK(std::abs(e.gravity) < 1e-9 * m * v0 * v0);
  // The books close to the springs' discretisation: a linear spring's residual telescopes to
  // (dt^2 / 4) k (u_0 a_0 - u_n a_n), a its extension's acceleration, each end at most
  // (omega dt)^2 / 2 of its energy (a <= k u / m), and here the slide ends in a stick, a second
  // pair of ends: (omega dt)^2 U_max, with the stiffer normal spring's omega for both.
  CHECK(worst <= 0.02 * 0.02 * u_max);
}

namespace {

// A bed of n disks (radii 0.8-1.2 cm) dropped from a loose grid into a box of three flat walls,
// every dissipation on: normal and tangential dashpots, Coulomb friction, EPSD rolling.
Scene settling_bed(int n, double omega_dt, std::uint64_t seed) {
  test::MaterialSpec soil;
  soil.k_n = 1e6;
  soil.k_t = 5e5;
  const double m = test::disk_mass(0.8 * kR, 2500);
  soil.c_n = test::damping_for(0.3, soil.k_n, m / 2);
  soil.c_t = test::damping_for(0.3, soil.k_t, m / 2);
  soil.mu_t = 0.5;
  soil.mu_r = 0.1;
  soil.rolling = test::RollingModel::epsd;
  // the stiffest mode: the lightest disk between two walls, omega = sqrt(2 k_n / m)
  Scene s = test::empty_scene(omega_dt / std::sqrt(2 * soil.k_n / m), {test::material(soil)});
  s.energy = true;
  s.gravity.y = -kG;
  const int cols = 12;
  const double width = cols * 2.6 * kR;
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> radius(0.8 * kR, 1.2 * kR), v(-0.1, 0.1);
  for (int k = 0; k < n; ++k) {
    auto d = test::disk(s, (k % cols + 0.5) * 2.6 * kR, (k / cols + 0.5) * 2.6 * kR, radius(rng));
    d.vx = v(rng);
    d.vy = v(rng);
    s.particles.add(d);
  }
  auto segment = [&](const char* name, double ax, double ay, double bx, double by) {
    Wall w;
    w.name = name;
    w.ax = ax;
    w.ay = ay;
    w.bx = bx;
    w.by = by;
    s.walls.push_back(w);
  };
  segment("floor", width, 0, 0, 0);  // left normals point into the box
  segment("left", 0, 0, 0, 1);
  segment("right", width, 1, width, 0);
  return s;
}

}  // namespace

// What the bed's books leave open is the normal springs' discretisation where contacts are made
// and broken: an impact at relative speed v meets its spring at an overlap below v dt, so each
// makes an error of order k (v dt)^2 = (omega dt)^2 m v^2, and all of them together of order
// (omega dt)^2 times the energy that passed through the springs, at most the work of gravity.
// It is second order: halving dt divides it by 4, where a first-order leak (a spring's energy
// counted on one interval and its work on another) would divide it by 2.
TEST_CASE("a bed settling under gravity accounts for the work of gravity to (omega dt)^2 - second order in dt") {
  double residual[2] = {0, 0};
  const double omega_dt[2] = {0.2, 0.1};
  for (int k = 0; k < 2; ++k) {
    CAPTURE(omega_dt[k]);
    World w(settling_bed(150, omega_dt[k], 3));
    double e0 = 0;
    const int steps = static_cast<int>(0.4 / w.dt());
    for (int n = 0; n < steps; ++n) {
      w.step();
      if (n == 0) e0 = w.energy().total();
      residual[k] = std::max(residual[k], std::abs(w.energy().total() - e0));
    }
    const EnergyBalance& e = w.energy();
    // the bed has settled (its kinetic energy is a small part of what gravity did) and every
    // mechanism has dissipated its share
    CHECK(e.kinetic < 0.01 * e.gravity);
    CHECK(e.normal_damping > 0);
    CHECK(e.tangential_damping > 0);
    CHECK(e.friction > 0);
    CHECK(e.rolling > 0);
    CHECK(e.walls == 0.0);
    CHECK(residual[k] <= omega_dt[k] * omega_dt[k] * e.gravity);
  }
  // order 2 against order 1: the ratio 4 or 2, told apart at their geometric mean
  CHECK(residual[1] <= residual[0] / (2 * std::sqrt(2.0)));
}

TEST_CASE("the energy ledger changes no trajectory - and its sums are the same bits for 1 and 2 threads") {
  // 2100 disks: many of the ledger's blocks (the force pass's), some for each thread
  auto run = [](bool energy, int threads) {
    Scene s = settling_bed(2100, 0.2, 5);
    s.energy = energy;
    World w(std::move(s), threads);
    w.run(1000);
    return w;
  };
  const World plain = run(false, 2), one = run(true, 1), two = run(true, 2);
  const auto& p = plain.particles();
  bool same_path = true;
  for (std::size_t i = 0; i < p.size(); ++i)
    same_path &= p.x[i] == one.particles().x[i] && p.vy[i] == one.particles().vy[i] && p.omega[i] == one.particles().omega[i];
  CHECK(same_path);
  const EnergyBalance &a = one.energy(), &b = two.energy();
  CHECK(a.kinetic == b.kinetic);
  CHECK(a.elastic_contacts == b.elastic_contacts);
  CHECK(a.normal_damping == b.normal_damping);
  CHECK(a.tangential_damping == b.tangential_damping);
  CHECK(a.friction == b.friction);
  CHECK(a.rolling == b.rolling);
  CHECK(a.gravity == b.gravity);
  CHECK(a.friction > 0);
}

TEST_CASE("a scene file records the ledger's columns - a drop and a pushed disk and a driven disk and a moving wall close the books") {
  // every flow at once, on a flat floor: gravity, a load, a prescribed velocity, a wall that moves
  const auto dir = test::fresh_dir("energy_columns");
  const std::string text = R"(dt: 1.0e-5
duration: 0.2
gravity: [0, -9.81]
materials:
  sand: {density: 2500, k_n: 1.0e6, c_n: 20, k_t: 5.0e5, c_t: 10, mu_t: 0.5, mu_r: 0.05, rolling: epsd}
walls:
  - {name: floor, material: sand, plane: {point: [0, 0], normal: [0, 1]}}
  - {name: pusher, material: sand, segment: {from: [0.285, 0], to: [0.285, 0.1]}, velocity: [-0.05, 0]}
particles:
  - disk: {material: sand, group: drop, x: 0, y: 0.05, radius: 0.01}
  - disk: {material: sand, group: pushed, x: 0.1, y: 0.01, radius: 0.01}
  - disk: {material: sand, group: driven, x: 0.2, y: 0.0099, radius: 0.01}
  - disk: {material: sand, group: drop, x: 0.27, y: 0.0099, radius: 0.01}
loads:
  - {group: pushed, fx: 2.0}
motion:
  - {group: driven, vx: 0.1}
record:
  every: 1.0e-3
  quantities: [energy.kinetic, energy.elastic, energy.dissipated, energy.gravity, energy.loads, energy.motion, energy.walls, energy.total]
)";
  RunOptions opt;
  opt.out = dir / "out";
  opt.progress_seconds = 1e9;
  REQUIRE(run_scene(load_scene_file(test::write_file(dir, "s.yaml", text).string()), opt).ok);
  std::istringstream series(test::read_file(opt.out / "series.csv"));
  std::string line;
  std::getline(series, line);
  CHECK(line.rfind("time,energy.kinetic,energy.elastic,energy.dissipated,energy.gravity,energy.loads,energy.motion,energy.walls,energy.total", 0) == 0);
  std::vector<std::vector<double>> rows;
  while (std::getline(series, line)) {
    std::vector<double> row;
    std::istringstream cells(line);
    for (std::string cell; std::getline(cells, cell, ',');) row.push_back(std::stod(cell));
    rows.push_back(row);
  }
  REQUIRE(rows.size() > 100);
  const auto& last = rows.back();
  // each source has done work: gravity on the drop, the load, the drive, the pusher
  CHECK(last[4] > 0);
  CHECK(last[5] > 0);
  CHECK(last[6] != 0);
  CHECK(last[7] > 0);
  CHECK(last[3] > 0);
  // the row at t = 0 comes before the books open
  CHECK(std::isnan(rows[0][8]));
  // closed to the springs' discretisation, (omega dt)^2 of what passed through them (omega dt =
  // sqrt(2 k / m) dt = 0.016 for a disk between the floor and a neighbour)
  const double m = 2500 * 3.141592653589793 * 1e-4, omega_dt = std::sqrt(2 * 1e6 / m) * 1e-5;
  double worst = 0;
  for (std::size_t k = 1; k < rows.size(); ++k) worst = std::max(worst, std::abs(rows[k][8] - rows[1][8]));
  CHECK(worst <= omega_dt * omega_dt * (last[4] + last[5] + std::abs(last[6]) + last[7]));
  // a deforming cell's work is not in the books: refused, naming the quantity
  const std::string cell = R"(dt: 2.0e-5
steps: 10
materials:
  sand: {density: 2500, k_n: 1.0e6}
particles:
  - lattice: {material: sand, kind: hexagonal, origin: [0.0025, 0.0043301270189221932], columns: 12, rows: 12, radius: 0.005, spacing: 0.01}
record: {every: 1.0e-4, quantities: [energy.total]}
periodic:
  x: {from: 0, to: 0.12, strain_rate: -0.1}
  y: {from: 0, to: 0.10392304845413264}
)";
  std::string msg;
  try {
    load_scene_file(test::write_file(dir, "cell.yaml", cell).string());
  } catch (const InputError& e) {
    msg = e.what();
  }
  CAPTURE(msg);
  CHECK(msg.find("record.quantities[0]: the energy ledger does not count the work of a deforming periodic cell") != std::string::npos);
  std::string unknown = text;
  unknown.replace(unknown.find("energy.walls"), 12, "energy.heat");
  msg.clear();
  try {
    load_scene_file(test::write_file(dir, "u.yaml", unknown).string());
  } catch (const InputError& e) {
    msg = e.what();
  }
  CHECK(msg.find("the energy ledger's fields are") != std::string::npos);
  fs::remove_all(dir);
}

namespace {

// Two disks meeting obliquely in a fixed periodic cell 0.1 m square, at (x, y) and beside it:
// friction, rolling (EPSD) and both dashpots at work. Returns the ledger after the collision.
EnergyBalance periodic_collision(double x, double y, double& worst) {
  Scene s = test::empty_scene(2e-5, {test::material(test::oblique_contact_soil())});
  s.energy = true;
  s.periodic.periodic[0] = s.periodic.periodic[1] = true;
  s.periodic.upper[0] = s.periodic.upper[1] = 0.1;
  const double angle = 0.6, gap = 2.2 * kR;
  auto a = test::disk(s, x, y, kR);
  auto b = test::disk(s, std::fmod(x + gap * std::cos(angle), 0.1), std::fmod(y + gap * std::sin(angle), 0.1), kR);
  a.vx = 0.2, a.vy = 0.05, a.omega = 30;
  b.vx = -0.1, b.vy = -0.15, b.omega = -10;
  s.particles.add(a);
  s.particles.add(b);
  World w(std::move(s));
  double e0 = 0;
  worst = 0;
  for (int n = 0; n < 1500; ++n) {
    w.step();
    if (n == 0) e0 = w.energy().total();
    worst = std::max(worst, std::abs(w.energy().total() - e0));
  }
  return w.energy();
}

}  // namespace

TEST_CASE("in a fixed periodic cell a collision across the seam keeps the same books as inside - and they close") {
  double worst_inside = 0, worst_seam = 0;
  const EnergyBalance inside = periodic_collision(0.04, 0.045, worst_inside);
  const EnergyBalance seam = periodic_collision(0.095, 0.045, worst_seam);
  REQUIRE(inside.friction > 0);  // they met, and slid
  // the same pair shifted by the seam: only the rounding of the shifted coordinates differs
  // (as "two disks across a periodic seam interact as inside the cell", 1e-9 of each value)
  for (auto [a, b] : {std::pair{inside.kinetic, seam.kinetic}, std::pair{inside.friction, seam.friction},
                      std::pair{inside.rolling, seam.rolling}, std::pair{inside.normal_damping, seam.normal_damping},
                      std::pair{inside.tangential_damping, seam.tangential_damping}}) {
    CHECK(b == doctest::Approx(a).epsilon(1e-9));
  }
  // one impact: its spring met at an overlap below v dt, an error of order (omega dt)^2 of the
  // pair's kinetic energy (omega = sqrt(2 k / m), the pair's relative mode)
  const double m = test::disk_mass(kR, 2500), omega_dt = std::sqrt(2 * 1e6 / m) * 2e-5;
  const double k0 = 0.5 * m * (0.2 * 0.2 + 0.05 * 0.05 + 0.1 * 0.1 + 0.15 * 0.15) + 0.25 * m * kR * kR * (900 + 100);
  CHECK(worst_inside <= omega_dt * omega_dt * k0);
  CHECK(worst_seam <= omega_dt * omega_dt * k0);
}

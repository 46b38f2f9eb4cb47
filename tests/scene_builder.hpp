#pragma once
// Small helpers to build engine scenes in tests without a scene file.
#include <cmath>
#include <numbers>
#include <random>

#include "engine/scene.hpp"
#include "engine/world.hpp"

namespace dssi::test {

enum class RollingModel { none, constant, epsd };

// The paper's linear models, as most tests use them.
struct MaterialSpec {
  double density = 2500, k_n = 1e6, c_n = 0, k_t = 0, c_t = 0, mu_t = 0, mu_r = 0;
  RollingModel rolling = RollingModel::none;
  bool bonded = false;
};

inline Material material(const MaterialSpec& s, const char* name = "m") {
  Material m;
  m.name = name;
  m.density = s.density;
  m.keys.set("k_n", s.k_n);
  m.keys.set("c_n", s.c_n);
  m.keys.set("k_t", s.k_t);
  m.keys.set("c_t", s.c_t);
  m.keys.set("mu_t", s.mu_t);
  m.keys.set("mu_r", s.mu_r);
  const char* rolling[] = {"none", "constant", "epsd"};
  m.model[contact::kRolling] = *contact::model_index(contact::kRolling, rolling[static_cast<int>(s.rolling)]);
  m.model[contact::kBond] = s.bonded ? 1 : 0;
  return m;
}

// A Hertz material (normal: hertz; tangential: mindlin when mu_t > 0).
inline Material hertz_material(double young, double poisson, double restitution, double mu_t = 0,
                               double density = 2500, const char* name = "hertz") {
  Material m;
  m.name = name;
  m.density = density;
  m.model[contact::kNormal] = *contact::model_index(contact::kNormal, "hertz");
  m.model[contact::kTangential] = *contact::model_index(contact::kTangential, mu_t > 0 ? "mindlin" : "none");
  m.model[contact::kRolling] = *contact::model_index(contact::kRolling, "none");
  m.keys.set("young", young);
  m.keys.set("poisson", poisson);
  m.keys.set("restitution", restitution);
  m.keys.set("mu_t", mu_t);
  return m;
}

inline double disk_mass(double r, double density, double thickness = 1.0) {
  return density * std::numbers::pi * r * r * thickness;
}

// A solid disk of the scene's material `mat` (density taken from it).
inline ParticleSpec disk(const Scene& s, double x, double y, double r, std::uint16_t mat = 0,
                         bool fixed = false) {
  ParticleSpec p;
  p.x = x;
  p.y = y;
  p.radius = r;
  p.material = mat;
  p.mass = disk_mass(r, s.materials[mat].density, s.thickness);
  p.inertia = 0.5 * p.mass * r * r;
  p.fixed = fixed;
  return p;
}

inline Scene empty_scene(double dt, std::initializer_list<Material> mats) {
  Scene s;
  s.dt = dt;
  s.materials = mats;
  s.groups = {"all"};
  return s;
}

// A bonded hexagonal patch of n_side x n_side disks of radius 0.01 m (a linear spring network:
// its top frequency is the lattice's), every mode excited by random velocities (and spins when
// spin is set) of about 1e-3 m/s. dt is left at 1 s for the caller to set.
inline Scene bonded_hex_patch(int n_side, double kt_ratio, std::uint64_t seed, bool spin) {
  MaterialSpec spec;
  spec.k_n = 1e6;
  spec.k_t = kt_ratio * 1e6;
  spec.mu_t = 0.5;
  spec.bonded = true;
  Scene s = empty_scene(1.0, {material(spec)});
  const double r = 0.01;
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> jitter(0, 1e-3);
  for (int row = 0; row < n_side; ++row)
    for (int col = 0; col < n_side; ++col) {
      auto d = disk(s, 2 * r * col + (row % 2) * r, std::sqrt(3.0) * r * row, r);
      d.vx = jitter(rng);
      d.vy = jitter(rng);
      if (spin) d.omega = jitter(rng) / r;
      s.particles.add(d);
    }
  return s;
}

// A soil with every contact mechanism on (both dashpots, Coulomb friction, EPSD rolling), for
// tests of two disks meeting obliquely.
inline MaterialSpec oblique_contact_soil() {
  MaterialSpec spec;
  spec.k_n = 1e6;
  spec.c_n = 20;
  spec.k_t = 4e5;
  spec.c_t = 10;
  spec.mu_t = 0.4;
  spec.mu_r = 0.05;
  spec.rolling = RollingModel::epsd;
  return spec;
}

// Critical damping coefficient for a pair of effective mass m_eff and stiffness k.
inline double damping_for(double zeta, double k, double m_eff) {
  return 2 * zeta * std::sqrt(k * m_eff);
}

// Steps through one impact of particle i: until a force on it has appeared and vanished again
// (the compression-only contact has ended), at most max_steps.
inline void step_through_impact(World& w, std::size_t i, int max_steps) {
  bool touched = false;
  for (int n = 0; n < max_steps; ++n) {
    w.step();
    const bool force = w.particles().fx[i] != 0.0 || w.particles().fy[i] != 0.0;
    touched |= force;
    if (touched && !force) return;
  }
}

// The rolling tests' material for one disk of mass m on a floor: k_n = 1e6, k_t = 2e5, both
// modes damped at zeta = 0.3 (the tangential one is 3 k_t / m for a solid disk).
inline MaterialSpec floor_contact(double m, double mu_t, double mu_r, RollingModel rolling) {
  MaterialSpec spec;
  spec.k_n = 1e6;
  spec.k_t = 2e5;
  spec.c_n = damping_for(0.3, spec.k_n, m);
  spec.c_t = damping_for(0.3, spec.k_t, m / 3);
  spec.mu_t = mu_t;
  spec.mu_r = mu_r;
  spec.rolling = rolling;
  return spec;
}

// A settling bed with every feature on: a box of fixed disks, loose polydisperse soil with
// friction and constant rolling resistance thrown about at 0.1 m/s, and a bonded block with EPSD
// rolling pushed down into it at a prescribed speed; rebuilds the list as it settles.
inline Scene settling_bed(int columns, int rows, bool full_physics = true) {
  MaterialSpec soil;
  soil.k_n = 1e6;
  soil.c_n = 40;
  soil.k_t = 2.5e5;
  soil.c_t = 10;
  soil.mu_t = 0.4;
  soil.mu_r = 0.1;
  soil.rolling = RollingModel::constant;
  if (!full_physics) soil.mu_t = soil.mu_r = 0;
  MaterialSpec block = soil;
  block.bonded = full_physics;
  block.rolling = RollingModel::epsd;
  MaterialSpec wall = soil;
  Scene s = empty_scene(2e-5, {material(soil, "soil"), material(block, "block"), material(wall, "wall")});
  s.groups = {"soil", "block", "wall"};
  s.gravity = {0, -9.81};
  s.skin = 0.001;
  const double r = 0.005;
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(-1, 1);
  // box of fixed disks
  const double width = 2 * r * columns + 4 * r;
  for (double x = 0; x <= width; x += 2 * r) s.particles.add(disk(s, x, 0, r, 2, true));
  for (double y = 2 * r; y <= 2 * r * rows * 1.5; y += 2 * r) {
    s.particles.add(disk(s, 0, y, r, 2, true));
    s.particles.add(disk(s, width, y, r, 2, true));
  }
  // loose polydisperse soil
  for (int row = 0; row < rows; ++row)
    for (int col = 0; col < columns; ++col) {
      auto d = disk(s, 2.1 * r * (col + 1) + 0.3 * r * u(rng), 2.1 * r * (row + 1.5), r * (0.8 + 0.15 * u(rng)));
      d.vx = 0.1 * u(rng);
      d.vy = 0.1 * u(rng);
      s.particles.add(d);
    }
  // a bonded block on top, pushed down at constant speed
  for (int row = 0; row < 2; ++row)
    for (int col = 0; col < 8; ++col) {
      auto d = disk(s, width / 2 + 2 * r * (col - 4), 2.1 * r * (rows + 3) + 2 * r * row, r, 1);
      d.group = 1;
      s.particles.add(d);
    }
  GroupMotion push;
  push.group = 1;
  push.y = MotionKind::velocity;
  push.fy = TimeFunction::constant(-0.05);
  s.motions = {push};
  return s;
}

}  // namespace dssi::test

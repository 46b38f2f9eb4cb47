#pragma once
// Small helpers to build engine scenes in tests without a scene file.
#include <cmath>
#include <numbers>

#include "engine/scene.hpp"
#include "engine/world.hpp"

namespace dssi::test {

struct MaterialSpec {
  double density = 2500, k_n = 1e6, c_n = 0, k_t = 0, c_t = 0, mu_t = 0, mu_r = 0;
  RollingModel rolling = RollingModel::none;
  bool bonded = false;
};

inline Material material(const MaterialSpec& s, const char* name = "m") {
  Material m;
  m.name = name;
  m.density = s.density;
  m.k_n = s.k_n;
  m.c_n = s.c_n;
  m.k_t = s.k_t;
  m.c_t = s.c_t;
  m.mu_t = s.mu_t;
  m.mu_r = s.mu_r;
  m.rolling = s.rolling;
  m.bonded = s.bonded;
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

// Critical damping coefficient for a pair of effective mass m_eff and stiffness k.
inline double damping_for(double zeta, double k, double m_eff) {
  return 2 * zeta * std::sqrt(k * m_eff);
}

}  // namespace dssi::test

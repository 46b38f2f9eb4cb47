#include "engine/particles.hpp"

namespace dssi {

void Particles::reserve(std::size_t n) {
  for (auto* v : {&x, &y, &theta, &vx, &vy, &omega, &fx, &fy, &torque, &radius, &inv_mass,
                  &inv_inertia, &mass, &x0, &y0, &inertia})
    v->reserve(n);
  material.reserve(n);
  group.reserve(n);
  fixed.reserve(n);
}

std::size_t Particles::add(const ParticleSpec& s) {
  const bool is_fixed = s.fixed;
  x.push_back(s.x);
  y.push_back(s.y);
  theta.push_back(s.theta);
  vx.push_back(is_fixed ? 0.0 : s.vx);
  vy.push_back(is_fixed ? 0.0 : s.vy);
  omega.push_back(is_fixed ? 0.0 : s.omega);
  fx.push_back(0.0);
  fy.push_back(0.0);
  torque.push_back(0.0);
  radius.push_back(s.radius);
  mass.push_back(s.mass);
  inertia.push_back(s.inertia);
  inv_mass.push_back(is_fixed ? 0.0 : 1.0 / s.mass);
  inv_inertia.push_back(is_fixed ? 0.0 : 1.0 / s.inertia);
  x0.push_back(s.x);
  y0.push_back(s.y);
  material.push_back(s.material);
  group.push_back(s.group);
  fixed.push_back(is_fixed ? 1 : 0);
  return x.size() - 1;
}

void Particles::fix(std::size_t i) {
  fixed[i] = 1;
  inv_mass[i] = inv_inertia[i] = 0;
  vx[i] = vy[i] = omega[i] = 0;
}

void Particles::set_inertia(std::size_t i, double m, double moment) {
  mass[i] = m;
  inertia[i] = moment;
  inv_mass[i] = fixed[i] ? 0.0 : 1.0 / m;
  inv_inertia[i] = fixed[i] ? 0.0 : 1.0 / moment;
}

void Particles::shrink_to_fit() {
  for (auto* v : {&x, &y, &theta, &vx, &vy, &omega, &fx, &fy, &torque, &radius, &inv_mass, &inv_inertia, &mass, &x0, &y0, &inertia})
    v->shrink_to_fit();
  material.shrink_to_fit();
  group.shrink_to_fit();
  fixed.shrink_to_fit();
}

GroupIndex index_groups(const Particles& p, std::size_t n_groups) {
  GroupIndex g;
  g.offset.assign(n_groups + 1, 0);
  for (auto id : p.group) ++g.offset[id + 1];
  for (std::size_t k = 0; k < n_groups; ++k) g.offset[k + 1] += g.offset[k];
  g.members.resize(p.size());
  std::vector<std::uint32_t> next(g.offset.begin(), g.offset.end() - 1);
  for (std::uint32_t i = 0; i < p.size(); ++i) g.members[next[p.group[i]]++] = i;
  return g;
}

double kinetic_energy(const Particles& p) {
  double e = 0;
  for (std::size_t i = 0; i < p.size(); ++i)
    if (!p.fixed[i]) e += kinetic_energy_of(p, i);
  return e;
}

}  // namespace dssi

#pragma once
// Particle state as a structure of arrays.
//
// The hot state (positions, velocities, accumulated forces) is what the contact kernel and the
// leapfrog update touch every step; the cold bookkeeping (initial positions, group, material id)
// is read only by loads, recorders and the rare contact-list rebuild. Keeping them in separate
// arrays means a step streams only the memory it needs.
//
// Time placement (leapfrog Verlet): x, y, theta live at whole steps t_n; vx, vy, omega live at
// half steps t_{n-1/2} before a step and t_{n+1/2} after it. fx, fy, torque hold the total load
// of the last step (at t_n), kept for recorders.
#include <cstddef>
#include <cstdint>
#include <vector>

namespace dssi {

struct ParticleSpec {
  double x = 0, y = 0, radius = 0;
  double vx = 0, vy = 0, omega = 0, theta = 0;
  double mass = 0;     // total mass of the disk slab (density * area * thickness)
  double inertia = 0;  // polar moment of inertia about the centre
  std::uint16_t material = 0;
  std::uint16_t group = 0;
  bool fixed = false;  // fixed boundary: never moves nor rotates
};

struct Particles {
  // hot: read or written every step
  std::vector<double> x, y, theta;
  std::vector<double> vx, vy, omega;
  std::vector<double> fx, fy, torque;
  std::vector<double> radius;
  // Inverse mass and inertia are zero for fixed particles, so the update needs no branch to keep
  // them still: a kick of f * 0 leaves v = 0 and the drift adds nothing.
  std::vector<double> inv_mass, inv_inertia;
  std::vector<double> mass;  // gravity force m g (0 effect on fixed ones through inv_mass)

  // cold: bookkeeping
  std::vector<double> x0, y0;  // reference positions (displacement recorders, prescribed motion)
  std::vector<double> inertia;
  std::vector<std::uint16_t> material, group;
  std::vector<std::uint8_t> fixed;

  [[nodiscard]] std::size_t size() const { return x.size(); }
  void reserve(std::size_t n);
  // Drops the spare capacity that growing by add() leaves (up to half of every array).
  void shrink_to_fit();
  // Returns the index of the new particle. Fixed particles get zero velocity.
  std::size_t add(const ParticleSpec& s);
};

// Translational plus rotational kinetic energy of the free particles (fixed ones do not move),
// summed in index order: the recorders, the stop criterion and the blow-up watch share it.
double kinetic_energy(const Particles& p);

}  // namespace dssi

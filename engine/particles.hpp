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
#include <span>
#include <vector>

#include "engine/staggered_allocator.hpp"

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

// Read or written every step.
// (each array at its own offset in the page: engine/staggered_allocator.hpp)
struct ParticleState {
  ParticleArray<double> x, y, theta;
  ParticleArray<double> vx, vy, omega;
  ParticleArray<double> fx, fy, torque;
  ParticleArray<double> radius;
  // Inverse mass and inertia are zero for fixed particles, so the update needs no branch to keep
  // them still: a kick of f * 0 leaves v = 0 and the drift adds nothing.
  ParticleArray<double> inv_mass, inv_inertia;
  ParticleArray<double> mass;  // gravity force m g (0 effect on fixed ones through inv_mass)
};

// Read by loads, recorders and the rare contact-list rebuild.
struct ParticleBookkeeping {
  // (in the same arrays as the hot state, so that one loop can walk both kinds)
  ParticleArray<double> x0, y0;  // reference positions (displacement recorders, prescribed motion)
  ParticleArray<double> inertia;
  ParticleArray<std::uint16_t> material, group;  // read by the contact kernel and the update
  ParticleArray<std::uint8_t> fixed;
};

// The particle store: both, index for index. Its functions keep the invariant the update relies
// on: a fixed particle has zero inverse mass and inertia and zero velocity.
struct Particles : ParticleState, ParticleBookkeeping {
  [[nodiscard]] std::size_t size() const { return x.size(); }
  // Makes particle i a fixed boundary where it stands.
  void fix(std::size_t i);
  // Gives particle i its own mass and moment of inertia ("each particle may be given specific
  // inertia properties", seed paper); a fixed one keeps zero inverses.
  void set_inertia(std::size_t i, double mass, double inertia);
  void reserve(std::size_t n);
  // Drops the spare capacity that growing by add() leaves (up to half of every array).
  void shrink_to_fit();
  // Returns the index of the new particle. Fixed particles get zero velocity.
  std::size_t add(const ParticleSpec& s);
};

// The particles of each group, ascending: built once, since a particle never changes group.
struct GroupIndex {
  std::vector<std::uint32_t> offset;   // n_groups + 1
  std::vector<std::uint32_t> members;  // particle ids, by group, ascending within one
  [[nodiscard]] std::span<const std::uint32_t> of(std::size_t g) const {
    return {members.data() + offset[g], members.data() + offset[g + 1]};
  }
  [[nodiscard]] std::size_t groups() const { return offset.empty() ? 0 : offset.size() - 1; }
};
GroupIndex index_groups(const Particles& p, std::size_t n_groups);

// Particle i's translational plus rotational kinetic energy.
inline double kinetic_energy_of(const Particles& p, std::size_t i) {
  return 0.5 * p.mass[i] * (p.vx[i] * p.vx[i] + p.vy[i] * p.vy[i]) + 0.5 * p.inertia[i] * p.omega[i] * p.omega[i];
}

// Translational plus rotational kinetic energy of the free particles (fixed ones do not move),
// summed in index order: the recorders, the stop criterion and the blow-up watch share it.
double kinetic_energy(const Particles& p);

}  // namespace dssi

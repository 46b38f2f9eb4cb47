#pragma once
// Critical time step of the leapfrog scheme and run-time blow-up checks.
#include <cstdint>
#include <optional>
#include <vector>

#include "engine/materials.hpp"
#include "engine/particles.hpp"

namespace dssi {

struct CriticalStep {
  double dt = 0;           // largest stable dt (infinity when nothing can move or touch)
  double omega = 0;        // highest contact angular frequency estimated, rad/s
  double zeta = 0;         // damping ratio used with it
  std::uint16_t material_a = 0, material_b = 0;  // the limiting pair (a: the moving particle)
};

// Bound for a particle of the lightest mass of material a packed densely (6 neighbours) against
// material b: omega^2 = 6 k_n / m + 12 k_t r^2 / I (+ the EPSD rolling spring), with each model's
// stiffness bound (a Hertz stiffness at its stable_overlap of the light disk's radius), the sum of the
// dense-packing translational and "gear" spin modes (verification note, section 3); damped by
// omega dt <= 2 (sqrt(1 + zeta^2) - zeta). Exact for a hexagonal packing with k_t = 0 and
// conservative otherwise. Fixed particles count as infinitely heavy, and so do `kinematic` ones
// (every component of their motion prescribed: their dynamics is never integrated).
// `in_contact`: the materials that meet in contacts, the particles' and the flat walls'
// (World's materials_in_contact).
CriticalStep critical_time_step(const Particles& p, const PairTable& table,
                                const std::vector<std::uint8_t>& kinematic,
                                const std::vector<bool>& in_contact);

struct ContactList;

// The deepest overlap among the listed contact pairs, measured against the depth at which one
// disk of the pair can pass through the other's side of the packing (docs/physics.md, "Blow-up
// detection"):
//   pass_through_depth(i, j) = r_free             when the partner is fixed
//                            = min(r_i, r_j)      when both move
// A disk of radius r pressed between two touching disks reaches the line of their centres, and
// so escapes through them, at an overlap of exactly r with each, whatever their size; the
// linear law repels at any depth until the centres coincide, so it sets no smaller limit.
// A fixed disk never passes, so against a fixed one only the free disk's radius counts.
// ratio = depth / pass_through_depth; 0 with no overlap. Bonded pairs are not in the list
// (their gap is an elastic state, not a penetration).
struct Overlap {
  std::size_t i = 0, j = 0;
  double depth = 0;  // m
  double ratio = 0;
};
double pass_through_depth(const Particles& p, std::size_t i, std::size_t j);
Overlap deepest_overlap(const Particles& p, const ContactList& list);
// The same over the pairs a run's start may not hold deep: not two fixed particles (walls of
// disks may overlap harmlessly), nor two with ids (ids[i]: the scene's index of particle i)
// below `restored` (a saved state's own contacts).
Overlap deepest_initial_overlap(const Particles& p, const ContactList& list, std::size_t restored,
                                const std::vector<std::uint32_t>& ids);

// Index of the first particle with a non-finite position or velocity, if any.
std::optional<std::size_t> first_non_finite(const Particles& p, int threads = 0);

}  // namespace dssi

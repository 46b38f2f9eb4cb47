#pragma once
// What the lane kernels (engine/pair_lanes_body.hpp) are handed: raw arrays only. Those
// translation units are compiled for other instruction sets than the rest of the program, so
// they include no engine header with inline functions: an inline function compiled there with
// AVX could be the copy the linker keeps for the whole program, and fault on a CPU without it.
// Internal to the engine.
#include <cstddef>
#include <cstdint>

namespace dssi::pair_lanes {

struct LaneArgs {
  std::size_t n = 0;      // particles
  std::size_t block = 0;  // particles per block of the force pass (ContactList::block_bits)
  const double *x, *y, *vx, *vy, *w, *r;
  const double* inv_i;          // inverse moments of inertia (EPSD rolling only)
  const std::uint16_t* mat;
  const std::uint32_t *offset, *split, *slot_base, *partner;
  double *fj_x, *fj_y, *tj;     // remote pairs' shares
  double *fx, *fy, *torque;     // particles' accumulators
  double* xi;                   // tangential history (friction only)
  double* rot;                  // rolling history (EPSD rolling only)
  // per pair of materials a, b at a * materials + b: the models' parameters
  std::size_t materials = 0;
  const double *k_n, *c_n, *k_t, *c_t, *mu_t, *mu_r, *k_roll, *roll_damping;
  double dt = 0;
};

// The rolling slot: none, constant (Zhou) or EPSD (an elastic-plastic spring-dashpot).
enum class LaneRolling : std::uint8_t { none, constant, epsd };

// Which law: friction (linear Coulomb spring), rolling, damping (dashpots), uniform (every pair
// has the same parameters: broadcast, not gathered).
struct LaneLaw {
  bool friction;
  LaneRolling rolling;
  bool damping, uniform;
};

// One entry per instruction set, each in its own translation unit: the force pass's block of
// particles [begin, end). The blocks are shared out over the threads by the caller
// (engine/pair_lanes.cpp), as the scalar kernel's are, since BlockShares is a template that must
// not be compiled here.
void block_forces_sse2(const LaneArgs& a, LaneLaw law, std::size_t begin, std::size_t end);
void block_forces_avx2(const LaneArgs& a, LaneLaw law, std::size_t begin, std::size_t end);
void block_forces_avx512(const LaneArgs& a, LaneLaw law, std::size_t begin, std::size_t end);

}  // namespace dssi::pair_lanes

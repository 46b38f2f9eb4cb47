#pragma once
// Energy bookkeeping, for scenes that ask for it (Scene::energy): where every joule of a run is.
//
// Kept at the time t_n of each step's force evaluation, where the leapfrog has both half-step
// velocities (docs/physics.md, "Energy bookkeeping"):
//   kinetic   K_n = (K_{n-1/2} + K_{n+1/2}) / 2, the mean of the half steps' energies;
//   stored    the springs of the contacts (normal k du^2 / 2 or Hertz's (8/15) E* sqrt(R*) du^(5/2),
//             tangential k_t xi^2 / 2, rolling k_r theta^2 / 2) and of the bonds, at x_n;
//   flows     each force's power P_m = f_m . vbar_m at the whole-step velocity
//             vbar_m = (v_{m-1/2} + v_{m+1/2}) / 2, integrated by the trapezoid rule over t_0..t_n.
// Then K_n - K_0 equals the trapezoid integral of the total power exactly (to rounding): the
// identity K_{n+1/2} - K_{n-1/2} = dt f_n . vbar_n of the leapfrog, averaged over two steps. The
// flows split that power by what does it: the normal dashpots, gravity, loads, prescribed
// motion and moving walls this way; the tangential and rolling books (dashpot, friction slip,
// rolling resistance) on the interval t_{n-1}..t_n their springs see, as the work of the mean
// of the last and this step's forces less the springs' energy change, which regroups into the
// same trapezoid (so a sticking linear spring dissipates exactly nothing). What remains of the
// balance is the springs' discretisation alone: for a linear spring it telescopes to
// (dt^2 / 4) k (u_0 a_0 - u_n a_n), bounded, with no drift.
//
// The ledger evaluates each contact's law a second time, on copies of its history, before the
// step's own force pass: the forces the step applies, and so the trajectory, are the same bits
// with and without it, and a scene that does not ask pays nothing.
#include <array>
#include <cstdint>
#include <vector>

#include "engine/bond_list.hpp"
#include "engine/contact_list.hpp"
#include "engine/integrate.hpp"
#include "engine/loads.hpp"
#include "engine/materials.hpp"
#include "engine/particles.hpp"
#include "engine/wall.hpp"

namespace dssi {

// The ledger at one time: stored energies then, and energies dissipated and work done on the
// particles since the first step (J, for the slab).
struct EnergyBalance {
  double kinetic = 0;
  double elastic_contacts = 0;  // springs of touching pairs and wall contacts
  double elastic_bonds = 0;     // springs of intact bonds
  // dissipated
  double normal_damping = 0;      // normal dashpots (and a clipped contact's lost spring share)
  double tangential_damping = 0;  // tangential dashpots while sticking
  double friction = 0;            // Coulomb slip
  double rolling = 0;             // rolling resistance: a constant moment, or EPSD's dashpot and cap
  double bond_breakage = 0;       // the springs of bonds that broke
  // work done on the particles
  double gravity = 0, loads = 0;
  double motion = 0;  // by prescribed motion (the constraint's force), and by freezing escapees
  double walls = 0;   // by moving flat walls
  [[nodiscard]] double stored() const { return kinetic + elastic_contacts + elastic_bonds; }
  [[nodiscard]] double dissipated() const { return normal_damping + tangential_damping + friction + rolling + bond_breakage; }
  [[nodiscard]] double work() const { return gravity + loads + motion + walls; }
  // stored + dissipated - work: constant where the bookkeeping closes
  [[nodiscard]] double total() const { return stored() + dissipated() - work(); }
};

// One touching contact (pair, bond or wall) of a step, as the ledger's passes need it.
struct LedgerContact {
  std::uint32_t i = 0, j = 0;  // disks i and j; for a wall contact, i is the wall's index
  bool wall = false;
  double nx = 0, ny = 0, r_i = 0, r_j = 0;
  // force on j along n and t and the moment on i; the normal spring's part of f_n and the
  // tangential dashpot's part of f_t (0 while the spring slips: it then carries the whole force)
  double f_n = 0, f_n_spring = 0, f_t = 0, f_t_dashpot = 0, m = 0;
  double u_t = 0, u_r = 0;  // the energy of its tangential and rolling springs
};

// The flows integrated by the trapezoid rule in time, at the whole-step velocities.
enum EnergyFlow : std::uint8_t { kFlowNormalDamping, kFlowGravity, kFlowLoads, kFlowMotion, kFlowWalls, kFlowCount };
// The flows summed per step from each contact's history, t_{n-1} to t_n (the tangential and
// rolling springs slip on that interval, so their books are kept on it).
enum ContactFlow : std::uint8_t { kContactTangentialDamping, kContactFriction, kContactRolling, kContactFlowCount };

struct EnergyLedger {
  EnergyBalance now;  // at the last force evaluation's time
  bool started = false;
  // per flow: the sum of its increments P_m dt, the first and the last (for the trapezoid)
  std::array<double, kFlowCount> flow_sum{}, flow_first{}, flow_last{};
  std::array<double, kContactFlowCount> contact_sum{};
  // state changes between steps, counted whole: broken bonds' springs, escapees' motion
  double jump_bond_breakage = 0, jump_motion = 0;
  std::size_t block_size = 1;  // particles per block (the force pass's)
  // this step's and the last step's contacts, per block of particles, in (i, wall, j) order
  std::vector<std::vector<LedgerContact>> blocks, last_blocks;
  std::vector<LedgerContact> bond_contacts, last_bond_contacts;  // by bond
  std::vector<double> bond_energy;                 // per bond, its springs' energy at t_n
  ParticleArray<double> vx_old, vy_old, omega_old;  // v_{n-1/2}
  std::vector<double> wall_vx_old, wall_vy_old;
};

// Before the force pass of step n: every touching contact's split and the stored energies at
// x_n, and the velocities v_{n-1/2}. `cell`: a fixed periodic cell's frame (null when open).
void ledger_before_forces(EnergyLedger& ledger, const Particles& p, const PairTable& table, const ContactList& list,
                          const BondList& bonds, const WallSet& walls, const CellFrame* cell, double dt, int threads);

// After the update (velocities at t_{n+1/2}, p.fx the step's total forces) and the walls' move:
// the step's flows and EnergyLedger::now at t_n.
void ledger_after_update(EnergyLedger& ledger, const Particles& p, const WallSet& walls, const StepLoads& loads,
                         const StepMotion& motion, bool any_motion, Gravity g, double dt, int threads);

// Bonds about to be dropped: their springs' energy at their last step is dissipated.
void ledger_bonds_broken(EnergyLedger& ledger, const BondList& bonds);
// Particle i about to be frozen where it stands: the motion it loses is the constraint's work.
void ledger_particle_frozen(EnergyLedger& ledger, const Particles& p, std::size_t i);

}  // namespace dssi

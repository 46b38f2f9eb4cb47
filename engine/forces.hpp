#pragma once
// The force pass: one parallel loop over fixed blocks of particles, each computing every pair
// (i, j) of its particles' lists. i's share goes straight into i's accumulators; j's share too
// when j is in the same block (only that block's thread touches them), and otherwise into the
// pair's slot, gathered later in a fixed order. No atomics, no critical sections, no dependence
// on the thread count (engine/contact_list.hpp).
#include <vector>

#include "engine/bond_list.hpp"
#include "engine/contact/law.hpp"
#include "engine/contact_list.hpp"
#include "engine/materials.hpp"
#include "engine/particles.hpp"
#include "engine/periodic_cell.hpp"

namespace dssi {

using ContactForceFn = void (*)(Particles& p, const PairTable& table, ContactList& list,
                                double dt, int threads);

// The contact kernel specialised on the given physics, chosen once per run; `periodic`: the
// kernel of a periodic cell (images, streaming velocities, the cell's sums).
ContactForceFn select_contact_kernel(const contact::Features& f, bool periodic = false);

// The generic kernel with every slot compiled in (run-time switches on the parameters only),
// for measuring what the specialisation saves.
ContactForceFn generic_contact_kernel(bool periodic = false);

// The magnitude of each listed pair's contact force at the current state (0 for pairs apart), in
// pair order, leaving the pairs' history as it is: for output, not for stepping.
std::vector<double> contact_force_magnitudes(const Particles& p, const PairTable& table,
                                             const ContactList& list, double dt);

// Bond b's state now and what it transmits, advancing the history it is given (the bond's own,
// or copies that leave it as it is). du: how much the surface gap has closed since the bond was
// made (negative in tension).
struct BondEvaluation {
  contact::ContactState s;
  contact::PairForce f;
  double du = 0;
};
BondEvaluation evaluate_bond(const Particles& p, const PairTable& table, const BondList& bonds, std::size_t b, double dt,
                             const CellFrame* cell, double& xi, double& rotation);

// Forces of tension-compression bonds; flags bonds whose strength is exceeded in `broken`.
// `cell`: a periodic cell's, for the nearest image and the streaming velocity.
void compute_bond_forces(const Particles& p, const PairTable& table, BondList& bonds, double dt,
                         int threads = 0, const CellFrame* cell = nullptr);

// The bonds' share of a periodic cell's sums (engine/periodic_cell.hpp): their forces of this
// step on their nearest-image branches, and their normal springs' and dashpots' affine
// response, summed in bond order.
void add_bond_cell_sums(const Particles& p, const PairTable& table, const BondList& bonds, const CellFrame& cell,
                        double* sums);

}  // namespace dssi

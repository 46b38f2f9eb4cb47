#pragma once
// The force pass: one parallel loop over particles i computing every pair (i, j) of i's list.
// Each pair writes i's share straight into i's force accumulators (only i's thread touches
// them) and j's share into the pair's own slot, gathered later in a fixed order. No atomics, no
// critical sections, no dependence on the thread count.
#include "engine/bond_list.hpp"
#include "engine/contact/law.hpp"
#include "engine/contact_list.hpp"
#include "engine/materials.hpp"
#include "engine/particles.hpp"

namespace dssi {

using ContactForceFn = void (*)(Particles& p, const PairTable& table, ContactList& list,
                                double dt);

// The contact kernel specialised on the given physics, chosen once per run.
ContactForceFn select_contact_kernel(const contact::Features& f);

// The generic kernel with every slot compiled in (run-time switches on the parameters only),
// for measuring what the specialisation saves.
ContactForceFn generic_contact_kernel();

// Forces of tension-compression bonds; flags bonds whose strength is exceeded in `broken`.
void compute_bond_forces(const Particles& p, const PairTable& table, BondList& bonds, double dt);

}  // namespace dssi

#pragma once
// What every slot's force function sees of one touching pair this step.
#include "engine/contact/geometry.hpp"

namespace dssi::contact {

struct ContactState {
  Kinematics k;
  double overlap = 0;      // r_i + r_j - distance (> 0)
  double dt = 0;
  double m_eff = 0;        // m_i m_j / (m_i + m_j); m_free against a fixed disk (models that ask)
  double inertia_eff = 0;  // the same for the moments of inertia (models that ask)
};

// The critical step's view of one model at one pair: the linear stiffness it adds to a dense
// packing's highest mode, and the damping ratio of that stiffness.
struct StiffnessBound {
  double stiffness = 0;
  double damping_ratio = 0;
};

// A normal model's response to a small change of overlap at the present state: dF/du and the
// dashpot's dF/dv, for a periodic cell's servo gain.
struct Tangent {
  double stiffness = 0, dashpot = 0;
};

// A normal model's conservative part at the present overlap: the spring's force and the energy
// it stores (the energy ledger's split of a contact's force, engine/energy_ledger.hpp).
struct Elastic {
  double force = 0, energy = 0;
};

}  // namespace dssi::contact

#pragma once
// Everything the engine needs to run: plain data, built by the runner from a scene file or by a
// test directly. The engine never reads files.
#include <optional>
#include <string>
#include <vector>

#include "engine/integrate.hpp"
#include "engine/loads.hpp"
#include "engine/materials.hpp"
#include "engine/particles.hpp"
#include "engine/periodic_cell.hpp"
#include "engine/wall.hpp"

namespace dssi {

// Contact and bond state carried over from a saved run, so that it resumes exactly.
struct SavedContact {
  std::uint32_t i = 0, j = 0;  // i < j
  double tangential = 0, rolling = 0;
};
struct SavedBond {
  std::uint32_t i = 0, j = 0;  // i < j
  double rest_gap = 0, tangential = 0, rolling = 0;
};
// A flat wall's contact history with particle i, by the wall's name.
struct SavedWallContact {
  std::string wall;
  std::uint32_t i = 0;
  double tangential = 0, rolling = 0;
};

// A flat wall where an interrupted run's checkpoint found it, by name.
struct SavedWallMotion {
  std::string wall;
  double ax = 0, ay = 0, bx = 0, by = 0, vx = 0, vy = 0;  // its ends (or point) and velocity
  double ux = 0, uy = 0;                                  // its displacement since the start
  double servo_stiffness = 0;                             // a servo's last gain
};

// Where an interrupted run stood at its checkpoint, beyond what a state carries: the world
// starts at that step, with the run's own references, so that it goes on as it would have.
struct ResumePoint {
  std::uint64_t step = 0;
  std::uint64_t escaped = 0;
  std::vector<double> x0, y0;                   // per particle: the reference positions
  std::vector<std::int32_t> image_x, image_y;   // per particle: a periodic cell's wraps
  double cell_length0[2] = {0, 0};              // a periodic cell's lengths at the start
  std::vector<SavedWallMotion> walls;
  // the world's order at the checkpoint (World::ids): a resumed run must sum in the same order
  std::vector<std::uint32_t> order;
};

struct Scene {
  double thickness = 1.0;  // out-of-plane thickness (m): mass = rho * pi r^2 * thickness
  Gravity gravity;
  double dt = 0;
  double skin = 0;            // neighbour-list skin (m); 0 = search every step
  double bond_tolerance = 0.01;  // bonds form where the gap <= tolerance * smaller radius
  bool allow_unstable_dt = false;
  // Keep the energy ledger (engine/energy_ledger.hpp): costs a second evaluation of every
  // contact per step, and changes no result.
  bool energy = false;
  // Keep the particles in spatial order inside the engine (engine/spatial_order.hpp): faster
  // for a generated bed, and invisible outside it (World::ids maps the engine's order to the
  // scene's). It changes the order of the force sums, so the last bits of a trajectory.
  bool spatial_order = false;
  // In spatial order, every this many steps (0: never) the engine reads how far a flow has
  // mixed the order (spatial_disorder) and sorts the particles again past kReorderDisorder:
  // an open scene without the energy ledger only (World::reorder_due says why).
  std::uint64_t reorder_every = 0;
  // Optional simulation domain: a particle that leaves it is frozen where it is (made a fixed
  // particle) and counted, so that a grain falling away forever costs nothing (and does not force
  // a contact search every step).
  bool has_domain = false;
  double domain_lower[2] = {0, 0}, domain_upper[2] = {0, 0};
  std::vector<Material> materials;
  std::vector<PairOverride> pairs;
  std::vector<std::string> groups;  // group names, indexed by Particles::group
  Particles particles;
  std::vector<GroupLoad> loads;
  std::vector<GroupMotion> motions;
  std::vector<Wall> walls;
  PeriodicCell periodic;  // no axis periodic by default
  // a periodic cell where a saved run left it (lengths, rates, servo gains, particle images);
  // empty: the cell as `periodic` gives it
  std::optional<CellState> saved_cell;
  std::vector<SavedContact> contact_history;  // applied to the first contact list
  std::vector<SavedWallContact> wall_history;  // applied to the walls of the same names
  // Particles [0, restored_particles) come from a saved state: their bonds are saved_bonds, and
  // new bonds are made only for pairs involving a later particle.
  std::size_t restored_particles = 0;
  std::vector<SavedBond> saved_bonds;
  std::optional<ResumePoint> resume;  // set by `dssi run --resume` only
};

}  // namespace dssi

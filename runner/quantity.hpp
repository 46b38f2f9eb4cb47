#pragma once
// The recorded quantities of series.csv: their grammar (kinetic_energy, contacts.<a>.<b>,
// group.<name>.<field>, particle.<index>.<field>, ...) and their evaluation on a world, side by
// side, so that a new quantity is added in one place.
#include <cstddef>
#include <cstdint>
#include <map>
#include <optional>
#include <span>
#include <string>

#include "engine/world.hpp"

namespace dssi::runner {

using NameIds = std::map<std::string, std::uint16_t>;

enum class Field { x, y, vx, vy, omega, theta, ux, uy, fx, fy, torque, height, width, stress, pressure };

struct Quantity {
  enum class Kind {
    kinetic_energy, kinetic_energy_rattlers, potential_energy, contacts, bonds, group, particle, contacts_between, max_overlap, wall, cell,
    energy
  };
  Kind kind = Kind::kinetic_energy;
  std::size_t index = 0;   // group id, particle id, wall index, cell field (kCellFields) or energy field
  std::size_t index2 = 0;  // second group of contacts_between
  Field field = Field::x;
  std::string column;     // CSV column name
};

// The quantity `name` names, given the scene's groups, particle count and flat walls; nullopt
// with `why`. A wall's fields: fx, fy (the force the particles put on it, N per unit thickness),
// ux, uy (its displacement), pressure (|F . n| over its loaded length and the thickness) and,
// for a segment, stress (over its length).
// The periodic cell's: cell.lx, cell.ly (its lengths, m), cell.ex, cell.ey (L / L0 - 1) and, on
// a cell periodic on both axes, cell.sxx, cell.syy, cell.sxy (the contacts' Love-Weber stress,
// compression positive, Pa). A particle's x, y are where it is in the cell; ux, uy its
// displacement with the wraps undone.
// The energy ledger's (engine/energy_ledger.hpp), which the scene keeps only when one is
// recorded: energy.kinetic, .elastic (contacts and wall contacts), .bonds, the dissipated
// .normal_damping, .tangential_damping, .friction, .rolling, .bond_breakage and their sum
// .dissipated, the work done on the particles by .gravity, .loads, .motion, .walls and its sum
// .work, and .total (stored + dissipated - work, constant where the books close). They refer to
// the last step's force evaluation, one step before the row's time, and are nan in a row
// recorded before the first step.
std::optional<Quantity> parse_quantity(const std::string& name, const NameIds& groups, std::size_t particles,
                                       std::string& why, std::span<const Wall> walls = {},
                                       const PeriodicCell& cell = {});

// Value of one recorded quantity. Kinematic fields of a group are means over its particles;
// force fields (fx, fy, torque) are sums, the group's resultant. Energies use the half-step
// velocities the leapfrog scheme holds and count only particles that can move.
double evaluate(const Quantity& q, const World& w);

// Touching contacts; with groups a and b, only those between a particle of a and one of b.
std::size_t touching_contacts(const World& w);
std::size_t touching_contacts_between(const World& w, std::size_t a, std::size_t b);

}  // namespace dssi::runner

#pragma once
// Tension-compression bonds (seed paper fig. 1b): made once, between particles of two bonded
// materials whose surfaces are within a tolerance, and kept until they break. The normal force
// follows the change of the surface gap from its value at creation, so a bond starts unloaded
// whether its disks touched or stood a hair apart.
#include <cstdint>
#include <vector>

#include "engine/cell_grid.hpp"
#include "engine/materials.hpp"
#include "engine/particles.hpp"

namespace dssi {

class BondList {
 public:
  std::vector<std::uint32_t> i, j;  // i < j
  std::vector<double> rest_gap;     // surface gap at creation
  std::vector<double> tangential, rolling;  // history
  std::vector<double> fj_x, fj_y, ti, tj;   // per-step outputs: force on j, torques on i and j
  std::vector<std::uint8_t> broken;         // set by the force pass, acted on after the step

  [[nodiscard]] std::size_t size() const { return i.size(); }
  [[nodiscard]] bool empty() const { return i.empty(); }
  // Is there a bond between a and b (a < b)?
  [[nodiscard]] bool bonded(std::uint32_t a, std::uint32_t b) const;

  void add(std::uint32_t a, std::uint32_t b, double gap);
  // Rebuilds the per-particle index; call after adding or removing bonds.
  void index(std::size_t n_particles);
  // Orders the bonds by (i, j); call index() after.
  void sort_by_pair();
  // Drops broken bonds, keeping the order of the rest; returns how many were dropped.
  std::size_t remove_broken(std::size_t n_particles);

  // Per-particle index: entries [p_offset[p], p_offset[p+1]) list p's bonds as
  // (partner, 2 * bond + side) sorted by partner; side 0 means p is the bond's i.
  std::vector<std::uint32_t> p_offset, p_partner, p_entry;
};

// Bonds every pair of particles whose materials form bonds and whose surface gap is at most
// `tolerance` times the smaller radius (overlapping pairs included).
// Pairs of two `restored` particles (empty: none) are left out: they came bonded, or not, from a
// saved state. In a periodic cell (`wrap`) pairs are found across
// its seams, to the nearest image; the particles must lie inside it. `threads` bins them (0:
// OpenMP's default).
BondList make_bonds(const Particles& p, const PairTable& table, double tolerance, CellGrid& grid, int threads,
                    const std::vector<std::uint8_t>& restored = {}, const GridWrap& wrap = {});

}  // namespace dssi

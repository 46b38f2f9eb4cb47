#pragma once
// Persistent list of neighbour pairs (i < j) with their contact history.
//
// Pairs are all those within r_i + r_j + skin when the list was built; the list stays valid until
// some particle has moved more than skin / 2 since then (a Verlet list over the paper's cell
// grid; skin = 0 rebuilds every step, as the paper does). A pair that is not touching carries
// zero history; history survives exactly as long as the contact does.
//
// Layout for a race-free, thread-count-independent force pass:
//  - pairs are grouped by their first particle i (CSR `offset`), sorted by j within i;
//  - particles fall into blocks of 2^block_bits consecutive indices, the force pass's unit of
//    work; the block size depends on the particle count only (pair_block_bits). A pair whose j
//    lies in i's block is "local": the block's one thread adds j's share to j's accumulators
//    directly. A pair that reaches into a later block is "remote": j's share goes to the pair's
//    slot, gathered later, per particle, through the transposed index `by_partner` in
//    ascending slot order. Since j > i and partners are sorted, a particle's local pairs come
//    first: [offset[i], split[i]) local, [split[i], offset[i+1]) remote, and remote pair c has
//    slot slot_base[i] + (c - split[i]).
//  The blocks, not the threads, fix every sum's order, so results do not depend on the thread
//  count; in a spatially ordered packing most pairs are local and need neither slot nor gather.
#include <cstdint>
#include <vector>

#include "engine/block_shares.hpp"
#include "engine/cell_grid.hpp"
#include "engine/particles.hpp"

namespace dssi {

class BondList;

// A periodic cell as the force pass sees it this step: its period per axis (0 where open) and
// the streaming field's strain rate (engine/periodic_cell.hpp).
struct CellFrame {
  double period[2] = {0, 0};
  double strain_rate[2] = {0, 0};
};

// log2 of the particles per block of the force pass for n particles: blocks of 256 to 4096
// particles, at least 16 of them once they grow past 256. Larger blocks keep more pairs inside
// one (at 10^5 disks 4,096 a block left 5,559 of 260,564 pairs crossing blocks, 1,024 left
// 12,712, and ran 1.08-1.12x slower on one thread); 16 are enough for the dynamic shares to
// balance a few threads (docs/performance.md, "Larger force-pass blocks"). A function of n
// alone: the blocks fix the order of every sum, so they must not depend on the thread count.
std::uint32_t pair_block_bits(std::size_t n);

struct ContactList {
  std::vector<std::uint32_t> offset;   // size n + 1
  std::vector<std::uint32_t> partner;  // j of each pair
  std::uint32_t block_bits = 8;          // blocks of 2^block_bits particles
  std::vector<std::uint32_t> split;      // per particle: its first remote pair
  std::vector<std::uint32_t> slot_base;  // per particle: the slot of its first remote pair
  std::vector<double> tangential;      // history xi (empty when the scene has no friction)
  std::vector<double> rolling;         // EPSD rotation history (empty unless EPSD is used)
  // per-step outputs of the force pass for remote pairs: force and torque on the partner j
  std::vector<double> fj_x, fj_y, tj;
  // transposed index: slots of the remote pairs in which particle j is the partner, ascending
  std::vector<std::uint32_t> by_partner_offset, by_partner;
  // positions at the last build, for the skin criterion
  ParticleArray<double> x_built, y_built;  // (engine/staggered_allocator.hpp)
  std::uint64_t builds = 0;
  // Periodic cells (engine/periodic_cell.hpp): per pair, the image of j that i touches, in cell
  // lengths along x and y (empty when no axis is periodic); the cell as this step's force pass
  // sees it; and that pass's per-block sums (kCellSums each).
  std::vector<std::int8_t> image_x, image_y;
  // the pairs in which each particle is the partner j, ascending (periodic cells only: a
  // particle wrapped across a seam renumbers the images of all its pairs)
  std::vector<std::uint32_t> as_partner_offset, as_partner;
  CellFrame cell;
  bool cell_servo = false;  // the force pass sums the servo's response too
  std::vector<double> cell_sums;
  // Which thread runs which block in the force pass and the update: scheduling only, never a
  // result, so it may change in a pass that reads the list as const (engine/block_shares.hpp).
  mutable BlockShares shares;

  [[nodiscard]] std::size_t size() const { return partner.size(); }
  [[nodiscard]] bool periodic() const { return !image_x.empty(); }
  // The branch vector from i to the image of j that pair c joins.
  [[nodiscard]] double shift_x(std::uint32_t c) const { return image_x.empty() ? 0.0 : image_x[c] * cell.period[0]; }
  [[nodiscard]] double shift_y(std::uint32_t c) const { return image_y.empty() ? 0.0 : image_y[c] * cell.period[1]; }
};

// Calls fn(i, j, c) for every listed pair, i < j, c its index in the list, in list order.
template <class Fn>
inline void for_each_pair(const ContactList& l, Fn&& fn) {
  for (std::uint32_t i = 0; i + 1 < l.offset.size(); ++i)
    for (std::uint32_t c = l.offset[i]; c < l.offset[i + 1]; ++c) fn(i, l.partner[c], c);
}

// Whether listed pair c (i, j) touches now, with its squared distance: the one test of every
// reader of "touching" (for_each_touching, touching_share).
inline bool pair_touches(const Particles& p, const ContactList& l, std::uint32_t i, std::uint32_t j, std::uint32_t c,
                         double& d2) {
  const double dx = p.x[j] - p.x[i] + l.shift_x(c), dy = p.y[j] - p.y[i] + l.shift_y(c);
  const double reach = p.radius[i] + p.radius[j];
  d2 = dx * dx + dy * dy;
  return d2 < reach * reach;
}

// Calls fn(i, j, c, d2) for the listed pairs whose disks overlap now (d2: the squared centre
// distance, to j's image in a periodic cell), by the contact kernel's own test.
template <class Fn>
inline void for_each_touching(const Particles& p, const ContactList& l, Fn&& fn) {
  for_each_pair(l, [&](std::uint32_t i, std::uint32_t j, std::uint32_t c) {
    double d2 = 0;
    if (pair_touches(p, l, i, j, c, d2)) fn(i, j, c, d2);
  });
}

struct ContactListOptions {
  double skin = 0;
  bool tangential_history = false;
  bool rolling_history = false;
  int threads = 0;  // 0: OpenMP's default
  // periodic axes: pairs are found across the cell's seams, to the nearest image (the particles
  // must lie inside the cell, and it must span at least 3 search cells on each such axis)
  GridWrap wrap = {};
};

// Rebuilds the pair list from the particles' current positions, carrying over the history of
// pairs that were in the old list. Pairs of two fixed particles and bonded pairs are left out.
void rebuild_contact_list(const Particles& p, const ContactListOptions& opt,
                          const BondList* bonds, CellGrid& grid, ContactList& list);

}  // namespace dssi

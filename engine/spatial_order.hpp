#pragma once
// Spatial order: the engine keeps particles in an order of its own, in which neighbours in
// space are neighbours in memory, and maps it to the order the scene gave them (their ids).
//
// Why: the force pass works on blocks of consecutive particles (contact_list.hpp), and a pair
// whose two disks lie in different blocks costs a slot and a gather; the kernel also reads j's
// state at random addresses when j is far away in memory. A bed made by a generator is stored
// in placement order, in which most pairs cross blocks.
//
// The order: square cells of the largest diameter (+ skin) are grouped in square tiles of
// about one force-pass block; tiles follow a Hilbert curve, so that consecutive blocks are
// neighbours, and cells inside a tile go row by row, so that a particle's neighbours sit at
// regular offsets (a Hilbert curve down to single cells ran the benchmark bed 4 % slower than
// its stored row order, tiles of 16 or 32 cells 2 %: docs/performance.md). Except the tile's
// rim, the cells that border a tile earlier on the curve: they go first (row by row too). Their
// disks are the partners that pairs from earlier blocks reach, and on two threads those the
// other thread's pairs reach: it reads their lines in the force pass, and the update's stores to
// them then wait for its copies to be invalidated. Row by row a rim column put one such disk on
// each cache line; packed, 8 share one (10^4 disks on two threads, cores far apart: 1.12x; one
// thread: no change; docs/performance.md, "The tile's rim first"). Within a cell by position.
// All of it is a function of where the particles are, not of the order they came in, so a scene
// and a shuffled copy of it run the same arithmetic and give the same bits.
#include <cstdint>
#include <vector>

#include "engine/particles.hpp"

namespace dssi {

// Index of cell (x, y) along the Hilbert curve that fills a side x side grid (side a power of
// two): consecutive indices are edge-adjacent cells.
std::uint64_t hilbert_index(std::uint32_t side, std::uint32_t x, std::uint32_t y);

// The particles' ids in spatial order: order[k] is the particle that goes to place k. `tile`:
// cells a side of a tile (rounded down to a power of two, at most 64).
std::vector<std::uint32_t> spatial_order(const Particles& p, double cell, std::uint32_t tile);

// How far the particles' order has drifted from spatial_order's: the share of consecutive
// pairs (k, k + 1) that spatial_order would put the other way round. 0 right after a sort; a
// particle that moved into another cell makes about two. A function of the positions and the
// order alone (not of when the contact list was built), so a resumed run reads the same.
double spatial_disorder(const Particles& p, double cell, std::uint32_t tile);

// The inverse permutation: inverse(order)[order[k]] = k.
std::vector<std::uint32_t> inverse_order(const std::vector<std::uint32_t>& order);

// Moves every array of p so that new[k] = old[order[k]].
void permute_particles(Particles& p, const std::vector<std::uint32_t>& order);

// The same for any per-particle array.
template <class T, class A>
void permute(std::vector<T, A>& v, const std::vector<std::uint32_t>& order) {
  if (v.empty()) return;
  std::vector<T, A> out(order.size());
  for (std::size_t k = 0; k < order.size(); ++k) out[k] = v[order[k]];
  v.swap(out);
}

}  // namespace dssi

#pragma once
// Uniform grid of square cells sized by the largest particle (seed paper, section 2, after
// Munjiza 2012 / Nery 2018): with cell >= max(r_i + r_j) + skin, every pair that can touch lies
// in the same or an adjacent cell.
#include <cstdint>
#include <vector>

#include "engine/particles.hpp"

namespace dssi {

struct CellRange {
  std::uint32_t begin = 0, end = 0;  // into CellGrid::members
};

// Dense while the bounding box holds at most 8 cells per particle: every cell has a slot,
// looked up directly. Sparse beyond that (a grain fallen far away would otherwise make the grid
// huge): only occupied cells are stored, as sorted keys, looked up by binary search. The cell
// size never grows, so the search cost stays linear in the number of particles either way.
struct CellGrid {
  double x0 = 0, y0 = 0, cell = 1;
  std::int64_t nx = 1, ny = 1;
  bool sparse = false;
  std::vector<std::uint32_t> cell_start;    // dense: nx*ny + 1 offsets; sparse: one per occupied cell + 1
  std::vector<std::int64_t> occupied;       // sparse: keys y * nx + x of occupied cells, ascending
  std::vector<std::uint32_t> members;       // particle ids, ascending within a cell

  [[nodiscard]] std::int64_t cx(double x) const;
  [[nodiscard]] std::int64_t cy(double y) const;
  // The particles of cell (x, y); empty outside the grid.
  [[nodiscard]] CellRange range(std::int64_t x, std::int64_t y) const;
};

// Bins all particles into square cells of side `cell`.
void bin_particles(const Particles& p, double cell, CellGrid& grid, int threads = 0);

// Largest diameter in the scene: the paper's cell size.
double max_diameter(const Particles& p);

}  // namespace dssi

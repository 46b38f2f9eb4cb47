#pragma once
// Uniform grid of square cells sized by the largest particle (seed paper, section 2, after
// Munjiza 2012 / Nery 2018): with cell >= max(r_i + r_j) + skin, every pair that can touch lies
// in the same or an adjacent cell.
#include <cstdint>
#include <vector>

#include "engine/particles.hpp"

namespace dssi {

struct CellGrid {
  double x0 = 0, y0 = 0, cell = 1;
  std::int64_t nx = 1, ny = 1;
  std::vector<std::uint32_t> cell_start;  // nx*ny + 1 offsets into `members`
  std::vector<std::uint32_t> members;     // particle ids, ascending within a cell
  std::vector<std::uint32_t> cell_of;     // cell id of each particle

  [[nodiscard]] std::int64_t cx(double x) const;
  [[nodiscard]] std::int64_t cy(double y) const;
};

// Bins all particles into cells of at least `min_cell`. The grid covers the particles' bounding
// box; when that box is so sparse that cells would outnumber particles many times over (a disk
// flung far away), the cells are enlarged, which stays correct and bounds the memory.
void bin_particles(const Particles& p, double min_cell, CellGrid& grid);

// Largest diameter in the scene: the paper's cell size.
double max_diameter(const Particles& p);

}  // namespace dssi

#pragma once
// Uniform grid of square cells sized by the largest particle (seed paper, section 2, after
// Munjiza 2012 / Nery 2018): with cell >= max(r_i + r_j) + skin, every pair that can touch lies
// in the same or an adjacent cell.
#include <algorithm>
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
// On a periodic axis the grid spans the cell exactly: floor(L / cell) >= 3 cells, the last one
// wider by the remainder, and the neighbours of its edge cells wrap around.
struct CellGrid {
  double x0 = 0, y0 = 0, cell = 1;
  std::int64_t nx = 1, ny = 1;
  bool sparse = false;
  bool wrap_x = false, wrap_y = false;
  std::vector<std::uint32_t> cell_start;    // dense: nx*ny + 1 offsets; sparse: one per occupied cell + 1
  std::vector<std::int64_t> occupied;       // sparse: keys y * nx + x of occupied cells, ascending
  std::vector<std::uint32_t> members;       // particle ids, ascending within a cell

  [[nodiscard]] std::int64_t cx(double x) const;
  [[nodiscard]] std::int64_t cy(double y) const;
  // The particles of cell (x, y); empty outside the grid.
  [[nodiscard]] CellRange range(std::int64_t x, std::int64_t y) const;
};

// Calls fn(x, y) for each cell of the 3 x 3 block around cell (cx, cy) that lies in a grid of
// nx x ny cells, row by row: with cells at least one interaction range wide, every partner of a
// point in (cx, cy) lies in one of them.
template <class Fn>
inline void for_each_neighbour_cell(std::int64_t cx, std::int64_t cy, std::int64_t nx, std::int64_t ny, Fn&& fn) {
  for (std::int64_t y = std::max<std::int64_t>(cy - 1, 0); y <= std::min(cy + 1, ny - 1); ++y)
    for (std::int64_t x = std::max<std::int64_t>(cx - 1, 0); x <= std::min(cx + 1, nx - 1); ++x) fn(x, y);
}

// Calls fn(j) for every particle j binned in the 3 x 3 cells around the point (x, y), in cell
// order and ascending within a cell.
template <class Fn>
inline void for_each_near(const CellGrid& g, double x, double y, Fn&& fn) {
  for_each_neighbour_cell(g.cx(x), g.cy(y), g.nx, g.ny, [&](std::int64_t cx, std::int64_t cy) {
    const CellRange cell = g.range(cx, cy);
    for (std::uint32_t k = cell.begin; k < cell.end; ++k) fn(g.members[k]);
  });
}

// The neighbour cells of (cx, cy) on a grid whose axes may wrap: fn(x, y, sx, sy) with sx, sy
// the image (-1, 0, +1 cell lengths) at which that cell's particles lie next to (cx, cy).
template <class Fn>
inline void for_each_neighbour_cell_image(const CellGrid& g, std::int64_t cx, std::int64_t cy, Fn&& fn) {
  for (std::int64_t dy = -1; dy <= 1; ++dy) {
    std::int64_t y = cy + dy;
    int sy = 0;
    if (y < 0 || y >= g.ny) {
      if (!g.wrap_y) continue;
      sy = y < 0 ? -1 : 1;
      y -= sy * g.ny;
    }
    for (std::int64_t dx = -1; dx <= 1; ++dx) {
      std::int64_t x = cx + dx;
      int sx = 0;
      if (x < 0 || x >= g.nx) {
        if (!g.wrap_x) continue;
        sx = x < 0 ? -1 : 1;
        x -= sx * g.nx;
      }
      fn(x, y, sx, sy);
    }
  }
}

// Calls fn(j, sx, sy) for every particle j binned around the point (x, y), with the image of j
// that lies next to it.
template <class Fn>
inline void for_each_near_image(const CellGrid& g, double x, double y, Fn&& fn) {
  if (!g.sparse && !g.wrap_x && !g.wrap_y) {
    // a dense grid without wraps: a row's three cells are consecutive in cell_start, so their
    // members are one run, in the same order as cell by cell (a lookup a row, not a cell)
    const std::int64_t cx = g.cx(x), cy = g.cy(y);
    const auto x_lo = static_cast<std::size_t>(std::max<std::int64_t>(cx - 1, 0));
    const auto x_hi = static_cast<std::size_t>(std::min(cx + 1, g.nx - 1));
    for (std::int64_t row = std::max<std::int64_t>(cy - 1, 0); row <= std::min(cy + 1, g.ny - 1); ++row) {
      const auto first = static_cast<std::size_t>(row * g.nx);
      for (std::uint32_t k = g.cell_start[first + x_lo]; k < g.cell_start[first + x_hi + 1]; ++k) fn(g.members[k], 0, 0);
    }
    return;
  }
  for_each_neighbour_cell_image(g, g.cx(x), g.cy(y), [&](std::int64_t cx, std::int64_t cy, int sx, int sy) {
    const CellRange cell = g.range(cx, cy);
    for (std::uint32_t k = cell.begin; k < cell.end; ++k) fn(g.members[k], sx, sy);
  });
}

// The periodic axes a grid wraps: their lower edge and length.
struct GridWrap {
  bool axis[2] = {false, false};
  double lower[2] = {0, 0}, length[2] = {0, 0};
};

// Bins all particles into square cells of side `cell`; along a wrapped axis the grid spans the
// cell [lower, lower + length) instead of the particles' extent (they must lie inside it).
void bin_particles(const Particles& p, double cell, CellGrid& grid, int threads, const GridWrap& wrap = {});

// Largest diameter in the scene: the paper's cell size.
double max_diameter(const Particles& p);

}  // namespace dssi

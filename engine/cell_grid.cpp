#include "engine/cell_grid.hpp"

#include "engine/parallel.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace dssi {

std::int64_t CellGrid::cx(double x) const {
  return std::clamp<std::int64_t>(static_cast<std::int64_t>((x - x0) / cell), 0, nx - 1);
}
std::int64_t CellGrid::cy(double y) const {
  return std::clamp<std::int64_t>(static_cast<std::int64_t>((y - y0) / cell), 0, ny - 1);
}

double max_diameter(const Particles& p) {
  double r = 0;
  for (double ri : p.radius) r = std::max(r, ri);
  return 2 * r;
}

void bin_particles(const Particles& p, double min_cell, CellGrid& grid) {
  const std::size_t n = p.size();
  double xmin = std::numeric_limits<double>::max(), ymin = xmin;
  double xmax = std::numeric_limits<double>::lowest(), ymax = xmax;
#pragma omp parallel for schedule(static) reduction(min : xmin, ymin) reduction(max : xmax, ymax) if (worth_parallel(n))
  for (std::size_t i = 0; i < n; ++i) {
    xmin = std::min(xmin, p.x[i]);
    xmax = std::max(xmax, p.x[i]);
    ymin = std::min(ymin, p.y[i]);
    ymax = std::max(ymax, p.y[i]);
  }
  if (n == 0) xmin = xmax = ymin = ymax = 0;
  grid.x0 = xmin;
  grid.y0 = ymin;
  grid.cell = min_cell > 0 ? min_cell : 1.0;
  const double max_cells = 8.0 * static_cast<double>(n) + 64.0;
  for (;;) {
    const double fx = std::floor((xmax - xmin) / grid.cell) + 1;
    const double fy = std::floor((ymax - ymin) / grid.cell) + 1;
    if (fx * fy <= max_cells) {
      grid.nx = static_cast<std::int64_t>(fx);
      grid.ny = static_cast<std::int64_t>(fy);
      break;
    }
    grid.cell *= 2;
  }
  const auto ncell = static_cast<std::size_t>(grid.nx * grid.ny);
  grid.cell_start.assign(ncell + 1, 0);
  grid.cell_of.resize(n);
  grid.members.resize(n);
  // Counting sort by cell, in particle order, so each cell lists its members ascending and the
  // whole layout is independent of the thread count.
  for (std::size_t i = 0; i < n; ++i) {
    const auto c = static_cast<std::uint32_t>(grid.cy(p.y[i]) * grid.nx + grid.cx(p.x[i]));
    grid.cell_of[i] = c;
    ++grid.cell_start[c + 1];
  }
  for (std::size_t c = 0; c < ncell; ++c) grid.cell_start[c + 1] += grid.cell_start[c];
  std::vector<std::uint32_t> fill(grid.cell_start.begin(), grid.cell_start.end() - 1);
  for (std::size_t i = 0; i < n; ++i) grid.members[fill[grid.cell_of[i]]++] = static_cast<std::uint32_t>(i);
}

}  // namespace dssi

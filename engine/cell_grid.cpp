#include "engine/cell_grid.hpp"

#include "engine/parallel.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

namespace dssi {

namespace {
// Cell coordinate, clamped to [0, n - 1]; a NaN (a run blowing up) lands in cell 0 instead of
// being cast to an integer, which is undefined.
std::int64_t cell_coordinate(double offset, double cell, std::int64_t n) {
  const double c = offset / cell;
  if (!(c >= 0)) return 0;
  if (c >= static_cast<double>(n - 1)) return n - 1;
  return static_cast<std::int64_t>(c);
}
}  // namespace

std::int64_t CellGrid::cx(double x) const { return cell_coordinate(x - x0, cell, nx); }
std::int64_t CellGrid::cy(double y) const { return cell_coordinate(y - y0, cell, ny); }

double max_diameter(const Particles& p) {
  double r = 0;
  for (double ri : p.radius) r = std::max(r, ri);
  return 2 * r;
}

CellRange CellGrid::range(std::int64_t x, std::int64_t y) const {
  if (x < 0 || y < 0 || x >= nx || y >= ny) return {};
  const std::int64_t key = y * nx + x;
  if (!sparse) {
    const auto c = static_cast<std::size_t>(key);
    return {cell_start[c], cell_start[c + 1]};
  }
  const auto it = std::lower_bound(occupied.begin(), occupied.end(), key);
  if (it == occupied.end() || *it != key) return {};
  const auto k = static_cast<std::size_t>(it - occupied.begin());
  return {cell_start[k], cell_start[k + 1]};
}

void bin_particles(const Particles& p, double cell, CellGrid& grid, int threads, const GridWrap& wrap) {
  const std::size_t n = p.size();
  double xmin = std::numeric_limits<double>::max(), ymin = xmin;
  double xmax = std::numeric_limits<double>::lowest(), ymax = xmax;
  auto extend = [&p](std::size_t i, double& x0, double& x1, double& y0, double& y1) {
    x0 = std::min(x0, p.x[i]);
    x1 = std::max(x1, p.x[i]);
    y0 = std::min(y0, p.y[i]);
    y1 = std::max(y1, p.y[i]);
  };
  if (run_parallel(n, threads)) {
#pragma omp parallel for schedule(static) reduction(min : xmin, ymin) reduction(max : xmax, ymax) num_threads(thread_count(threads))
    for (std::size_t i = 0; i < n; ++i) extend(i, xmin, xmax, ymin, ymax);
  } else {
    for (std::size_t i = 0; i < n; ++i) extend(i, xmin, xmax, ymin, ymax);
  }
  if (n == 0) xmin = xmax = ymin = ymax = 0;
  grid.x0 = xmin;
  grid.y0 = ymin;
  grid.cell = cell > 0 ? cell : 1.0;
  double fx = std::floor((xmax - xmin) / grid.cell) + 1;
  double fy = std::floor((ymax - ymin) / grid.cell) + 1;
  grid.wrap_x = wrap.axis[0];
  grid.wrap_y = wrap.axis[1];
  // a wrapped axis: whole cells over the cell's length (the caller checked there are >= 3)
  if (wrap.axis[0]) {
    grid.x0 = wrap.lower[0];
    fx = std::floor(wrap.length[0] / grid.cell);
  }
  if (wrap.axis[1]) {
    grid.y0 = wrap.lower[1];
    fy = std::floor(wrap.length[1] / grid.cell);
  }
  // Keys y * nx + x must fit in 63 bits. Only a run that is blowing up (positions of 1e100 and
  // beyond, or non-finite) gets here; it stays defined with coarser cells until the blow-up
  // check stops it.
  if (!std::isfinite(fx * fy)) fx = fy = 1;
  while (fx * fy > 1e18) {
    grid.cell *= 1e3;
    fx = wrap.axis[0] ? std::max(1.0, std::floor(wrap.length[0] / grid.cell)) : std::floor((xmax - xmin) / grid.cell) + 1;
    fy = wrap.axis[1] ? std::max(1.0, std::floor(wrap.length[1] / grid.cell)) : std::floor((ymax - ymin) / grid.cell) + 1;
  }
  grid.nx = static_cast<std::int64_t>(fx);
  grid.ny = static_cast<std::int64_t>(fy);
  grid.sparse = fx * fy > 8.0 * static_cast<double>(n) + 64.0;
  grid.members.resize(n);
  std::vector<std::int64_t> key(n);
  for (std::size_t i = 0; i < n; ++i) key[i] = grid.cy(p.y[i]) * grid.nx + grid.cx(p.x[i]);

  if (!grid.sparse) {
    // counting sort by cell, in particle order: each cell lists its members ascending, and the
    // layout is independent of the thread count
    const auto ncell = static_cast<std::size_t>(grid.nx * grid.ny);
    grid.cell_start.assign(ncell + 1, 0);
    grid.occupied.clear();
    for (std::size_t i = 0; i < n; ++i) ++grid.cell_start[static_cast<std::size_t>(key[i]) + 1];
    for (std::size_t c = 0; c < ncell; ++c) grid.cell_start[c + 1] += grid.cell_start[c];
    std::vector<std::uint32_t> fill(grid.cell_start.begin(), grid.cell_start.end() - 1);
    for (std::size_t i = 0; i < n; ++i)
      grid.members[fill[static_cast<std::size_t>(key[i])]++] = static_cast<std::uint32_t>(i);
    return;
  }
  // sparse: particle ids sorted by (cell key, id), then one entry per occupied cell
  std::iota(grid.members.begin(), grid.members.end(), 0u);
  std::sort(grid.members.begin(), grid.members.end(),
            [&](std::uint32_t a, std::uint32_t b) { return key[a] != key[b] ? key[a] < key[b] : a < b; });
  grid.occupied.clear();
  grid.cell_start.clear();
  for (std::size_t k = 0; k < n; ++k) {
    const std::int64_t c = key[grid.members[k]];
    if (grid.occupied.empty() || grid.occupied.back() != c) {
      grid.occupied.push_back(c);
      grid.cell_start.push_back(static_cast<std::uint32_t>(k));
    }
  }
  grid.cell_start.push_back(static_cast<std::uint32_t>(n));
}

}  // namespace dssi

#include "runner/generators.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <random>

#include "engine/cell_grid.hpp"

namespace dssi::runner {

std::vector<DiskGeom> make_row(double x, double y, double dx, double dy, int count, double radius,
                               double spacing) {
  const double len = std::hypot(dx, dy);
  std::vector<DiskGeom> out;
  for (int i = 0; i < count; ++i)
    out.push_back({x + i * spacing * dx / len, y + i * spacing * dy / len, radius});
  return out;
}

std::vector<DiskGeom> make_lattice(bool hexagonal, double x0, double y0, int columns, int rows,
                                   double radius, double spacing, double radius_jitter,
                                   std::uint64_t seed, bool shift_first_row) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(1.0 - radius_jitter, 1.0);
  const double row_pitch = hexagonal ? spacing * std::sqrt(3.0) / 2 : spacing;
  std::vector<DiskGeom> out;
  out.reserve(static_cast<std::size_t>(columns) * static_cast<std::size_t>(rows));
  for (int j = 0; j < rows; ++j)
    for (int i = 0; i < columns; ++i) {
      const bool odd = (j % 2 == 1) != shift_first_row;
      const double shift = hexagonal && odd ? 0.5 * spacing : 0.0;
      const double r = radius_jitter > 0 ? radius * u(rng) : radius;
      out.push_back({x0 + i * spacing + shift, y0 + j * row_pitch, r});
    }
  return out;
}

std::vector<DiskGeom> make_box(double x0, double y0, double x1, double y1, double radius,
                               bool open_top) {
  std::vector<DiskGeom> out;
  const double d = 2 * radius;
  const double left = x0 - radius, right = x1 + radius, bottom = y0 - radius, top = y1 + radius;
  const int nx = static_cast<int>(std::ceil((right - left) / d));
  const int ny = static_cast<int>(std::ceil((top - bottom) / d));
  for (int i = 0; i <= nx; ++i) out.push_back({left + (right - left) * i / nx, bottom, radius});
  for (int j = 1; j <= ny; ++j) {
    out.push_back({left, bottom + (top - bottom) * j / ny, radius});
    out.push_back({right, bottom + (top - bottom) * j / ny, radius});
  }
  if (!open_top)
    for (int i = 1; i < nx; ++i) out.push_back({left + (right - left) * i / nx, top, radius});
  return out;
}

std::vector<DiskGeom> make_random_packing(double x0, double y0, double x1, double y1, int count,
                                          double d_min, double d_max, std::uint64_t seed,
                                          std::string& why) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0, 1);
  std::vector<double> radii(static_cast<std::size_t>(count));
  for (auto& r : radii) r = 0.5 * (d_min + (d_max - d_min) * u(rng));
  std::sort(radii.begin(), radii.end(), std::greater<>());
  // a grid of cells d_max wide: a new disk can only overlap disks in the 3 x 3 cells around it
  const double cell = d_max;
  const auto nx = static_cast<std::int64_t>((x1 - x0) / cell) + 1, ny = static_cast<std::int64_t>((y1 - y0) / cell) + 1;
  std::vector<std::vector<std::uint32_t>> cells(static_cast<std::size_t>(nx * ny));
  std::vector<DiskGeom> out;
  out.reserve(radii.size());
  for (double r : radii) {
    bool placed = false;
    for (int attempt = 0; attempt < 2000 && !placed; ++attempt) {
      const double x = x0 + r + (x1 - x0 - 2 * r) * u(rng), y = y0 + r + (y1 - y0 - 2 * r) * u(rng);
      const auto cx = static_cast<std::int64_t>((x - x0) / cell), cy = static_cast<std::int64_t>((y - y0) / cell);
      bool free = true;
      for_each_neighbour_cell(cx, cy, nx, ny, [&](std::int64_t i, std::int64_t j) {
        for (auto k : cells[static_cast<std::size_t>(j * nx + i)]) {
          const double dx = out[k].x - x, dy = out[k].y - y, reach = out[k].r + r;
          if (dx * dx + dy * dy < reach * reach) free = false;
        }
      });
      if (!free) continue;
      cells[static_cast<std::size_t>(cy * nx + cx)].push_back(static_cast<std::uint32_t>(out.size()));
      out.push_back({x, y, r});
      placed = true;
    }
    if (!placed) {
      why = "could place only " + std::to_string(out.size()) + " of " + std::to_string(count) +
            " disks without overlap: enlarge the region or lower the count";
      return out;
    }
  }
  return out;
}

}  // namespace dssi::runner

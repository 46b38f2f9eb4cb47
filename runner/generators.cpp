#include "runner/generators.hpp"

#include <cmath>
#include <random>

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

}  // namespace dssi::runner

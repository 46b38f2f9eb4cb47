#include "engine/spatial_order.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <utility>

namespace dssi {

std::uint64_t hilbert_index(std::uint32_t side, std::uint32_t x, std::uint32_t y) {
  std::uint64_t d = 0;
  for (std::uint32_t s = side / 2; s > 0; s /= 2) {
    const std::uint32_t rx = (x & s) ? 1 : 0, ry = (y & s) ? 1 : 0;
    d += static_cast<std::uint64_t>(s) * s * ((3 * rx) ^ ry);
    // turn the quadrant so that the curve inside it starts where the last one ended
    if (ry == 0) {
      if (rx == 1) {
        x = side - 1 - x;
        y = side - 1 - y;
      }
      std::swap(x, y);
    }
  }
  return d;
}

namespace {

// Each particle's place along the order (its tile's curve index above its cell's place in the
// tile: the rim that borders earlier tiles, then the rest, each row by row), the comparison that
// ties a cell's disks by position, and the two kept together so that the sort and the disorder
// count can never disagree.
struct SpatialKeys {
  const Particles& p;
  std::vector<std::uint64_t> key;
  // a before b; two disks at the same centre by their place now
  [[nodiscard]] bool before(std::uint32_t a, std::uint32_t b) const {
    if (key[a] != key[b]) return key[a] < key[b];
    if (p.x[a] != p.x[b]) return p.x[a] < p.x[b];
    if (p.y[a] != p.y[b]) return p.y[a] < p.y[b];
    return a < b;
  }
};

SpatialKeys spatial_keys(const Particles& p, double cell, std::uint32_t tile) {
  const std::size_t n = p.size();
  SpatialKeys k{p, std::vector<std::uint64_t>(n, 0)};
  if (n < 2 || !(cell > 0)) return k;
  const auto [x_lo, x_hi] = std::minmax_element(p.x.begin(), p.x.end());
  const auto [y_lo, y_hi] = std::minmax_element(p.y.begin(), p.y.end());
  const double extent = std::max(*x_hi - *x_lo, *y_hi - *y_lo);
  // the key holds the tile's curve index above the cell's place in its tile (a bit for the rim,
  // then row by row): 2^26 cells a side fit 53 bits with tiles of up to 64; a wider scene gets
  // coarser cells
  const double step = std::max(cell, extent / 67108864.0);
  std::uint32_t tile_bits = 0;
  while (tile_bits < 6 && (2u << tile_bits) <= tile) ++tile_bits;
  const std::uint32_t t = 1u << tile_bits;
  std::uint32_t tiles = 1;
  while (static_cast<double>(tiles) * t <= extent / step) tiles *= 2;
  for (std::size_t i = 0; i < n; ++i) {
    const auto cx = static_cast<std::uint32_t>(std::min<double>(tiles * t - 1, std::floor((p.x[i] - *x_lo) / step)));
    const auto cy = static_cast<std::uint32_t>(std::min<double>(tiles * t - 1, std::floor((p.y[i] - *y_lo) / step)));
    const std::uint32_t tx = cx >> tile_bits, ty = cy >> tile_bits, ix = cx & (t - 1), iy = cy & (t - 1);
    const std::uint64_t tile_at = hilbert_index(tiles, tx, ty);
    // the tile's cells that border a tile earlier on the curve go first: they hold the partners
    // that the pairs from earlier blocks reach, and packed they share cache lines (see the header)
    const auto earlier = [&](std::uint32_t x, std::uint32_t y) { return hilbert_index(tiles, x, y) < tile_at; };
    const bool rim = (ix == 0 && tx > 0 && earlier(tx - 1, ty)) ||
                     (ix == t - 1 && tx + 1 < tiles && earlier(tx + 1, ty)) ||
                     (iy == 0 && ty > 0 && earlier(tx, ty - 1)) ||
                     (iy == t - 1 && ty + 1 < tiles && earlier(tx, ty + 1));
    const std::uint64_t inside = (rim ? 0 : std::uint64_t{t} * t) + static_cast<std::uint64_t>(iy) * t + ix;
    k.key[i] = (tile_at << (2 * tile_bits + 1)) | inside;
  }
  return k;
}

}  // namespace

std::vector<std::uint32_t> spatial_order(const Particles& p, double cell, std::uint32_t tile) {
  std::vector<std::uint32_t> order(p.size());
  std::iota(order.begin(), order.end(), 0u);
  if (p.size() < 2 || !(cell > 0)) return order;
  const SpatialKeys k = spatial_keys(p, cell, tile);
  // ties by position, so that the input order never decides
  std::sort(order.begin(), order.end(), [&](std::uint32_t a, std::uint32_t b) { return k.before(a, b); });
  return order;
}

double spatial_disorder(const Particles& p, double cell, std::uint32_t tile) {
  if (p.size() < 2 || !(cell > 0)) return 0.0;
  const SpatialKeys k = spatial_keys(p, cell, tile);
  std::size_t descents = 0;
  for (std::uint32_t i = 0; i + 1 < p.size(); ++i) descents += k.before(i + 1, i);
  return static_cast<double>(descents) / static_cast<double>(p.size() - 1);
}

std::vector<std::uint32_t> inverse_order(const std::vector<std::uint32_t>& order) {
  std::vector<std::uint32_t> inv(order.size());
  for (std::size_t k = 0; k < order.size(); ++k) inv[order[k]] = static_cast<std::uint32_t>(k);
  return inv;
}

void permute_particles(Particles& p, const std::vector<std::uint32_t>& order) {
  for (auto* v : {&p.x, &p.y, &p.theta, &p.vx, &p.vy, &p.omega, &p.fx, &p.fy, &p.torque, &p.radius, &p.inv_mass,
                  &p.inv_inertia, &p.mass, &p.x0, &p.y0, &p.inertia})
    permute(*v, order);
  permute(p.material, order);
  permute(p.group, order);
  permute(p.fixed, order);
}

}  // namespace dssi

#include "engine/bond_list.hpp"

#include "engine/scene_error.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace dssi {

bool BondList::bonded(std::uint32_t a, std::uint32_t b) const {
  if (p_offset.empty() || a + 1 >= p_offset.size()) return false;
  const auto first = p_partner.begin() + p_offset[a], last = p_partner.begin() + p_offset[a + 1];
  return std::binary_search(first, last, b);
}

void BondList::add(std::uint32_t a, std::uint32_t b, double gap) {
  i.push_back(std::min(a, b));
  j.push_back(std::max(a, b));
  rest_gap.push_back(gap);
  tangential.push_back(0);
  rolling.push_back(0);
  for (auto* v : {&fj_x, &fj_y, &ti, &tj}) v->push_back(0);
  broken.push_back(0);
}

void BondList::index(std::size_t n) {
  p_offset.assign(n + 1, 0);
  for (std::size_t b = 0; b < size(); ++b) {
    ++p_offset[i[b] + 1];
    ++p_offset[j[b] + 1];
  }
  for (std::size_t k = 0; k < n; ++k) p_offset[k + 1] += p_offset[k];
  p_partner.resize(2 * size());
  p_entry.resize(2 * size());
  std::vector<std::uint32_t> fill(p_offset.begin(), p_offset.end() - 1);
  for (std::size_t b = 0; b < size(); ++b) {
    const auto e = static_cast<std::uint32_t>(2 * b);
    std::uint32_t s = fill[i[b]]++;
    p_partner[s] = j[b];
    p_entry[s] = e;
    s = fill[j[b]]++;
    p_partner[s] = i[b];
    p_entry[s] = e + 1;
  }
  // sort each particle's entries by partner (bond order breaks no ties: a pair has one bond)
  std::vector<std::uint32_t> perm;
  for (std::size_t k = 0; k < n; ++k) {
    const std::uint32_t lo = p_offset[k], hi = p_offset[k + 1];
    if (hi - lo < 2) continue;
    perm.resize(hi - lo);
    std::iota(perm.begin(), perm.end(), lo);
    std::sort(perm.begin(), perm.end(), [&](auto u, auto v) { return p_partner[u] < p_partner[v]; });
    std::vector<std::uint32_t> pp(perm.size()), pe(perm.size());
    for (std::size_t t = 0; t < perm.size(); ++t) {
      pp[t] = p_partner[perm[t]];
      pe[t] = p_entry[perm[t]];
    }
    std::copy(pp.begin(), pp.end(), p_partner.begin() + lo);
    std::copy(pe.begin(), pe.end(), p_entry.begin() + lo);
  }
}

std::size_t BondList::remove_broken(std::size_t n) {
  std::size_t kept = 0;
  for (std::size_t b = 0; b < size(); ++b) {
    if (broken[b]) continue;
    i[kept] = i[b];
    j[kept] = j[b];
    rest_gap[kept] = rest_gap[b];
    tangential[kept] = tangential[b];
    rolling[kept] = rolling[b];
    broken[kept] = 0;
    ++kept;
  }
  const std::size_t dropped = size() - kept;
  for (auto* v : {&rest_gap, &tangential, &rolling, &fj_x, &fj_y, &ti, &tj}) v->resize(kept);
  i.resize(kept);
  j.resize(kept);
  broken.resize(kept);
  index(n);
  return dropped;
}

void BondList::sort_by_pair() {
  std::vector<std::uint32_t> order(size());
  std::iota(order.begin(), order.end(), 0u);
  std::sort(order.begin(), order.end(), [&](std::uint32_t a, std::uint32_t b) { return i[a] != i[b] ? i[a] < i[b] : j[a] < j[b]; });
  auto apply = [&](auto& v) {
    auto copy = v;
    for (std::size_t k = 0; k < order.size(); ++k) v[k] = copy[order[k]];
  };
  apply(i), apply(j), apply(rest_gap), apply(tangential), apply(rolling), apply(broken);
}

BondList make_bonds(const Particles& p, const PairTable& table, double tolerance, CellGrid& grid, int threads,
                    const std::vector<std::uint8_t>& restored, const GridWrap& wrap) {
  BondList bonds;
  const std::size_t n = p.size();
  double r_max = 0;
  for (double r : p.radius) r_max = std::max(r, r_max);
  const double reach = tolerance * r_max;
  for (int a = 0; a < 2; ++a)
    if (wrap.axis[a] && wrap.length[a] < 3 * (2 * r_max + reach))
      throw SceneError("the periodic cell is shorter than 3 bond search cells (3 x (largest diameter + bond reach))", "periodic");
  bin_particles(p, 2 * r_max + reach, grid, threads, wrap);
  for (std::uint32_t a = 0; a < n; ++a) {
    std::vector<std::pair<std::uint32_t, double>> found;  // partner, rest gap (to its nearest image)
    for_each_near_image(grid, p.x[a], p.y[a], [&](std::uint32_t b, int sx, int sy) {
      if (b <= a || (!restored.empty() && restored[a] && restored[b]) || !table(p.material[a], p.material[b]).bonded()) return;
      if (p.fixed[a] && p.fixed[b]) return;
      const double dx = p.x[b] + sx * wrap.length[0] - p.x[a], dy = p.y[b] + sy * wrap.length[1] - p.y[a];
      const double gap = std::hypot(dx, dy) - p.radius[a] - p.radius[b];
      if (gap <= tolerance * std::min(p.radius[a], p.radius[b])) found.emplace_back(b, gap);
    });
    std::sort(found.begin(), found.end());
    for (const auto& [b, gap] : found) bonds.add(a, b, gap);
  }
  bonds.index(n);
  return bonds;
}

}  // namespace dssi

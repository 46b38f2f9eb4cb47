#include "engine/contact_list.hpp"

#include <algorithm>

#include "engine/bond_list.hpp"
#include "engine/parallel.hpp"

namespace dssi {
namespace {

// Calls fn(j, sx, sy) for every j > i within r_i + r_j + skin that may interact with i, with
// the image of j (in cell lengths) that lies within reach: on a grid of >= 3 cells per wrapped
// axis each j appears once.
template <class Fn>
void for_each_neighbour(const Particles& p, const CellGrid& g, const GridWrap& wrap, double skin,
                        const BondList* bonds, std::uint32_t i, Fn&& fn) {
  const double xi = p.x[i], yi = p.y[i], ri = p.radius[i];
  const bool fixed_i = p.fixed[i] != 0;
  for_each_near_image(g, xi, yi, [&](std::uint32_t j, int sx, int sy) {
    if (j <= i) return;
    if (fixed_i && p.fixed[j]) return;
    const double dx = p.x[j] + sx * wrap.length[0] - xi, dy = p.y[j] + sy * wrap.length[1] - yi;
    const double reach = ri + p.radius[j] + skin;
    if (dx * dx + dy * dy >= reach * reach) return;
    if (bonds && bonds->bonded(i, j)) return;
    fn(j, sx, sy);
  });
}

struct Neighbour {
  std::uint32_t j;
  std::int8_t sx, sy;
};

template <class T>
void release(std::vector<T>& v) {
  std::vector<T>().swap(v);
}

}  // namespace

std::uint32_t pair_block_bits(std::size_t n) {
  std::uint32_t bits = 8;
  while (bits < 12 && (std::size_t{1} << (bits + 1)) * 16 <= n) ++bits;
  return bits;
}

void rebuild_contact_list(const Particles& p, const ContactListOptions& opt,
                          const BondList* bonds, CellGrid& grid, ContactList& list) {
  const std::size_t n = p.size();
  // The per-step slots and the transposed index are remade below: free them first, so that the
  // old and new lists never hold more than their histories at once (the peak stays at the steady
  // footprint; docs/performance.md, memory).
  release(list.fj_x);
  release(list.fj_y);
  release(list.tj);
  release(list.by_partner);
  release(list.by_partner_offset);
  bin_particles(p, max_diameter(p) + opt.skin, grid, opt.threads, opt.wrap);
  const bool periodic = opt.wrap.axis[0] || opt.wrap.axis[1];

  // Each particle's pairs found once, sorted by j, into a buffer per thread (its contiguous
  // share of the particles), then copied to their places: the search used to run twice, once
  // to count and once to fill, and the count was a third of a flowing bed's search
  // (docs/performance.md, "One search pass"). The list is the same whatever the thread count.
  std::vector<std::uint32_t> offset(n + 1, 0);
  const int shares = run_parallel(n, opt.threads) ? thread_count(opt.threads) : 1;
  const std::size_t old_pairs = list.offset.size() == n + 1 ? list.partner.size() : 0;
  auto share_begin = [&](int t) { return n * static_cast<std::size_t>(t) / static_cast<std::size_t>(shares); };
  std::vector<std::vector<std::uint32_t>> found(static_cast<std::size_t>(shares));
  std::vector<std::vector<Neighbour>> found_near(periodic ? static_cast<std::size_t>(shares) : 0);
  auto find = [&](int t) {
    const std::size_t lo = share_begin(t), hi = share_begin(t + 1);
    // about as many as the last list had, so that the buffer seldom grows
    const std::size_t guess = old_pairs ? (list.offset[hi] - list.offset[lo]) + (list.offset[hi] - list.offset[lo]) / 8 + 64 : 0;
    if (!periodic) {
      std::vector<std::uint32_t>& out = found[static_cast<std::size_t>(t)];
      out.reserve(guess);
      for (std::size_t i = lo; i < hi; ++i) {
        const std::size_t first = out.size();
        for_each_neighbour(p, grid, opt.wrap, opt.skin, bonds, static_cast<std::uint32_t>(i),
                           [&](std::uint32_t j, int, int) { out.push_back(j); });
        std::sort(out.begin() + static_cast<std::ptrdiff_t>(first), out.end());
        offset[i + 1] = static_cast<std::uint32_t>(out.size() - first);
      }
      return;
    }
    std::vector<Neighbour>& near = found_near[static_cast<std::size_t>(t)];
    near.reserve(guess);
    for (std::size_t i = lo; i < hi; ++i) {
      const std::size_t first = near.size();
      for_each_neighbour(p, grid, opt.wrap, opt.skin, bonds, static_cast<std::uint32_t>(i), [&](std::uint32_t j, int sx, int sy) {
        near.push_back({j, static_cast<std::int8_t>(sx), static_cast<std::int8_t>(sy)});
      });
      std::sort(near.begin() + static_cast<std::ptrdiff_t>(first), near.end(),
                [](const Neighbour& a, const Neighbour& b) { return a.j < b.j; });
      offset[i + 1] = static_cast<std::uint32_t>(near.size() - first);
    }
  };
  // each share by one thread (fewer threads than asked take several)
  auto for_each_share = [&](auto&& fn) {
    if (shares == 1) return fn(0);
#pragma omp parallel num_threads(shares)
    for (int t = omp_get_thread_num(); t < shares; t += omp_get_num_threads()) fn(t);
  };
  for_each_share(find);
  for (std::size_t i = 0; i < n; ++i) offset[i + 1] += offset[i];
  const std::size_t m = offset[n];
  std::vector<std::uint32_t> partner(m);
  std::vector<std::int8_t> image_x(periodic ? m : 0), image_y(periodic ? m : 0);
  auto place = [&](int t) {
    const std::size_t at = offset[share_begin(t)];
    if (!periodic) {
      std::vector<std::uint32_t>& from = found[static_cast<std::size_t>(t)];
      std::copy(from.begin(), from.end(), partner.begin() + static_cast<std::ptrdiff_t>(at));
      release(from);
      return;
    }
    std::vector<Neighbour>& from = found_near[static_cast<std::size_t>(t)];
    for (std::size_t k = 0; k < from.size(); ++k) {
      partner[at + k] = from[k].j;
      image_x[at + k] = from[k].sx;
      image_y[at + k] = from[k].sy;
    }
    release(from);
  };
  // the buffers go before the histories are made, so that the peak holds one of the two
  for_each_share(place);

  // Carry history over: old and new pairs of i are both sorted by j, so one merge walk per i.
  std::vector<double> tangential(opt.tangential_history ? m : 0, 0.0);
  std::vector<double> rolling(opt.rolling_history ? m : 0, 0.0);
  const bool had_list = list.offset.size() == n + 1;
  if (had_list && (opt.tangential_history || opt.rolling_history)) {
    parallel_for(n, opt.threads, [&](std::size_t i) {
      std::uint32_t a = list.offset[i];
      const std::uint32_t a_end = list.offset[i + 1];
      for (std::uint32_t b = offset[i]; b < offset[i + 1] && a < a_end; ++b) {
        while (a < a_end && list.partner[a] < partner[b]) ++a;
        if (a < a_end && list.partner[a] == partner[b]) {
          if (opt.tangential_history && !list.tangential.empty()) tangential[b] = list.tangential[a];
          if (opt.rolling_history && !list.rolling.empty()) rolling[b] = list.rolling[a];
        }
      }
    });
  }

  list.offset = std::move(offset);
  list.partner = std::move(partner);
  list.image_x = std::move(image_x);
  list.image_y = std::move(image_y);
  list.tangential = std::move(tangential);
  list.rolling = std::move(rolling);

  // Local pairs first within each particle's sorted partners; slots for the remote ones, in
  // pair order. The transposed index is built serially in ascending slot order.
  const std::uint32_t bits = pair_block_bits(n);
  std::vector<std::uint32_t> split(n), slot_base(n);
  std::uint32_t slots = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t block_end = ((i >> bits) + 1) << bits;
    std::uint32_t c = list.offset[i];
    while (c < list.offset[i + 1] && list.partner[c] < block_end) ++c;
    split[i] = c;
    slot_base[i] = slots;
    slots += list.offset[i + 1] - c;
  }
  std::vector<std::uint32_t> t_offset(n + 1, 0);
  for (std::size_t i = 0; i < n; ++i)
    for (std::uint32_t c = split[i]; c < list.offset[i + 1]; ++c) ++t_offset[list.partner[c] + 1];
  for (std::size_t i = 0; i < n; ++i) t_offset[i + 1] += t_offset[i];
  std::vector<std::uint32_t> by_partner(slots);
  {
    std::vector<std::uint32_t> fill(t_offset.begin(), t_offset.end() - 1);
    for (std::size_t i = 0; i < n; ++i)
      for (std::uint32_t c = split[i]; c < list.offset[i + 1]; ++c)
        by_partner[fill[list.partner[c]]++] = slot_base[i] + (c - split[i]);
  }

  list.as_partner_offset.clear();
  list.as_partner.clear();
  if (periodic) {
    std::vector<std::uint32_t> a_offset(n + 1, 0), as(m);
    for (std::size_t c = 0; c < m; ++c) ++a_offset[list.partner[c] + 1];
    for (std::size_t i = 0; i < n; ++i) a_offset[i + 1] += a_offset[i];
    std::vector<std::uint32_t> fill(a_offset.begin(), a_offset.end() - 1);
    for (std::uint32_t c = 0; c < m; ++c) as[fill[list.partner[c]]++] = c;
    list.as_partner_offset = std::move(a_offset);
    list.as_partner = std::move(as);
  }

  list.block_bits = bits;
  list.split = std::move(split);
  list.slot_base = std::move(slot_base);
  list.by_partner_offset = std::move(t_offset);
  list.by_partner = std::move(by_partner);
  list.fj_x.assign(slots, 0.0);
  list.fj_y.assign(slots, 0.0);
  list.tj.assign(slots, 0.0);
  list.x_built = p.x;
  list.y_built = p.y;
  ++list.builds;
}

}  // namespace dssi

// The cell grid + Verlet list against brute force.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <map>
#include <set>
#include <utility>

#include "engine/bond_list.hpp"
#include "engine/contact_list.hpp"
#include "scene_builder.hpp"

using namespace dssi;

namespace {

Particles random_disks(std::size_t n, double size_ratio, double fixed_fraction, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0, 1);
  Particles p;
  const double r_min = 0.001;
  const double side = std::sqrt(static_cast<double>(n)) * 2.2 * r_min * std::sqrt(size_ratio);
  for (std::size_t i = 0; i < n; ++i) {
    ParticleSpec s;
    s.x = u(rng) * side;
    s.y = u(rng) * side;
    // log-uniform radii so that small and large disks both occur
    s.radius = r_min * std::pow(size_ratio, u(rng));
    s.mass = 1;
    s.inertia = 1;
    s.fixed = u(rng) < fixed_fraction;
    p.add(s);
  }
  return p;
}

std::set<std::pair<std::uint32_t, std::uint32_t>> brute_force(const Particles& p, double skin) {
  std::set<std::pair<std::uint32_t, std::uint32_t>> pairs;
  for (std::uint32_t i = 0; i < p.size(); ++i)
    for (std::uint32_t j = i + 1; j < p.size(); ++j) {
      if (p.fixed[i] && p.fixed[j]) continue;
      const double dx = p.x[j] - p.x[i], dy = p.y[j] - p.y[i], reach = p.radius[i] + p.radius[j] + skin;
      if (dx * dx + dy * dy < reach * reach) pairs.insert({i, j});
    }
  return pairs;
}

std::set<std::pair<std::uint32_t, std::uint32_t>> listed(const ContactList& l) {
  std::set<std::pair<std::uint32_t, std::uint32_t>> pairs;
  for (std::uint32_t i = 0; i + 1 < l.offset.size(); ++i)
    for (std::uint32_t c = l.offset[i]; c < l.offset[i + 1]; ++c) pairs.insert({i, l.partner[c]});
  return pairs;
}

}  // namespace

TEST_CASE("cell grid finds exactly the brute-force pair set on random polydisperse disks") {
  for (double ratio : {1.0, 3.0, 10.0}) {
    for (double skin : {0.0, 0.0005}) {
      for (unsigned seed : {1u, 2u, 3u}) {
        CAPTURE(ratio);
        CAPTURE(skin);
        CAPTURE(seed);
        const Particles p = random_disks(1500, ratio, 0.1, seed);
        CellGrid grid;
        ContactList list;
        rebuild_contact_list(p, {skin, true, false}, nullptr, grid, list);
        const auto expect = brute_force(p, skin);
        CHECK(listed(list) == expect);
        CHECK(list.size() == expect.size());  // no duplicates
        // local pairs (j in i's block) first, then remote ones, each with its own slot; the
        // transposed index lists every remote pair's slot once under its partner, ascending
        std::vector<std::uint32_t> partner_of_slot;
        for (std::uint32_t i = 0; i < p.size(); ++i) {
          const std::uint32_t block = 1u << list.block_bits;
          const std::uint32_t block_end = (i / block + 1) * block;
          for (std::uint32_t c = list.offset[i]; c < list.offset[i + 1]; ++c) {
            CHECK((c < list.split[i]) == (list.partner[c] < block_end));
            if (c >= list.split[i]) {
              CHECK(list.slot_base[i] + (c - list.split[i]) == partner_of_slot.size());
              partner_of_slot.push_back(list.partner[c]);
            }
          }
        }
        CHECK(list.fj_x.size() == partner_of_slot.size());
        std::size_t t = 0;
        for (std::uint32_t j = 0; j + 1 < list.by_partner_offset.size(); ++j)
          for (std::uint32_t k = list.by_partner_offset[j]; k < list.by_partner_offset[j + 1]; ++k) {
            CHECK(partner_of_slot[list.by_partner[k]] == j);
            if (k > list.by_partner_offset[j]) CHECK(list.by_partner[k] > list.by_partner[k - 1]);
            ++t;
          }
        CHECK(t == partner_of_slot.size());
      }
    }
  }
}

TEST_CASE("the force pass's blocks hold 256 to 4096 particles and number at least 16 once past 256") {
  for (std::size_t n : {std::size_t{1}, std::size_t{255}, std::size_t{5000}, std::size_t{8191}, std::size_t{8192},
                        std::size_t{10000}, std::size_t{100000}, std::size_t{1000000}, std::size_t{10000000}}) {
    CAPTURE(n);
    const std::size_t block = std::size_t{1} << pair_block_bits(n);
    CHECK(block >= 256);
    CHECK(block <= 4096);
    if (block > 256) CHECK(n / block >= 16);
    if (block < 4096) CHECK(n / (2 * block) < 16);  // the largest block that keeps 16
  }
}

TEST_CASE("a rebuilt list keeps the history of surviving pairs and only theirs") {
  const Particles p = random_disks(800, 2.0, 0.0, 7);
  CellGrid grid;
  ContactList list;
  rebuild_contact_list(p, {0.0002, true, true}, nullptr, grid, list);
  for (std::size_t c = 0; c < list.size(); ++c) {
    list.tangential[c] = 1.0 + static_cast<double>(c);
    list.rolling[c] = -1.0 - static_cast<double>(c);
  }
  std::map<std::pair<std::uint32_t, std::uint32_t>, double> before;
  for (std::uint32_t i = 0; i + 1 < list.offset.size(); ++i)
    for (std::uint32_t c = list.offset[i]; c < list.offset[i + 1]; ++c)
      before[{i, list.partner[c]}] = list.tangential[c];
  Particles moved = p;
  std::mt19937_64 rng(3);
  std::normal_distribution<double> jitter(0, 0.0003);
  for (std::size_t i = 0; i < moved.size(); ++i) {
    moved.x[i] += jitter(rng);
    moved.y[i] += jitter(rng);
  }
  rebuild_contact_list(moved, {0.0002, true, true}, nullptr, grid, list);
  std::size_t kept = 0;
  for (std::uint32_t i = 0; i + 1 < list.offset.size(); ++i)
    for (std::uint32_t c = list.offset[i]; c < list.offset[i + 1]; ++c) {
      const auto it = before.find({i, list.partner[c]});
      if (it == before.end()) {
        CHECK(list.tangential[c] == 0.0);
      } else {
        CHECK(list.tangential[c] == it->second);
        CHECK(list.rolling[c] == -it->second);
        ++kept;
      }
    }
  CHECK(kept > 0);
  CHECK(kept < list.size());  // the jitter made and broke some pairs
}

TEST_CASE("bonded pairs are made within the tolerance and left out of the contact list") {
  test::MaterialSpec glue;
  glue.bonded = true;
  Scene s = test::empty_scene(1e-5, {test::material(glue)});
  const double r = 0.01;
  // a row: gaps 0, 0.5 % r (bonded at 1 % tolerance), 2 % r (not bonded)
  for (double x : {0.0, 2 * r, 4 * r + 0.005 * r, 6 * r + 0.025 * r}) s.particles.add(test::disk(s, x, 0, r));
  PairTable table = resolve_pairs(s.materials, {});
  CellGrid grid;
  const BondList bonds = make_bonds(s.particles, table, 0.01, grid, 1);
  REQUIRE(bonds.size() == 2);
  CHECK(bonds.bonded(0, 1));
  CHECK(bonds.bonded(1, 2));
  CHECK_FALSE(bonds.bonded(2, 3));
  CHECK(bonds.rest_gap[1] == doctest::Approx(0.005 * r));
  ContactList list;
  rebuild_contact_list(s.particles, {0.03 * r, false, false}, &bonds, grid, list);
  CHECK(listed(list) == std::set<std::pair<std::uint32_t, std::uint32_t>>{{2, 3}});
}

TEST_CASE("far-flung particles switch the grid to sparse cells: still exactly the brute-force set") {
  // a grain fallen 570 m below the rest once made the bounding box 10^5 cells tall; the grid
  // must stay exact and linear, not grow cells until everything shares a few of them
  Particles p = random_disks(1500, 3.0, 0.1, 9);
  for (double y : {-570.0, -570.001, 1e4}) {
    ParticleSpec s;
    s.x = 0.01;
    s.y = y;
    s.radius = 0.001;
    s.mass = s.inertia = 1;
    p.add(s);
  }
  CellGrid grid;
  ContactList list;
  rebuild_contact_list(p, {0.0002, true, false}, nullptr, grid, list);
  CHECK(grid.sparse);
  CHECK(grid.cell <= 2 * 0.003 * 2 + 0.0002 + 1e-12);  // cells keep the paper's size
  CHECK(listed(list) == brute_force(p, 0.0002));
  CHECK(listed(list).count({1500, 1501}) == 1);  // the two fallen grains touch each other
}

TEST_CASE("the skin changes which pairs are listed and never the physics: bit-identical runs") {
  // a polydisperse heap with friction settling in a box: skin 0 (a new list every step, as the
  // paper does) and two skins give the same state to the last bit, since every touching pair is
  // listed either way, in the same order, and listed pairs that do not touch add exactly zero
  auto run = [](double skin) {
    test::MaterialSpec m;
    m.k_n = 1e5;
    m.c_n = 5;
    m.k_t = 3e4;
    m.c_t = 2;
    m.mu_t = 0.4;
    Scene s = test::empty_scene(2e-5, {test::material(m)});
    s.gravity = {0, -9.81};
    s.skin = skin;
    for (int i = 0; i < 40; ++i) s.particles.add(test::disk(s, 0.01 * i, -0.005, 0.005, 0, true));
    std::mt19937_64 rng(11);
    std::uniform_real_distribution<double> u(0.002, 0.004);
    for (int row = 0; row < 10; ++row)
      for (int col = 0; col < 20; ++col) s.particles.add(test::disk(s, 0.02 + 0.018 * col, 0.01 + 0.01 * row, u(rng)));
    World w(s);
    w.run(3000);
    return w.particles();
  };
  const Particles a = run(0.0), b = run(0.001), c = run(0.004);
  // the heap has landed, so the comparison has contacts to differ in
  int touching = 0;
  for (std::size_t i = 0; i < a.size(); ++i)
    for (std::size_t j = i + 1; j < a.size(); ++j)
      touching += std::hypot(a.x[i] - a.x[j], a.y[i] - a.y[j]) < a.radius[i] + a.radius[j];
  CHECK(touching >= 20);  // at least the bottom row of 20 rests on the floor
  CHECK(a.x == b.x);
  CHECK(a.y == b.y);
  CHECK(a.omega == b.omega);
  CHECK(a.x == c.x);
  CHECK(a.vy == c.vy);
}

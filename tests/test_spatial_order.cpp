// Spatial order (engine/spatial_order.hpp): the curve it follows, and that keeping particles in
// an order of the engine's own is invisible from outside: a shuffled copy of a scene runs to the
// same bits, and the same state in either order feels the same forces.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>
#include <set>
#include <tuple>

#include "engine/spatial_order.hpp"
#include "runner/study/study.hpp"
#include "scene_builder.hpp"

using namespace dssi;

namespace {

// The settling bed with every history a pair can carry in it: EPSD rolling in the soil (whose
// history changes sign with the pair's ends), a spinning bonded block (its bonds twist and shear),
// and a flat floor (wall history): the box's fixed disks stand on y = 0, and grains resting in
// their gaps reach below their tops at y = r.
Scene bed_with_floor() {
  Scene s = test::settling_bed(24, 24);
  s.materials[0].model[contact::kRolling] = *contact::model_index(contact::kRolling, "epsd");
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> spin(-20, 20);
  for (std::size_t i = 0; i < s.particles.size(); ++i)
    if (s.particles.group[i] == 1) s.particles.omega[i] = spin(rng);
  Wall floor;
  floor.name = "floor";
  floor.kind = Wall::Kind::half_plane;
  floor.material = 2;
  floor.ax = 0, floor.ay = 0.005;
  floor.nx = 0, floor.ny = 1;
  s.walls.push_back(floor);
  return s;
}

// The scene with its particles listed in the order `perm` (new particle k is old perm[k]).
Scene shuffled(const Scene& s, const std::vector<std::uint32_t>& perm) {
  Scene out = s;
  out.particles = s.particles;
  permute_particles(out.particles, perm);
  return out;
}

std::vector<std::uint32_t> random_permutation(std::size_t n, std::uint64_t seed) {
  std::vector<std::uint32_t> perm(n);
  std::iota(perm.begin(), perm.end(), 0u);
  std::shuffle(perm.begin(), perm.end(), std::mt19937_64(seed));
  return perm;
}

// The world's state where it stands, as a scene that starts there with every history (what a
// state file carries), its particles in the scene's order.
Scene state_of(const World& w) {
  Scene s = w.scene();
  const Particles& p = w.particles();
  s.particles = Particles{};
  for (std::size_t id = 0; id < p.size(); ++id) {
    const std::size_t i = w.index_of(id);
    ParticleSpec d;
    d.x = p.x[i], d.y = p.y[i], d.theta = p.theta[i], d.radius = p.radius[i];
    d.vx = p.vx[i], d.vy = p.vy[i], d.omega = p.omega[i];
    d.mass = p.mass[i], d.inertia = p.inertia[i];
    d.material = p.material[i], d.group = p.group[i], d.fixed = p.fixed[i] != 0;
    s.particles.add(d);
  }
  s.walls = w.walls().walls;
  s.contact_history = w.saved_contacts();
  s.saved_bonds = w.saved_bonds();
  s.wall_history = w.saved_wall_contacts();
  s.restored_particles = p.size();
  return s;
}

}  // namespace

TEST_CASE("the Hilbert index visits every cell of the grid once - each step to an edge neighbour") {
  for (std::uint32_t side : {1u, 2u, 4u, 16u, 64u}) {
    std::vector<std::pair<std::uint32_t, std::uint32_t>> at(static_cast<std::size_t>(side) * side, {side, side});
    for (std::uint32_t x = 0; x < side; ++x)
      for (std::uint32_t y = 0; y < side; ++y) {
        const std::uint64_t d = hilbert_index(side, x, y);
        REQUIRE(d < at.size());
        CHECK(at[d].first == side);  // no other cell holds this index
        at[d] = {x, y};
      }
    for (std::size_t d = 1; d < at.size(); ++d) {
      const auto [x0, y0] = at[d - 1];
      const auto [x1, y1] = at[d];
      CHECK(std::abs(int(x1) - int(x0)) + std::abs(int(y1) - int(y0)) == 1);
    }
  }
}

TEST_CASE("spatial order puts a tile's rim that borders earlier tiles first - then the rest row by row") {
  // one disk at the centre of each unit cell of a 12 x 12 grid: tiles of 4 cells, 4 x 4 of them
  // on the curve (the grid rounded up to a power of two), the last column and row of tiles empty
  constexpr std::uint32_t kCells = 12, kTile = 4, kTiles = 4;
  Particles p;
  for (std::uint32_t cy = 0; cy < kCells; ++cy)
    for (std::uint32_t cx = 0; cx < kCells; ++cx) {
      ParticleSpec d;
      d.x = cx + 0.5, d.y = cy + 0.5, d.radius = 0.4, d.mass = 1, d.inertia = 1;
      p.add(d);
    }
  const std::vector<std::uint32_t> order = spatial_order(p, 1.0, kTile);
  REQUIRE(order.size() == p.size());
  // the expected place of each disk, from the cells alone: its tile's index on the curve, then
  // whether one of its four neighbour cells lies in an earlier tile, then its row and column
  const auto tile_index = [&](std::uint32_t cx, std::uint32_t cy) { return hilbert_index(kTiles, cx / kTile, cy / kTile); };
  std::vector<std::tuple<std::uint64_t, int, std::uint32_t, std::uint32_t>> expected;
  for (std::uint32_t cy = 0; cy < kCells; ++cy)
    for (std::uint32_t cx = 0; cx < kCells; ++cx) {
      const std::uint64_t own = tile_index(cx, cy);
      bool rim = false;
      if (cx > 0) rim |= tile_index(cx - 1, cy) < own;
      if (cx + 1 < kTiles * kTile) rim |= tile_index(cx + 1, cy) < own;
      if (cy > 0) rim |= tile_index(cx, cy - 1) < own;
      if (cy + 1 < kTiles * kTile) rim |= tile_index(cx, cy + 1) < own;
      expected.emplace_back(own, rim ? 0 : 1, cy, cx);
    }
  std::vector<std::uint32_t> want(p.size());
  std::iota(want.begin(), want.end(), 0u);
  std::sort(want.begin(), want.end(), [&](std::uint32_t a, std::uint32_t b) { return expected[a] < expected[b]; });
  CHECK(order == want);
  // the rim moves disks: the order the tiles had row by row throughout is another one, so the
  // check above tells the two apart
  std::vector<std::uint32_t> rows = want;
  std::sort(rows.begin(), rows.end(), [&](std::uint32_t a, std::uint32_t b) {
    return std::tuple(std::get<0>(expected[a]), std::get<2>(expected[a]), std::get<3>(expected[a])) <
           std::tuple(std::get<0>(expected[b]), std::get<2>(expected[b]), std::get<3>(expected[b]));
  });
  CHECK(rows != want);
}

TEST_CASE("spatial order keeps most pairs inside one force-pass block where placement order does not") {
  // the bed's soil is placed row by row (60 disks a row), so placement order already keeps pairs
  // near; shuffled, almost every pair crosses blocks, and spatial order must undo that
  Scene s = test::settling_bed(60, 40);
  const std::size_t n = s.particles.size();
  const Scene mixed = shuffled(s, random_permutation(n, 3));
  Scene ordered = mixed;
  ordered.spatial_order = true;
  const World as_listed(mixed, 1), in_order(ordered, 1);
  const double pairs = static_cast<double>(as_listed.contacts().size());
  REQUIRE(in_order.contacts().size() == as_listed.contacts().size());
  const double crossing_listed = static_cast<double>(as_listed.contacts().fj_x.size()) / pairs;
  const double crossing_ordered = static_cast<double>(in_order.contacts().fj_x.size()) / pairs;
  // blocks of 256 disks: a random pair stays in its block with odds 256 / n
  CHECK(crossing_listed > 1.0 - 2.0 * 256.0 / static_cast<double>(n));
  // a compact block of B disks has about 2 sqrt(pi B) disks on its rim, against B inside:
  // under a quarter of the pairs reach out of a block of 256
  CHECK(crossing_ordered < 0.25);
}

TEST_CASE("a scene and a shuffled copy of it run to the same bits in spatial order") {
  Scene s = bed_with_floor();
  s.spatial_order = true;
  const std::size_t n = s.particles.size();
  REQUIRE(n >= kMinParallelItems);
  const std::vector<std::uint32_t> perm = random_permutation(n, 7);
  World a(s, 2), b(shuffled(s, perm), 2);
  // long enough for the soil to land: contacts with history, rebuilds, bonds under load
  a.run(8000);
  b.run(8000);
  REQUIRE(a.contacts().builds > 2);
  REQUIRE(a.bonds().size() > 0);
  const Particles &pa = a.particles(), &pb = b.particles();
  std::size_t differ = 0;
  for (std::size_t k = 0; k < n; ++k) {
    // b's particle k is a's particle perm[k]
    const std::size_t i = a.index_of(perm[k]), j = b.index_of(k);
    differ += pa.x[i] != pb.x[j] || pa.y[i] != pb.y[j] || pa.vx[i] != pb.vx[j] || pa.vy[i] != pb.vy[j] ||
              pa.omega[i] != pb.omega[j] || pa.theta[i] != pb.theta[j] || pa.fx[i] != pb.fx[j] || pa.torque[i] != pb.torque[j];
  }
  CHECK(differ == 0);
  // the saved histories name the same pairs with the same values, by either scene's numbers
  std::set<std::tuple<std::uint32_t, std::uint32_t, double, double>> from_a, from_b;
  for (const auto& c : a.saved_contacts()) from_a.insert({c.i, c.j, c.tangential, c.rolling});
  for (const auto& c : b.saved_contacts()) {
    const std::uint32_t i = perm[c.i], j = perm[c.j];
    from_b.insert(i < j ? std::tuple{i, j, c.tangential, c.rolling} : std::tuple{j, i, c.tangential, -c.rolling});
  }
  CHECK(from_a.size() > 100);
  CHECK(from_a == from_b);
}

TEST_CASE("the same state in spatial and in listed order feels the same forces - histories included") {
  // a settled-in state with contact, bond and wall histories, then one step from it both ways:
  // the sums differ in order only, so the forces agree to rounding (a few ulps of the largest
  // contact force per term), where a history carried to the wrong pair or with the wrong sign
  // would move them by the history's own force
  World settle(bed_with_floor(), 1);
  settle.run(8000);
  const Scene state = state_of(settle);
  REQUIRE(state.contact_history.size() > 100);
  REQUIRE(state.saved_bonds.size() > 10);
  REQUIRE(state.wall_history.size() > 3);
  auto twisted = [](const auto& v) { return std::count_if(v.begin(), v.end(), [](const auto& c) { return c.rolling != 0; }); };
  REQUIRE(twisted(state.contact_history) > 100);
  REQUIRE(twisted(state.saved_bonds) > 10);
  const std::size_t n = state.particles.size();
  const std::vector<std::uint32_t> perm = random_permutation(n, 11);
  Scene ordered = shuffled(state, perm);
  ordered.spatial_order = true;
  // the shuffled copy's histories by its own numbers: particle k of it is perm[k] of the state
  std::vector<std::uint32_t> new_id(n);
  for (std::size_t k = 0; k < n; ++k) new_id[perm[k]] = static_cast<std::uint32_t>(k);
  for (auto& c : ordered.contact_history) {
    const std::uint32_t i = new_id[c.i], j = new_id[c.j];
    c = i < j ? SavedContact{i, j, c.tangential, c.rolling} : SavedContact{j, i, c.tangential, -c.rolling};
  }
  for (auto& b : ordered.saved_bonds) {
    const std::uint32_t i = new_id[b.i], j = new_id[b.j];
    b = i < j ? SavedBond{i, j, b.rest_gap, b.tangential, b.rolling} : SavedBond{j, i, b.rest_gap, b.tangential, -b.rolling};
  }
  for (auto& h : ordered.wall_history) h.i = new_id[h.i];
  World listed(state, 1), spatial(ordered, 1);
  listed.step();
  spatial.step();
  const Particles &pa = listed.particles(), &pb = spatial.particles();
  double f_max = 0, t_max = 0;
  for (std::size_t i = 0; i < n; ++i) {
    f_max = std::max({f_max, std::abs(pa.fx[i]), std::abs(pa.fy[i])});
    t_max = std::max(t_max, std::abs(pa.torque[i]));
  }
  double df = 0, dt = 0;
  for (std::size_t id = 0; id < n; ++id) {
    const std::size_t i = listed.index_of(id), j = spatial.index_of(new_id[id]);
    df = std::max({df, std::abs(pa.fx[i] - pb.fx[j]), std::abs(pa.fy[i] - pb.fy[j])});
    dt = std::max(dt, std::abs(pa.torque[i] - pb.torque[j]));
  }
  // at most ~10 terms per disk, each rounded to 2^-52 of the largest: 1e-13 of the largest force
  CHECK(df <= 1e-13 * f_max);
  CHECK(dt <= 1e-13 * t_max);
  // and what either hands back is by the scene's numbers, the same histories
  std::set<std::tuple<std::uint32_t, std::uint32_t>> pairs_a, pairs_b;
  for (const auto& c : listed.saved_contacts()) pairs_a.insert({c.i, c.j});
  for (const auto& c : spatial.saved_contacts()) pairs_b.insert({std::min(perm[c.i], perm[c.j]), std::max(perm[c.i], perm[c.j])});
  CHECK(pairs_a == pairs_b);
}

TEST_CASE("sorting again mid-run is a save and a fresh start in spatial order - bit for bit - on 2 threads and 1") {
  // a run in listed order, shuffled, so that the sort moves every particle: its histories
  // (contacts with EPSD rolling, twisted bonds, the floor's) must follow their particles, and
  // the sort must leave the state a fresh world in spatial order would make of it
  Scene s = shuffled(bed_with_floor(), random_permutation(bed_with_floor().particles.size(), 3));
  const std::size_t n = s.particles.size();
  REQUIRE(n >= kMinParallelItems);
  World sorted(s, 2);
  sorted.run(6000);
  const Scene state = state_of(sorted);
  REQUIRE(state.contact_history.size() > 100);
  REQUIRE(state.saved_bonds.size() > 10);
  REQUIRE(state.wall_history.size() > 3);
  CHECK(spatial_disorder(sorted.particles(), 0.011, 16) > 0.3);
  sorted.reorder_particles();
  CHECK(sorted.reorders() == 1);
  CHECK(spatial_disorder(sorted.particles(), 0.011, 16) == 0.0);
  Scene fresh_scene = state;
  fresh_scene.spatial_order = true;
  World fresh(fresh_scene, 1);
  for (std::size_t k = 0; k < n; ++k) CHECK(sorted.id_of(k) == fresh.id_of(k));
  sorted.run(3000);
  fresh.run(3000);
  REQUIRE(sorted.contacts().builds > 2);
  const Particles &pa = sorted.particles(), &pb = fresh.particles();
  std::size_t differ = 0;
  for (std::size_t id = 0; id < n; ++id) {
    const std::size_t i = sorted.index_of(id), j = fresh.index_of(id);
    differ += pa.x[i] != pb.x[j] || pa.y[i] != pb.y[j] || pa.vx[i] != pb.vx[j] || pa.vy[i] != pb.vy[j] ||
              pa.omega[i] != pb.omega[j] || pa.theta[i] != pb.theta[j] || pa.fx[i] != pb.fx[j] || pa.torque[i] != pb.torque[j];
  }
  CHECK(differ == 0);
  auto same = [](const auto& a, const auto& b) { return std::tie(a.i, a.j, a.tangential, a.rolling) == std::tie(b.i, b.j, b.tangential, b.rolling); };
  const auto ca = sorted.saved_contacts(), cb = fresh.saved_contacts();
  CHECK(std::equal(ca.begin(), ca.end(), cb.begin(), cb.end(), same));
  const auto ba = sorted.saved_bonds(), bb = fresh.saved_bonds();
  CHECK(std::equal(ba.begin(), ba.end(), bb.begin(), bb.end(), same));
}

TEST_CASE("an analysis's snapshot follows its particles through a sort") {
  // taken, then the particles sorted without moving: the snapshot read back in the world's new
  // order is where each particle stands
  Scene s = shuffled(bed_with_floor(), random_permutation(bed_with_floor().particles.size(), 4));
  World w(s, 1);
  w.run(200);
  const std::map<double, runner::Snapshot> snaps{{w.time(), runner::take_snapshot(w)}};
  w.reorder_particles();
  const runner::Snapshot back = runner::snapshot_at(snaps, snaps.begin()->first, w);
  const Particles& p = w.particles();
  std::size_t moved = 0, wrong = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    moved += w.id_of(i) != i;
    wrong += back.x[i] != p.x[i] || back.y[i] != p.y[i];
  }
  CHECK(moved > p.size() / 2);
  CHECK(wrong == 0);
}

TEST_CASE("the disorder check sorts a flow at its fixed steps only - and a scene at rest never") {
  // a shuffled bed in listed order has about half its neighbours in memory the wrong way round;
  // sorted, none
  Scene s = bed_with_floor();
  const auto perm = random_permutation(s.particles.size(), 9);
  const Scene mixed = shuffled(s, perm);
  const double d = spatial_disorder(mixed.particles, 0.011, 16);
  CHECK(d > 0.4);
  CHECK(d < 0.6);
  // spatial order, checked every 500 steps: the soil falls and lands, the block is pushed in
  s.spatial_order = true;
  s.reorder_every = 500;
  World flow(s, 1);
  std::size_t off_schedule = 0;
  for (int k = 0; k < 4000; ++k) {
    // the check is made as the step from a multiple of 500 begins
    const std::uint64_t from = flow.step_count(), before = flow.reorders();
    flow.step();
    off_schedule += flow.reorders() != before && from % 500 != 0;
  }
  CHECK(off_schedule == 0);
  CHECK(flow.reorders() >= 1);
  // a bed at rest (no gravity, no motion: nothing moves) is never sorted again
  Scene still = test::settling_bed(24, 24);
  still.gravity = {0, 0};
  still.motions.clear();
  for (auto* v : {&still.particles.vx, &still.particles.vy}) std::fill(v->begin(), v->end(), 0.0);
  still.spatial_order = true;
  still.reorder_every = 10;
  World rest(still, 1);
  rest.run(200);
  CHECK(rest.reorders() == 0);
}

TEST_CASE("an order that is not a permutation of the particles is refused") {
  Scene s = test::settling_bed(10, 10);
  ResumePoint r;
  r.x0 = std::vector<double>(s.particles.x0.begin(), s.particles.x0.end());
  r.y0 = std::vector<double>(s.particles.y0.begin(), s.particles.y0.end());
  r.order.assign(s.particles.size(), 0);  // every place holds particle 0
  s.resume = r;
  CHECK_THROWS_AS(World(s, 1), SceneError);
}

// State files: a settled packing saved and reused resumes bit for bit; the random packing and
// the settle criterion behave as documented.
//
// The round trips run in input order. In spatial order (the default) a scene that loads a state
// sorts its particles by their positions then, where the straight run sorted them at its start:
// the sums' order differs, and so do the last bits after (docs/physics.md, contact search).
// Bit-for-bit continuation in either order is what a checkpoint gives (`dssi run --resume`,
// tests/test_output_safety.cpp), since it carries the engine's order.
#include <doctest/doctest.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <cmath>
#include <sstream>

#include "runner/generators.hpp"
#include "runner/run_scene.hpp"
#include "runner/scene_file.hpp"
#include "runner/state_file.hpp"
#include "temp_files.hpp"

using namespace dssi::runner;
namespace fs = std::filesystem;

namespace {

const std::string kMaterials = R"(materials:
  sand: {density: 2500, k_n: 1.0e6, c_n: 30, k_t: 2.5e5, c_t: 10, mu_t: 0.4, mu_r: 0.1, rolling: epsd}
  wall: {density: 2500, k_n: 1.0e6, c_n: 30, k_t: 2.5e5, c_t: 10, mu_t: 0.4}
  block: {density: 2500, k_n: 1.0e7, c_n: 100, k_t: 2.5e6, mu_t: 0.4, bonded: true}
)";

std::string settle_scene(int steps, bool save) {
  return "gravity: [0, -9.81]\ndt: 2.0e-5\nsteps: " + std::to_string(steps) +
         "\nsearch: {skin: 0.0005, order: input}\n" + (save ? "save_state: true\n" : "") + kMaterials + R"(particles:
  - box: {material: wall, lower: [0, 0], upper: [0.2, 0.3], radius: 0.002}
  - random: {material: sand, lower: [0.002, 0.002], upper: [0.198, 0.15], count: 300, diameter: [0.006, 0.009], seed: 4}
  - lattice: {material: block, kind: rectangular, origin: [0.07, 0.2], columns: 6, rows: 2, radius: 0.004, spacing: 0.008}
)";
}

// The particles and contacts sections of a state file (everything after the time line).
std::string body(const fs::path& state) {
  std::ifstream in(state);
  std::stringstream s;
  s << in.rdbuf();
  const std::string all = s.str();
  return all.substr(all.find("\nparticles\n"));
}

RunOutcome run_text(const fs::path& dir, const std::string& name, const std::string& yaml) {
  std::ofstream(dir / (name + ".yaml")) << yaml;
  RunOptions opt;
  opt.out = dir / name;
  opt.progress_seconds = 1e9;
  return run_scene(load_scene_file((dir / (name + ".yaml")).string()), opt);
}

}  // namespace

TEST_CASE("a state file round-trips: save at step 8000 and run 2000 more = run 10000 straight - bit for bit") {
  // by step 8000 (0.16 s) the grains have landed: the state carries contact and rolling history
  const fs::path dir = dssi::test::fresh_dir("roundtrip");
  REQUIRE(run_text(dir, "first", settle_scene(8000, true)).ok);
  REQUIRE(run_text(dir, "straight", settle_scene(10000, true)).ok);
  const std::string resumed = "gravity: [0, -9.81]\ndt: 2.0e-5\nsteps: 2000\nsearch: {skin: 0.0005, order: input}\nsave_state: true\n" +
                              kMaterials + "particles:\n  - state: {file: first/state.csv}\n";
  REQUIRE(run_text(dir, "resumed", resumed).ok);
  const std::string a = body(dir / "straight" / "state.csv"), b = body(dir / "resumed" / "state.csv");
  CHECK(a.size() > 10000);
  CHECK(a == b);
  // the state held tangential and rolling history and the block's bonds
  const LoadedState st = read_state(dir / "first" / "state.csv");
  CHECK(st.particles.size() > 300);
  CHECK(st.contacts.size() > 100);
  CHECK(st.bonds.size() == 6 * 1 + 5 * 2);  // a 6 x 2 rectangular block: 10 along rows, 6 across
  fs::remove_all(dir);
}

TEST_CASE("a state file carries flat walls' history: resumed = straight - bit for bit") {
  // the same settling grains in a box of flat walls (friction and EPSD rolling against them):
  // the wall contacts' springs must survive the save
  auto scene = [](const std::string& steps, const std::string& particles) {
    return "gravity: [0, -9.81]\ndt: 2.0e-5\nsteps: " + steps + "\nsearch: {skin: 0.0005, order: input}\nsave_state: true\n" +
           kMaterials + "particles:\n" + particles + R"(walls:
  - {name: floor, material: wall, plane: {point: [0, 0], normal: [0, 1]}}
  - {name: left, material: wall, segment: {from: [0, 0], to: [0, 0.3]}}
  - {name: right, material: wall, segment: {from: [0.2, 0], to: [0.2, 0.3]}}
)";
  };
  const std::string grains =
      "  - random: {material: sand, lower: [0.002, 0.002], upper: [0.198, 0.15], count: 300, diameter: [0.006, 0.009], seed: 4}\n";
  const fs::path dir = dssi::test::fresh_dir("roundtrip_walls");
  REQUIRE(run_text(dir, "first", scene("8000", grains)).ok);
  REQUIRE(run_text(dir, "straight", scene("10000", grains)).ok);
  REQUIRE(run_text(dir, "resumed", scene("2000", "  - state: {file: first/state.csv}\n")).ok);
  const std::string a = body(dir / "straight" / "state.csv"), b = body(dir / "resumed" / "state.csv");
  CHECK(a.find("\nwalls\n") != std::string::npos);
  CHECK(a == b);
  const LoadedState st = read_state(dir / "first" / "state.csv");
  CHECK(st.walls.size() > 20);  // grains on the floor and against the side walls
  CHECK(std::any_of(st.walls.begin(), st.walls.end(), [](const auto& c) { return c.wall == "left"; }));
  fs::remove_all(dir);
}

TEST_CASE("a state file carries a periodic cell: resumed = straight - bit for bit") {
  // grains in a cell periodic on both axes, squeezed by its stress servo (friction and EPSD
  // rolling, grains wrapping across the seams as they drift): the resumed run takes the cell's
  // lengths, strain rates and servo gains from the state
  auto scene = [](const std::string& steps, const std::string& particles, bool bounds) {
    const std::string from_to_x = bounds ? "from: 0, to: 0.1, " : "", from_to_y = bounds ? "from: 0, to: 0.08, " : "";
    return "dt: 2.0e-5\nsteps: " + steps + "\nsearch: {skin: 0.0005, order: input}\nsave_state: true\n" + kMaterials + "particles:\n" +
           particles + "periodic:\n  x: {" + from_to_x + "stress: 2.0e4, max_strain_rate: 2}\n  y: {" + from_to_y +
           "stress: 1.0e4, max_strain_rate: 2}\nrecord: {every: 1.0e-3, quantities: [cell.lx, cell.sxx, cell.syy]}\n";
  };
  const std::string grains =
      "  - random: {material: sand, lower: [0, 0], upper: [0.1, 0.08], count: 70, diameter: [0.006, 0.009], seed: 5, "
      "vx: 0.3, vy: -0.2}\n";
  const fs::path dir = dssi::test::fresh_dir("roundtrip_periodic");
  REQUIRE(run_text(dir, "first", scene("6000", grains, true)).ok);
  REQUIRE(run_text(dir, "straight", scene("8000", grains, true)).ok);
  REQUIRE(run_text(dir, "resumed", scene("2000", "  - state: {file: first/state.csv}\n", false)).ok);
  const std::string a = body(dir / "straight" / "state.csv"), b = body(dir / "resumed" / "state.csv");
  CHECK(a.find("\ncell\n") != std::string::npos);
  CHECK(a == b);
  const LoadedState st = read_state(dir / "first" / "state.csv");
  REQUIRE(st.cell);
  CHECK(st.cell->length[0] < 0.1);  // the servo squeezed it
  CHECK(st.cell->strain_rate[0] != 0.0);
  fs::remove_all(dir);
}

TEST_CASE("random packing: no overlaps - diameters in range - an impossible one is an input error") {
  std::string why;
  const auto g = make_random_packing(0, 0, 0.2, 0.1, 200, 0.006, 0.009, 3, why);
  CHECK(why.empty());
  REQUIRE(g.size() == 200);
  for (std::size_t i = 0; i < g.size(); ++i) {
    CHECK(g[i].r >= 0.003);
    CHECK(g[i].r <= 0.0045);
    CHECK(g[i].x - g[i].r >= 0);
    CHECK(g[i].y + g[i].r <= 0.1);
    for (std::size_t j = i + 1; j < g.size(); ++j)
      CHECK(std::hypot(g[i].x - g[j].x, g[i].y - g[j].y) >= g[i].r + g[j].r);
  }
  const auto none = make_random_packing(0, 0, 0.05, 0.05, 500, 0.006, 0.009, 3, why);
  CHECK(why.find("could place only") != std::string::npos);
}

TEST_CASE("a settling run stops once the kinetic energy is below the criterion") {
  const fs::path dir = dssi::test::fresh_dir("settle");
  std::string yaml = settle_scene(200000, false);
  yaml.insert(0, "stop: {kinetic_energy_ratio: 1.0e-5, after: 0.05}\n");
  const RunOutcome o = run_text(dir, "settle", yaml);
  REQUIRE(o.ok);
  CHECK(o.steps < 200000);  // stopped early
  CHECK(static_cast<double>(o.steps) * 2.0e-5 > 0.05);
  fs::remove_all(dir);
}

// Golden outputs: small scenes, one per contact-kernel variant (and bonds), whose series.csv and
// state.csv (every number printed in shortest round-trip form, so every bit shows; the state in
// its version 1 layout) are hashed
// and compared with tests/golden/hashes.txt. A restructuring must leave every hash as it is; a
// change that alters arithmetic on purpose rewrites them, and its commit says so:
//
//     DSSI_GOLDEN_UPDATE=1 build/release/tests/dssi_tests -tc='golden*'
//
// The hashes hold for this project's build flags (no FMA contraction: -march=x86-64-v2).
#include <doctest/doctest.h>

#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>

#include "engine/world.hpp"
#include "runner/run_scene.hpp"
#include "runner/scene_file.hpp"
#include "temp_files.hpp"

using namespace dssi;
using namespace dssi::runner;
namespace fs = std::filesystem;

namespace {

// A box of fixed disks, a jittered soil lattice of two materials (so that a pair of different
// rolling models occurs), walls of the first soil's kind, and, when bonded, a block pushed into it. {soil} and {soil2} are the
// materials' contact keys; {extra} adds scene lines.
const char* const kTemplate = R"(name: golden
dt: 2.0e-5
steps: 4000
gravity: [0, -9.81]
search: {skin: 0.0005}
save_state: true
materials:
  wall: {density: 2650, k_n: 1.0e6, @wall}
  soil: {density: 2650, k_n: 1.0e6, @soil}
  soil2: {density: 2650, k_n: 1.0e6, @soil2}
particles:
  - box: {material: wall, group: walls, lower: [0, 0], upper: [0.12, 0.12], radius: 0.002}
  - lattice: {material: soil, group: soil, kind: hexagonal, origin: [0.008, 0.008],
              columns: 12, rows: 6, radius: 0.0035, spacing: 0.0072, radius_jitter: 0.2, seed: 3}
  - lattice: {material: soil2, group: soil2, kind: hexagonal, origin: [0.008, 0.05],
              columns: 12, rows: 4, radius: 0.0035, spacing: 0.0072, radius_jitter: 0.2, seed: 4,
              vx: 0.3, omega: 20}
@extra
record:
  every: 1.0e-3
  quantities: [kinetic_energy, contacts, group.soil.uy, group.soil2.omega, particle.100.fx]
)";

const char* const kBlock = R"(  - lattice: {material: block, group: block, kind: rectangular, origin: [0.04, 0.085],
              columns: 6, rows: 2, radius: 0.003, spacing: 0.006}
motion:
  - group: block
    vy: -0.2
)";

struct Variant {
  const char* name;
  const char* kernel;  // tangential, damping, rolling of the kernel it must select
  const char* soil;
  const char* soil2;
  bool block = false;
  const char* scene = nullptr;  // a scene of its own instead of the template
  bool input_order = false;     // `search.order: input`: the particles kept as listed
  const char* extra = nullptr;  // scene lines added to the template
  bool packed = false;          // the soil packed until most listed pairs touch (lanes pay)
  // the box and its soil 5 times as wide: several tiles of the spatial order
  // (engine/spatial_order.hpp), whose order (tiles on the curve, each tile's rim first) then
  // decides the sums' order; the template's box is a single tile
  bool wide = false;
};

// A periodic cell squeezed by its servo (the periodic kernels, images, wraps, the cell's sums
// and control), and grains settling in a box of flat walls under a servo lid (the wall pass).
const char* const kPeriodic = R"(name: golden-periodic
dt: 2.0e-5
steps: 4000
search: {skin: 0.0005}
save_state: true
materials:
  soil: {density: 2650, k_n: 1.0e6, k_t: 2.5e5, c_n: 30, c_t: 10, mu_t: 0.4, mu_r: 0.1, rolling: epsd}
particles:
  - random: {material: soil, group: soil, lower: [0, 0], upper: [0.12, 0.12], count: 250,
             diameter: [0.005, 0.007], seed: 3, vx: 0.2}
periodic:
  x: {from: 0, to: 0.12, stress: 2.0e3, max_strain_rate: 2}
  y: {from: 0, to: 0.12, stress: 1.0e3, max_strain_rate: 2}
record:
  every: 1.0e-3
  quantities: [kinetic_energy, contacts, cell.lx, cell.sxx, cell.syy, group.soil.ux]
)";
const char* const kFlatWalls = R"(name: golden-walls
dt: 2.0e-5
steps: 4000
gravity: [0, -9.81]
search: {skin: 0.0005}
save_state: true
materials:
  wall: {density: 2650, k_n: 1.0e6, k_t: 2.5e5, c_n: 30, c_t: 10, mu_t: 0.4}
  soil: {density: 2650, k_n: 1.0e6, k_t: 2.5e5, c_n: 30, c_t: 10, mu_t: 0.4, mu_r: 0.1, rolling: epsd}
particles:
  - lattice: {material: soil, group: soil, kind: hexagonal, origin: [0.008, 0.008],
              columns: 12, rows: 8, radius: 0.0035, spacing: 0.0072, radius_jitter: 0.2, seed: 3, vx: 0.3}
walls:
  - {name: floor, material: wall, plane: {point: [0, 0], normal: [0, 1]}}
  - {name: left, material: wall, segment: {from: [0, 0], to: [0, 0.2]}}
  - {name: right, material: wall, segment: {from: [0.1, 0], to: [0.1, 0.2]}}
  - {name: lid, material: wall, segment: {from: [0, 0.07], to: [0.1, 0.07]},
     servo: {force: {ramp: {t0: 0, t1: 0.04, to: 20}}, direction: [0, -1], max_speed: 0.2}}
record:
  every: 1.0e-3
  quantities: [kinetic_energy, contacts, wall.floor.fy, wall.lid.uy, wall.left.pressure]
)";

// Loads that differ between groups (a push on one soil, a weight and a torque on the other): the
// update's per-group lookup, where the other scenes take its path for loads the same on every group.
const char* const kGroupLoads = R"(loads:
  - {group: soil, fx: {ramp: {t0: 0, t1: 0.04, to: 0.5}}}
  - {group: soil2, fy: -2, torque: 1.0e-4}
)";

// The kernels of the linear normal law: tangential slot {off, on} x damping {off, on} x
// rolling {none, constant, epsd, mixed}; Hertz with linear and Mindlin
// tangential laws; then bonds.
const Variant kVariants[] = {
    {"plain", "- - none", "k_t: 0", "k_t: 0"},
    {"damped", "- D none", "c_n: 30", "c_n: 30"},
    {"friction", "T - none", "k_t: 2.5e5, mu_t: 0.4", "k_t: 2.5e5, mu_t: 0.4"},
    {"friction_damped", "T D none", "k_t: 2.5e5, c_n: 30, c_t: 10, mu_t: 0.4", "k_t: 2.5e5, c_n: 30, c_t: 10, mu_t: 0.4"},
    {"constant", "- - constant", "mu_r: 0.1, rolling: constant", "mu_r: 0.1"},
    {"constant_damped", "- D constant", "c_n: 30, mu_r: 0.1", "c_n: 30, mu_r: 0.1"},
    {"constant_friction", "T - constant", "k_t: 2.5e5, mu_t: 0.4, mu_r: 0.1", "k_t: 2.5e5, mu_t: 0.4, mu_r: 0.1"},
    {"constant_all", "T D constant", "k_t: 2.5e5, c_n: 30, c_t: 10, mu_t: 0.4, mu_r: 0.1", "k_t: 2.5e5, c_n: 30, c_t: 10, mu_t: 0.4, mu_r: 0.1"},
    {"epsd", "- - epsd", "mu_r: 0.1, rolling: epsd, k_roll: 2.0e5", "mu_r: 0.1, rolling: epsd, k_roll: 2.0e5"},
    {"epsd_damped", "- D epsd", "c_n: 30, mu_r: 0.1, rolling: epsd, k_roll: 2.0e5", "c_n: 30, mu_r: 0.1, rolling: epsd, k_roll: 2.0e5"},
    {"epsd_friction", "T - epsd", "k_t: 2.5e5, mu_t: 0.4, mu_r: 0.1, rolling: epsd", "k_t: 2.5e5, mu_t: 0.4, mu_r: 0.1, rolling: epsd"},
    {"epsd_all", "T D epsd", "k_t: 2.5e5, c_n: 30, c_t: 10, mu_t: 0.4, mu_r: 0.1, rolling: epsd, rolling_damping_ratio: 0.2",
     "k_t: 2.5e5, c_n: 30, c_t: 10, mu_t: 0.4, mu_r: 0.1, rolling: epsd, rolling_damping_ratio: 0.2"},
    {"mixed", "- - mixed", "mu_r: 0.1, rolling: constant", "mu_r: 0.1, rolling: epsd, k_roll: 2.0e5"},
    {"mixed_damped", "- D mixed", "c_n: 30, mu_r: 0.1", "c_n: 30, mu_r: 0.1, rolling: epsd"},
    {"mixed_friction", "T - mixed", "k_t: 2.5e5, mu_t: 0.4, mu_r: 0.1", "k_t: 2.5e5, mu_t: 0.3, mu_r: 0.1, rolling: epsd"},
    {"mixed_all", "T D mixed", "k_t: 2.5e5, c_n: 30, c_t: 10, mu_t: 0.4, mu_r: 0.1", "k_t: 2.5e5, c_n: 20, c_t: 10, mu_t: 0.4, mu_r: 0.1, rolling: epsd"},
    {"hertz", "hertz - - none", "normal: hertz, young: 1.0e8, poisson: 0.3", "normal: hertz, young: 1.0e8, poisson: 0.3"},
    {"hertz_friction", "hertz T D constant", "normal: hertz, young: 1.0e8, poisson: 0.3, restitution: 0.5, k_t: 2.5e5, mu_t: 0.4, mu_r: 0.1",
     "normal: hertz, young: 1.0e8, poisson: 0.2, restitution: 0.5, k_t: 2.5e5, mu_t: 0.4, mu_r: 0.1"},
    {"hertz_mindlin", "hertz T D epsd", "normal: hertz, young: 1.0e8, poisson: 0.3, restitution: 0.5, tangential: mindlin, mu_t: 0.4, mu_r: 0.1, rolling: epsd, k_roll: 2.0e5",
     "normal: hertz, young: 2.0e8, poisson: 0.25, restitution: 0.7, tangential: mindlin, mu_t: 0.4, mu_r: 0.1, rolling: epsd, k_roll: 2.0e5"},
    {"bonds", "T D mixed", "k_t: 2.5e5, c_n: 30, c_t: 10, mu_t: 0.4, mu_r: 0.1",
     "k_t: 2.5e5, c_n: 30, c_t: 10, mu_t: 0.4, mu_r: 0.1, rolling: epsd", true},
    {"periodic", "T D epsd", "", "", false, kPeriodic},
    {"flat_walls", "T D epsd", "", "", false, kFlatWalls},
    {"group_loads", "T - none", "k_t: 2.5e5, mu_t: 0.4", "k_t: 2.5e5, mu_t: 0.4", false, nullptr, false, kGroupLoads},
    // dense enough that `--lanes auto` runs the kernel in lanes (where the CPU has AVX2)
    {"friction_packed", "T D none", "k_t: 2.5e5, c_n: 30, c_t: 10, mu_t: 0.4", "k_t: 2.5e5, c_n: 30, c_t: 10, mu_t: 0.4",
     false, nullptr, false, nullptr, true},
    {"tiled", "T D none", "k_t: 2.5e5, c_n: 30, c_t: 10, mu_t: 0.4", "k_t: 2.5e5, c_n: 30, c_t: 10, mu_t: 0.4",
     false, nullptr, false, nullptr, false, true},
    // the input order, the default until spatial order became it: these three kept the hashes
    // they had then (plain, epsd_all, bonds)
    {"plain_input_order", "- - none", "k_t: 0", "k_t: 0", false, nullptr, true},
    {"epsd_all_input_order", "T D epsd", "k_t: 2.5e5, c_n: 30, c_t: 10, mu_t: 0.4, mu_r: 0.1, rolling: epsd, rolling_damping_ratio: 0.2",
     "k_t: 2.5e5, c_n: 30, c_t: 10, mu_t: 0.4, mu_r: 0.1, rolling: epsd, rolling_damping_ratio: 0.2", false, nullptr, true},
    {"bonds_input_order", "T D mixed", "k_t: 2.5e5, c_n: 30, c_t: 10, mu_t: 0.4, mu_r: 0.1",
     "k_t: 2.5e5, c_n: 30, c_t: 10, mu_t: 0.4, mu_r: 0.1, rolling: epsd", true, nullptr, true},
};

std::string scene_text(const Variant& v) {
  if (v.scene) return v.scene;
  std::string s = kTemplate;
  auto put = [&](const std::string& key, const std::string& text) { s.replace(s.find(key), key.size(), text); };
  put("@wall", v.soil);
  put("@soil2", v.soil2);
  put("@soil", v.soil);
  std::string extra;
  if (v.block) {
    // the block is bonded; its pairs with the soil stay compression-only
    s.insert(s.find("particles:"),
             "  block: {density: 2650, k_n: 2.0e7, c_n: 200, k_t: 5.0e6, c_t: 50, mu_t: 0.4, bonded: true}\n"
             "pairs:\n  - {materials: [block, soil], k_n: 1.0e6, bonded: false}\n"
             "  - {materials: [block, soil2], k_n: 1.0e6, bonded: false}\n");
    extra = kBlock;
  }
  if (v.extra) extra += v.extra;
  put("@extra", extra);
  if (v.input_order) put("search: {skin: 0.0005}", "search: {skin: 0.0005, order: input}");
  if (v.wide) {
    put("upper: [0.12, 0.12]", "upper: [0.6, 0.12]");
    put("columns: 12", "columns: 80");
    put("columns: 12", "columns: 80");
  }
  if (v.packed) {
    // a gravity that packs the soil onto the floor within the run's first half
    put("gravity: [0, -9.81]", "gravity: [0, -300]");
  }
  return s;
}

std::string kernel_of(const contact::Features& f) {
  using namespace contact;
  if (f.mixed(kNormal)) return "generic";
  const char* rolling[] = {"none", "constant", "epsd"};
  return std::string(f.only(kNormal) ? "hertz " : "") + (f.mixed(kTangential) ? "mixed" : f.only(kTangential) ? "T" : "-") +
         (f.damping ? " D " : " - ") + (f.mixed(kRolling) ? "mixed" : rolling[f.only(kRolling)]);
}

std::string particles_of(const std::string& state) { return state.substr(0, state.find("\ncontacts")); }

// The state file's numbers in the layout of version 1, which the hashes were taken of: without
// version 2's header lines and closing line, and with the walls and cell sections only where the
// scene has walls or a periodic cell (version 1 wrote them only then). Every number and its
// place is unchanged, so the hashes still prove every bit.
std::string in_version_1_layout(std::string state, const std::string& scene) {
  auto cut = [&](const std::string& text) {
    const auto at = state.find(text);
    REQUIRE(at != std::string::npos);
    state.erase(at, text.size());
  };
  state.replace(0, std::string("# dssi state 2").size(), "# dssi state 1");
  const auto counts = state.find("# counts ");
  REQUIRE(counts != std::string::npos);
  state.erase(counts, state.find('\n', counts) - counts + 1);
  const auto materials = state.find("# materials ");
  REQUIRE(materials != std::string::npos);
  state.erase(materials, state.find('\n', materials) - materials + 1);
  cut("end\n");
  if (scene.find("\nwalls:") == std::string::npos) cut("walls\nwall,i,tangential,rolling\n");
  if (scene.find("\nperiodic:") == std::string::npos) cut("cell\naxis,centre,length,strain_rate,servo_response\n");
  return state;
}

std::uint64_t fnv1a(const std::string& text, std::uint64_t h = 1469598103934665603ull) {
  for (unsigned char c : text) h = (h ^ c) * 1099511628211ull;
  return h;
}

std::string hex(std::uint64_t h) {
  std::ostringstream o;
  o << std::hex << h;
  return o.str();
}

const fs::path kHashes = fs::path(DSSI_SOURCE_DIR) / "tests" / "golden" / "hashes.txt";

std::map<std::string, std::string> read_hashes() {
  std::map<std::string, std::string> out;
  std::ifstream in(kHashes);
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream fields(line);
    std::string name, hash;
    fields >> name >> hash;
    out[name] = hash;
  }
  return out;
}

}  // namespace

TEST_CASE("golden outputs of every kernel variant are unchanged bit for bit") {
  const bool update = std::getenv("DSSI_GOLDEN_UPDATE") != nullptr;
  const auto expected = read_hashes();
  const auto dir = test::fresh_dir("golden");
  std::ostringstream written;
  written << "# FNV-1a of series.csv + state.csv per scene of tests/test_golden.cpp\n";
  for (const Variant& v : kVariants) {
    CAPTURE(v.name);
    const RunSpec spec = load_scene_text(scene_text(v), std::string(v.name) + ".yaml");
    // the scene runs the kernel it is named for
    CHECK(kernel_of(World(spec.scene).features()) == v.kernel);
    RunOptions opt;
    opt.out = dir / v.name;
    opt.threads = 1;
    opt.progress_seconds = 1e9;
    const RunOutcome o = run_scene(spec, opt);
    REQUIRE(o.ok);
    const std::string hash = hex(fnv1a(in_version_1_layout(test::read_file(opt.out / "state.csv"), scene_text(v)),
                                       fnv1a(test::read_file(opt.out / "series.csv"))));
    written << v.name << " " << hash << "\n";
    // the generic kernel (every slot compiled in, run-time switches) only adds code, never
    // changes arithmetic: same bits for every specialisation
    RunOptions generic = opt;
    generic.out = dir / (std::string(v.name) + "_generic");
    generic.generic_kernel = true;
    REQUIRE(run_scene(spec, generic).ok);
    CHECK(test::read_file(generic.out / "series.csv") == test::read_file(opt.out / "series.csv"));
    // (its history of a slot the scene lacks, such as xi under mu_t = 0, is saved but acts on
    // nothing: the particles must agree)
    CHECK(particles_of(test::read_file(generic.out / "state.csv")) == particles_of(test::read_file(opt.out / "state.csv")));
    // the run above chose SIMD lanes where they pay (--lanes auto); the scalar kernel on every
    // step gives the same bits
    if (v.packed && cpu_has_pair_lanes(PairLanes::avx2)) {  // it does test the lanes
      const std::string summary = test::read_file(opt.out / "summary.json");
      const std::string key = "\"lane_steps\": ";
      const auto at = summary.find(key);
      REQUIRE(at != std::string::npos);
      CHECK(std::stoull(summary.substr(at + key.size())) > 0);
    }
    RunOptions scalar = opt;
    scalar.out = dir / (std::string(v.name) + "_scalar");
    scalar.lanes = "scalar";
    REQUIRE(run_scene(spec, scalar).ok);
    CHECK(test::read_file(scalar.out / "series.csv") == test::read_file(opt.out / "series.csv"));
    CHECK(test::read_file(scalar.out / "state.csv") == test::read_file(opt.out / "state.csv"));
    if (!update) {
      REQUIRE_MESSAGE(expected.count(v.name) == 1, "no golden hash for this scene: run with DSSI_GOLDEN_UPDATE=1");
      CHECK(expected.at(v.name) == hash);
    }
  }
  if (update) {
    fs::create_directories(kHashes.parent_path());
    std::ofstream(kHashes) << written.str();
    MESSAGE("golden hashes written to " << kHashes.string());
  }
  if (!std::getenv("DSSI_GOLDEN_KEEP")) fs::remove_all(dir);
}

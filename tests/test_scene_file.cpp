// Scene files: errors name file, line and key; nothing runs or is written for a bad file; a
// good file runs to byte-identical results.
#include <doctest/doctest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "engine/parallel.hpp"
#include "runner/model_table.hpp"
#include "runner/run_scene.hpp"
#include "runner/scene_file.hpp"
#include "runner/yaml_reader.hpp"
#include "temp_files.hpp"

using namespace dssi;
using namespace dssi::runner;
namespace fs = std::filesystem;

namespace {

const std::string kGood = R"(name: two-disks
dt: 1.0e-5
steps: 2000
gravity: [0, -9.81]
materials:
  sand: {density: 2500, k_n: 1.0e6, c_n: 20, k_t: 2.0e5, mu_t: 0.5, mu_r: 0.1}
particles:
  - row: {material: sand, start: [0, 0], count: 5, radius: 0.01, fixed: true, group: floor}
  - disk: {material: sand, x: 0.02, y: 0.021, radius: 0.01, vx: 0.1}
record:
  every: 1.0e-4
  quantities: [kinetic_energy, contacts, group.sand.uy, particle.5.vx]
)";

// kGood with 600 more disks, a jittered lattice thrown onto a floor of its own: enough particles
// (kMinParallelItems = 512) for every parallel loop to run on both threads
std::string good_with_heap() {
  std::string big = kGood;
  big.insert(big.find("record:"),
             "  - row: {material: sand, start: [1.0, 0.0], count: 40, radius: 0.01, fixed: true, group: floor}\n"
             "  - lattice: {material: sand, group: heap, origin: [1.0, 0.025], columns: 30, rows: 20, radius: 0.01, vy: -1,"
             " spacing: 0.02, radius_jitter: 0.1, seed: 5}\n");
  return big;
}

std::string error_of(const fs::path& file) {
  try {
    load_scene_file(file.string());
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST_CASE("a valid scene file loads into the scene it describes") {
  const auto dir = test::fresh_dir("good");
  const RunSpec spec = load_scene_file(test::write_file(dir, "s.yaml", kGood).string());
  CHECK(spec.scene.particles.size() == 6);
  CHECK(spec.steps == 2000);
  CHECK(spec.record_every == 10);
  CHECK(spec.scene.groups == std::vector<std::string>{"floor", "sand"});
  CHECK(spec.scene.materials[0].model[contact::kRolling] == *contact::model_index(contact::kRolling, "constant"));  // no model named
  CHECK(spec.scene.particles.fixed[0] == 1);
  CHECK(spec.scene.particles.vx[5] == 0.1);
  // mass = density * pi r^2 * thickness
  CHECK(spec.scene.particles.mass[5] == doctest::Approx(2500 * 3.141592653589793 * 1e-4));
  fs::remove_all(dir);
}

TEST_CASE("errors name the file - the line and the key - and all of them are reported at once") {
  const auto dir = test::fresh_dir("bad");
  std::string bad = kGood;
  bad.replace(bad.find("k_n: 1.0e6"), 10, "k_n: stiff");          // wrong type, line 6
  bad.replace(bad.find("mu_t: 0.5"), 9, "mu_tt: 0.5");             // unknown key, line 6
  bad.replace(bad.find("group.sand.uy"), 13, "group.clay.uy");     // unknown group
  bad += "loads:\n  - group: floor\n    fy: 10\n";                  // load on fixed particles
  const auto file = test::write_file(dir, "bad.yaml", bad);
  const std::string msg = error_of(file);
  CAPTURE(msg);
  CHECK(msg.find("4 errors") != std::string::npos);
  CHECK(msg.find(file.string() + ":6:") != std::string::npos);
  CHECK(msg.find("materials.sand.k_n: expected a number, got 'stiff'") != std::string::npos);
  CHECK(msg.find("materials.sand.mu_tt: unknown key") != std::string::npos);
  CHECK(msg.find("no particle group named 'clay'") != std::string::npos);
  CHECK(msg.find("loads[0].group: group 'floor' holds fixed boundary particles") != std::string::npos);
  fs::remove_all(dir);
}

TEST_CASE("syntax errors - missing keys and bad values are reported with their place") {
  const auto dir = test::fresh_dir("bad2");
  CHECK(error_of(test::write_file(dir, "a.yaml", "dt: [1\n")).find("a.yaml:") != std::string::npos);
  CHECK(error_of(test::write_file(dir, "a.yaml", "dt: [1\n")).find("YAML syntax error") != std::string::npos);
  std::string no_dt = kGood;
  no_dt.erase(no_dt.find("dt: 1.0e-5\n"), 11);
  CHECK(error_of(test::write_file(dir, "b.yaml", no_dt)).find("dt: missing") != std::string::npos);
  std::string neg = kGood;
  neg.replace(neg.find("radius: 0.01, vx"), 12, "radius: -0.01");
  CHECK(error_of(test::write_file(dir, "c.yaml", neg)).find("particles[1].disk.radius: must be positive") != std::string::npos);
  std::string roll = kGood;
  roll.replace(roll.find("mu_r: 0.1"), 9, "mu_r: 0.1, rolling: sticky");
  CHECK(error_of(test::write_file(dir, "d.yaml", roll)).find("expected none, constant or epsd, got 'sticky'") != std::string::npos);
  fs::remove_all(dir);
}

TEST_CASE("dt above the critical step is refused before anything runs - naming where dt is set") {
  const auto dir = test::fresh_dir("dt");
  std::string fast = kGood;
  fast.replace(fast.find("dt: 1.0e-5"), 10, "dt: 1.0e-3");
  const auto file = test::write_file(dir, "fast.yaml", fast);
  const RunSpec spec = load_scene_file(file.string());
  RunOptions opt;
  opt.out = dir / "out";
  try {
    run_scene(spec, opt);
    FAIL("accepted a dt above critical");
  } catch (const InputError& e) {
    const std::string msg = e.what();
    CHECK(msg.find(file.string() + ":2:") != std::string::npos);
    CHECK(msg.find("critical time step") != std::string::npos);
  }
  CHECK_FALSE(fs::exists(dir / "out" / "series.csv"));
  CHECK_FALSE(fs::exists(dir / "out" / "summary.json"));
  fs::remove_all(dir);
}

TEST_CASE("a run writes complete results - byte-identical for 1 and 2 threads") {
  const auto dir = test::fresh_dir("run");
  const std::string big = good_with_heap();
  const RunSpec spec = load_scene_file(test::write_file(dir, "s.yaml", big).string());
  REQUIRE(spec.scene.particles.size() >= kMinParallelItems);
  std::string series[2];
  for (int t : {1, 2}) {
    RunOptions opt;
    opt.out = dir / ("out" + std::to_string(t));
    opt.threads = t;
    const RunOutcome o = run_scene(spec, opt);
    REQUIRE(o.ok);
    CHECK(fs::exists(opt.out / "summary.json"));
    CHECK_FALSE(fs::exists(opt.out / "series.csv.partial"));
    series[t - 1] = test::read_file(opt.out / "series.csv");
    CHECK(test::read_file(opt.out / "summary.json").find("\"status\": \"ok\"") != std::string::npos);
  }
  CHECK(series[0] == series[1]);
  // header + one row at t = 0 + one every 10 steps
  CHECK(std::count(series[0].begin(), series[0].end(), '\n') == 1 + 1 + 200);
  CHECK(series[0].rfind("time,kinetic_energy,contacts,group.sand.uy,particle.5.vx,thickness_m\n", 0) == 0);
  fs::remove_all(dir);
}

namespace {

// A number field of a summary.json ("key": value), NaN where absent.
double summary_number(const std::string& json, const std::string& key) {
  const auto at = json.find("\"" + key + "\": ");
  return at == std::string::npos ? std::nan("") : std::strtod(json.c_str() + at + key.size() + 4, nullptr);
}

}  // namespace

TEST_CASE("summary.json's rate is over stepping time - setup and outputs are timed apart") {
  const auto dir = test::fresh_dir("rate");
  // a frame of every particle after every step: writing dominates the loop's wall time
  std::string scene = kGood;
  scene += "vtk: {every: 1.0e-5}\n";
  RunOptions opt;
  opt.out = dir / "out";
  opt.progress_seconds = 1e9;
  REQUIRE(run_scene(load_scene_file(test::write_file(dir, "s.yaml", scene).string()), opt).ok);
  const std::string s = test::read_file(opt.out / "summary.json");
  const double stepping = summary_number(s, "stepping_time_s"), wall = summary_number(s, "wall_time_s");
  // the one definition: particles x steps / the time inside World::step (its three phases)
  CHECK(stepping == doctest::Approx(summary_number(s, "search_time_s") + summary_number(s, "forces_time_s") +
                                    summary_number(s, "update_time_s")).epsilon(1e-9));
  CHECK(summary_number(s, "particle_steps_per_second") ==
        doctest::Approx(summary_number(s, "particles") * summary_number(s, "steps") / stepping).epsilon(1e-9));
  // 2,001 frames cost more than 2,000 steps of 6 disks, and none of it is stepping
  CHECK(wall > 2 * stepping);
  CHECK(summary_number(s, "setup_time_s") > 0);
  fs::remove_all(dir);
}

TEST_CASE("search.order: spatial runs the physics of the listed order - outputs by the scene's numbers") {
  const auto dir = test::fresh_dir("order");
  // the thread test's heap, with a state saved at the end
  std::string scene = good_with_heap();
  scene += "save_state: true\nsteps: 300\n";
  scene.replace(scene.find("steps: 2000\n"), 12, "");
  std::string state[2];
  for (int k = 0; k < 2; ++k) {
    std::string s = scene + (k ? "search: {skin: 0.001, order: spatial}\n" : "search: {skin: 0.001, order: input}\n");
    const RunSpec spec = load_scene_file(test::write_file(dir, k ? "spatial.yaml" : "input.yaml", s).string());
    CHECK(spec.scene.spatial_order == (k == 1));
    RunOptions opt;
    opt.out = dir / (k ? "out_spatial" : "out_input");
    opt.progress_seconds = 1e9;
    REQUIRE(run_scene(spec, opt).ok);
    state[k] = test::read_file(opt.out / "state.csv");
  }
  // the same particles in the same rows; positions equal to the rounding that the sums' order
  // moves (300 steps of a loose heap: far from chaotic growth, so well under a micrometre)
  std::istringstream a(state[0]), b(state[1]);
  std::string la, lb;
  std::size_t rows = 0;
  double worst = 0;
  while (std::getline(a, la) && std::getline(b, lb) && la != "contacts") {
    if (la.rfind("sand,", 0) != 0) continue;
    ++rows;
    auto field = [](const std::string& line, int k) {
      std::size_t at = 0;
      for (int c = 0; c < k; ++c) at = line.find(',', at) + 1;
      return std::stod(line.substr(at));
    };
    CHECK(field(la, 9) == field(lb, 9));  // the radius: the same disk in the same row
    worst = std::max({worst, std::abs(field(la, 3) - field(lb, 3)), std::abs(field(la, 4) - field(lb, 4))});
  }
  CHECK(rows == 646);
  CHECK(worst < 1e-6);
  // a bad value names its key and line
  const fs::path bad = test::write_file(dir, "bad.yaml", scene + "search: {order: sorted}\n");
  const std::string e = error_of(bad);
  CHECK(e.find("bad.yaml:") != std::string::npos);
  CHECK(e.find("search.order") != std::string::npos);
  CHECK(e.find("expected spatial or input") != std::string::npos);
  const fs::path bad_every = test::write_file(dir, "bad_every.yaml", scene + "search: {reorder_every: -5}\n");
  const std::string e2 = error_of(bad_every);
  CHECK(e2.find("bad_every.yaml:") != std::string::npos);
  CHECK(e2.find("search.reorder_every") != std::string::npos);
  CHECK(e2.find("got -5") != std::string::npos);
  // where it cannot act, it says so (and the scene runs)
  const fs::path idle = test::write_file(dir, "idle.yaml", scene + "search: {order: input, reorder_every: 100}\n");
  const RunSpec idle_spec = load_scene_file(idle.string());
  const auto said = std::find_if(idle_spec.warnings.begin(), idle_spec.warnings.end(), [](const std::string& w) {
    return w.find("search.reorder_every has no effect with search.order: input") != std::string::npos;
  });
  REQUIRE(said != idle_spec.warnings.end());
  CHECK(said->find("idle.yaml:") != std::string::npos);
  fs::remove_all(dir);
}

TEST_CASE("a run that blows up is marked failed - names the step - and leaves no series.csv") {
  const auto dir = test::fresh_dir("blowup");
  // A bonded pair at omega dt = 5 > 2: the leapfrog amplitude grows ~23-fold per step.
  const std::string wild = R"(dt: 1.0e-3
allow_unstable_dt: true
steps: 2000
materials:
  glue: {density: 2500, k_n: 2.0e7, bonded: true}
particles:
  - disk: {material: glue, x: 0, y: 0, radius: 0.01, vx: 0.1}
  - disk: {material: glue, x: 0.02, y: 0, radius: 0.01}
)";
  const RunSpec spec = load_scene_file(test::write_file(dir, "w.yaml", wild).string());
  RunOptions opt;
  opt.out = dir / "out";
  const RunOutcome o = run_scene(spec, opt);
  CHECK_FALSE(o.ok);
  CHECK(o.error.find("blow-up at step") != std::string::npos);
  CHECK_FALSE(fs::exists(opt.out / "series.csv"));
  CHECK(test::read_file(opt.out / "summary.json").find("\"status\": \"failed\"") != std::string::npos);
  fs::remove_all(dir);
}

namespace {

// Runs the scene into `out` and returns its summary.json without spaces or newlines.
std::string compact_summary_of(const RunSpec& spec, const fs::path& out) {
  RunOptions opt;
  opt.out = out;
  opt.progress_seconds = 1e9;
  REQUIRE(run_scene(spec, opt).ok);
  std::string json = test::read_file(out / "summary.json");
  json.erase(std::remove_if(json.begin(), json.end(), [](char c) { return c == ' ' || c == '\n'; }), json.end());
  return json;
}

// The message run_scene raises for a scene the engine refuses (empty when it runs).
std::string run_error_of(const fs::path& file) {
  try {
    RunOptions opt;
    opt.out = file.parent_path() / "out";
    run_scene(load_scene_file(file.string()), opt);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

const std::string kHertz = R"(dt: 1.0e-6
steps: 100
materials:
  steel: {density: 7800, normal: hertz, young: 2.0e11, poisson: 0.3, restitution: 0.8, tangential: mindlin, mu_t: 0.3}
  sand: {density: 2500, k_n: 1.0e6}
particles:
  - disk: {material: steel, x: 0, y: 0, radius: 0.01, vx: 0.1}
  - disk: {material: steel, x: 0.0201, y: 0, radius: 0.01}
)";

}  // namespace

TEST_CASE("contact models: keys of the chosen models only - refusals name the key and its line") {
  const auto dir = test::fresh_dir("models");
  // Hertz-Mindlin from a scene file runs, and summary.json names the models it ran
  const auto good = test::write_file(dir, "h.yaml", kHertz);
  RunOptions opt;
  opt.out = dir / "out";
  REQUIRE(run_scene(load_scene_file(good.string()), opt).ok);
  const std::string summary = test::read_file(opt.out / "summary.json");
  CHECK(summary.find("\"normal\": \"hertz\"") != std::string::npos);
  CHECK(summary.find("\"tangential\": \"mindlin\"") != std::string::npos);
  CHECK(summary.find("\"young\": 200000000000") != std::string::npos);
  // a key of a model the material does not use runs, with a warning that it was ignored
  std::string unused_key = kHertz;
  unused_key.replace(unused_key.find("mu_t: 0.3"), 9, "mu_t: 0.3, k_t: 1.0e6");
  const RunSpec unused = load_scene_file(test::write_file(dir, "k.yaml", unused_key).string());
  REQUIRE(unused.warnings.size() == 1);
  CHECK(unused.warnings[0] == "materials.steel.k_t: is a key of tangential: linear, which this material does not use: ignored");
  // a required key missing, a value out of range
  std::string no_young = kHertz;
  no_young.replace(no_young.find("young: 2.0e11, "), 15, "");
  CHECK(error_of(test::write_file(dir, "y.yaml", no_young)).find("materials.steel.young: missing (normal: hertz needs it") != std::string::npos);
  std::string bad_nu = kHertz;
  bad_nu.replace(bad_nu.find("poisson: 0.3"), 12, "poisson: 0.7");
  CHECK(error_of(test::write_file(dir, "n.yaml", bad_nu)).find("materials.steel.poisson: must lie in (-1, 0.5)") != std::string::npos);
  // Mindlin without Hertz: refused while the world is built, pointed at the tangential key (line 4)
  std::string mindlin_linear = kHertz;
  const std::string hertz_keys = "normal: hertz, young: 2.0e11, poisson: 0.3, restitution: 0.8, ";
  mindlin_linear.replace(mindlin_linear.find(hertz_keys), hertz_keys.size(), "k_n: 1.0e7, ");
  const auto ml = test::write_file(dir, "ml.yaml", mindlin_linear);
  const std::string msg = run_error_of(ml);
  CAPTURE(msg);
  CHECK(msg.find(ml.string() + ":4:") != std::string::npos);
  CHECK(msg.find("materials.steel.tangential: pair steel-steel: tangential mindlin needs normal: hertz, not linear") != std::string::npos);
  // two materials of different normal models meet without a pair entry choosing one
  std::string mixed = kHertz;
  const std::string second = "  - disk: {material: steel, x: 0.0201";
  mixed.replace(mixed.find(second), second.size(), "  - disk: {material: sand, x: 0.0201");
  const auto mx = test::write_file(dir, "mx.yaml", mixed);
  CHECK(run_error_of(mx).find("have different normal models: give a pairs: entry") != std::string::npos);
  // a pair entry may not give a material's own modulus
  std::string pair_young = mixed + "pairs:\n  - {materials: [steel, sand], normal: hertz, tangential: mindlin, young: 1.0e9}\n";
  CHECK(run_error_of(test::write_file(dir, "py.yaml", pair_young)).find("young is a property of a material, not of a pair") != std::string::npos);
  // a pair entry choosing Hertz for a material that has no modulus
  std::string no_modulus = mixed + "pairs:\n  - {materials: [steel, sand], normal: hertz, tangential: mindlin}\n";
  CHECK(run_error_of(test::write_file(dir, "nm.yaml", no_modulus)).find("pair steel-sand: normal hertz needs young of sand") != std::string::npos);
  fs::remove_all(dir);
}

TEST_CASE("docs/physics.md lists the contact models and keys the registry has") {
  const std::string docs = test::read_file(fs::path(DSSI_SOURCE_DIR) / "docs" / "physics.md");
  const std::string begin = "<!-- models:begin -->\n", end = "<!-- models:end -->";
  const auto a = docs.find(begin), b = docs.find(end);
  REQUIRE(a != std::string::npos);
  REQUIRE(b != std::string::npos);
  // regenerate with: build/release/dssi models, pasted between the markers
  CHECK(docs.substr(a + begin.size(), b - a - begin.size()) == contact_model_table());
}

TEST_CASE("walls: a box of flat walls carries the sample's weight - bad walls are named by key") {
  const auto dir = test::fresh_dir("walls");
  // 40 disks settled in a box of one half-plane floor and two segment walls: at rest the floor's
  // recorded reaction is the disks' weight (the frictionless walls carry none of it)
  const std::string box = R"(dt: 2.0e-5
duration: 1.5
gravity: [0, -9.81]
materials:
  sand: {density: 2500, k_n: 1.0e6, c_n: 200, k_t: 5.0e5, c_t: 80, mu_t: 0.3, mu_r: 0.05, rolling: epsd}
  steel: {density: 7800, k_n: 1.0e7, c_n: 200}
particles:
  - random: {material: sand, group: sand, lower: [0.005, 0.005], upper: [0.095, 0.1], count: 40, diameter: [0.008, 0.01], seed: 3}
walls:
  - {name: floor, material: steel, plane: {point: [0, 0], normal: [0, 2]}}
  - {name: left, material: steel, segment: {from: [0, 0], to: [0, 0.2]}}
  - {name: right, material: steel, segment: {from: [0.1, 0], to: [0.1, 0.2]}}
record:
  every: 0.01
  quantities: [kinetic_energy, wall.floor.fy, wall.floor.fx, wall.left.fy, wall.right.uy]
)";
  // Over the last 1,000 steps the walls' impulse on the disks plus gravity's is their momentum
  // change, exactly up to rounding (each kick adds F dt / m to v). The floor's mean reaction is
  // then the weight plus the lid's mean push, up to that momentum change over the window, which
  // settling made small.
  struct Balance {
    double weight = 0, dp = 0, impulse = 0, floor = 0, lid = 0, window = 0;
    double lid_loaded = 0, lid_stress = 0;  // at the end
  };
  auto settle = [&](const std::string& text) {
    const RunSpec spec = load_scene_file(test::write_file(dir, "box.yaml", text).string());
    Balance b;
    for (double m : spec.scene.particles.mass) b.weight += m * 9.81;
    World w(spec.scene);
    w.run(spec.steps - 1000);
    auto momentum = [&] {
      double py = 0;
      for (std::size_t i = 0; i < w.particles().size(); ++i) py += w.particles().mass[i] * w.particles().vy[i];
      return py;
    };
    const double p0 = momentum();
    const WallSet& walls = w.walls();
    for (int n = 0; n < 1000; ++n) {
      w.step();
      b.floor += walls.fy[0] * w.dt();
      if (walls.walls.size() > 3) b.lid += walls.fy[3] * w.dt();  // the disks push the lid up
      b.impulse -= b.weight * w.dt();
      for (double f : walls.fy) b.impulse -= f * w.dt();
    }
    b.window = 1000 * w.dt();
    b.dp = momentum() - p0;
    if (walls.walls.size() > 3) {
      b.lid_loaded = walls.loaded_length[3];
      b.lid_stress = wall_stress(walls, 3, 1.0, true);
    }
    // a frictionless wall takes no vertical force (to the rounding of its closest point)
    CHECK(std::abs(walls.fy[1]) < 1e-12 * b.weight);
    return b;
  };
  {
    const RunSpec spec = load_scene_file(test::write_file(dir, "box.yaml", box).string());
    REQUIRE(spec.scene.walls.size() == 3);
    CHECK(spec.scene.walls[0].kind == Wall::Kind::half_plane);
    CHECK(spec.scene.walls[2].bx == 0.1);
  }
  SUBCASE("the floor carries the weight") {
    const Balance b = settle(box);
    CHECK(b.dp == doctest::Approx(b.impulse).epsilon(1e-9).scale(b.weight * b.window));
    CHECK(std::abs(b.floor / b.window + b.weight) <= std::abs(b.dp) / b.window + 1e-9 * b.weight);
    CHECK(std::abs(b.dp) / b.window < 1e-3 * b.weight);  // and it is at rest
  }
  // a servo lid with the target `target`: the floor carries the weight plus the lid's push
  auto under_lid = [&](const std::string& target) {
    std::string text = box;
    text.insert(text.find("record:"),
                "  - {name: lid, material: steel, segment: {from: [0, 0.12], to: [0.1, 0.12]}, "
                "servo: {" + target + ", direction: [0, -1], max_speed: 0.2}}\n");
    text.replace(text.find("wall.right.uy"), 13, "wall.lid.stress");
    const Balance b = settle(text);
    CHECK(b.dp == doctest::Approx(b.impulse).epsilon(1e-9).scale(b.weight * b.window));
    CHECK(std::abs(b.floor / b.window + b.weight + b.lid / b.window) <= std::abs(b.dp) / b.window + 1e-9 * b.weight);
    return b;
  };
  SUBCASE("under a servo lid at 1 kPa the floor carries the weight plus the lid's 100 N") {
    const Balance b = under_lid("stress: 1000");
    CHECK(b.lid / b.window == doctest::Approx(100).epsilon(1e-3));  // at rest the servo holds its target
  }
  SUBCASE("a membrane at 1 kPa pushes 1 kPa over the disks it bears on: the floor carries that too") {
    const Balance b = under_lid("pressure: 1000");
    // at rest the servo holds its target: 1 kPa over the lid's loaded length, the extent of the
    // disks under it (their diameters at least, the 0.1 m box at most)
    CHECK(b.lid_loaded <= 0.1);
    CHECK(b.lid_loaded >= 0.008);
    CHECK(b.lid / b.window == doctest::Approx(1000 * b.lid_loaded).epsilon(1e-3));
    CHECK(b.lid_stress == doctest::Approx(1000).epsilon(1e-3));
  }
  for (auto [bad, what] : std::initializer_list<std::pair<const char*, const char*>>{
           {"  - {name: lid, material: steel, plane: {point: [0, 0], normal: [0, 0]}}\n", "walls[3].plane.normal: the normal is zero"},
           {"  - {name: lid, material: tin, segment: {from: [0, 0], to: [1, 0]}}\n", "walls[3].material: no material named 'tin'"},
           {"  - {name: lid, material: steel, segment: {from: [1, 0], to: [1, 0]}}\n", "walls[3].segment.to: the segment has no length"},
           {"  - {name: left, material: steel, segment: {from: [0, 0], to: [1, 0]}}\n", "walls[3].name: a second wall named 'left'"},
           {"  - {name: lid, material: steel}\n", "walls[3]: a wall needs a segment"},
           {"  - {name: lid, material: steel, plane: {point: [0, 1], normal: [0, -1]}, servo: {stress: 1, direction: [0, -1], max_speed: 1}}\n",
            "walls[3].servo.stress: a stress target needs a segment"},
           {"  - {name: lid, material: steel, segment: {from: [0, 1], to: [1, 1]}, velocity: [0, 1], servo: {force: 1, direction: [0, -1], max_speed: 1}}\n",
            "walls[3].servo: a wall has a velocity or a servo, not both"},
           {"  - {name: lid, material: steel, segment: {from: [0, 1], to: [1, 1]}, servo: {force: 1, direction: [0, -1], max_speed: 1, gain_factor: 2}}\n",
            "walls[3].servo.gain_factor: must be at most 1"}}) {
    std::string text = box;
    text.insert(text.find("record:"), bad);
    const std::string msg = error_of(test::write_file(dir, "bad.yaml", text));
    CAPTURE(msg);
    CHECK(msg.find(what) != std::string::npos);
  }
  std::string text = box;
  text.replace(text.find("wall.right.uy"), 13, "wall.roof.uy");
  CHECK(error_of(test::write_file(dir, "bad.yaml", text)).find("no wall named 'roof'") != std::string::npos);
  text = box;
  text.replace(text.find("wall.right.uy"), 13, "wall.floor.sigma");
  CHECK(error_of(test::write_file(dir, "bad.yaml", text)).find("for a segment, stress (over its length); not 'sigma'") != std::string::npos);
  text = box;
  text.replace(text.find("wall.right.uy"), 13, "wall.floor.stress");
  CHECK(error_of(test::write_file(dir, "bad.yaml", text)).find("wall 'floor' is a plane") != std::string::npos);
  fs::remove_all(dir);
}

TEST_CASE("summary.json lists the walls - where they ended and what moved them") {
  const auto dir = test::fresh_dir("walls_summary");
  // no particle touches the lid: its servo closes at max_speed, 0.1 m/s x 0.01 s = 1 mm
  const RunSpec spec = load_scene_file(test::write_file(dir, "s.yaml", R"(dt: 2.0e-5
duration: 0.01
materials:
  sand: {density: 2500, k_n: 1.0e6}
particles:
  - disk: {material: sand, x: 0.02, y: 0.02, radius: 0.01}
walls:
  - {name: floor, material: sand, plane: {point: [0, 0], normal: [0, 1]}, velocity: [0.5, 0]}
  - {name: lid, material: sand, segment: {from: [0, 0.1], to: [0.1, 0.1]}, servo: {force: 5, direction: [0, -1], max_speed: 0.1}}
)").string());
  const std::string json = compact_summary_of(spec, dir / "out");
  CAPTURE(json.substr(json.find("\"walls\"")));
  // the value after `prefix`, which must be in the summary
  auto number_after = [&](const std::string& prefix) {
    const auto at = json.find(prefix);
    REQUIRE(at != std::string::npos);
    return std::stod(json.substr(at + prefix.size()));
  };
  // 500 steps of 0.5 m/s x dt, summed: equal to 5 mm up to the rounding of the sum
  CHECK(number_after(R"("name":"floor","material":"sand","kind":"plane","point":[)") == doctest::Approx(0.005).epsilon(1e-12));
  CHECK(json.find(R"("normal":[0,1],"velocity":[0.5,0])") != std::string::npos);
  const double y = number_after(R"("name":"lid","material":"sand","kind":"segment","from":[0,)");
  CHECK(y == doctest::Approx(0.1 - 0.1 * 0.01).epsilon(1e-12));
  const auto lid = json.find(R"("name":"lid")");
  CHECK(json.find(R"("servo_force":5)", lid) != std::string::npos);
  fs::remove_all(dir);
}

TEST_CASE("periodic: input errors name the axis and key - summary.json lists the cell") {
  const auto dir = test::fresh_dir("periodic_errors");
  const std::string base = R"(dt: 2.0e-5
steps: 10
materials:
  sand: {density: 2500, k_n: 1.0e6}
particles:
  - lattice: {material: sand, kind: hexagonal, origin: [0.0025, 0.0043301270189221932], columns: 12, rows: 12, radius: 0.005, spacing: 0.01}
record: {every: 1.0e-4, quantities: [cell.lx, cell.sxx, group.sand.ux]}
periodic:
)";
  const std::string cell_y = "  y: {from: 0, to: 0.10392304845413264}\n";
  for (auto [bad, what] : std::initializer_list<std::pair<std::string, const char*>>{
           {"  x: {from: 0, to: 0.12, size: 3}\n" + cell_y, "periodic.x.size: unknown key"},
           {"  x: {from: 0.12, to: 0.12}\n" + cell_y, "periodic.x.to: the cell's upper bound must lie above"},
           {"  x: {from: 0, to: 0.12, stress: 1.0e3}\n" + cell_y, "periodic.x.max_strain_rate: "},
           {"  x: {from: 0, to: 0.12, strain_rate: 0.1, stress: 1.0e3, max_strain_rate: 1}\n" + cell_y,
            "periodic.x: an axis has a strain_rate or a stress, not both"},
           {"  x: {from: 0, to: 0.12, strain_rate: 0.1, gain_factor: 0.5}\n" + cell_y, "periodic.x.gain_factor: only a stress servo"},
           {"  x: {from: 0, to: 0.12, stress: 1.0e3, max_strain_rate: 1}\n", "periodic.x.stress: a stress servo needs both axes"},
           {"  x: {from: 0.01, to: 0.12}\n" + cell_y, "periodic.x: particle 0 has x = 0.0025, outside the cell [0.01, 0.12)"},
           {"  z: {from: 0, to: 1}\n", "periodic.z: unknown key"}}) {
    const std::string msg = error_of(test::write_file(dir, "bad.yaml", base + bad));
    CAPTURE(msg);
    CHECK(msg.find(what) != std::string::npos);
  }
  // the stress needs both axes; x alone is not enough for cell.sxx, and cell.ly needs y
  std::string one_axis = base + "  x: {from: 0, to: 0.12}\n";
  CHECK(error_of(test::write_file(dir, "bad.yaml", one_axis)).find("the cell's stress needs a cell periodic on both axes") != std::string::npos);
  one_axis.replace(one_axis.find("cell.sxx"), 8, "cell.ly");
  CHECK(error_of(test::write_file(dir, "bad.yaml", one_axis)).find("not periodic along y") != std::string::npos);
  // too small a cell for the search: refused when the world is built, naming the axis
  const std::string small = R"(dt: 2.0e-5
steps: 10
materials:
  sand: {density: 2500, k_n: 1.0e6}
particles:
  - disk: {material: sand, x: 0.01, y: 0.01, radius: 0.005}
periodic:
  x: {from: 0, to: 0.025}
)";
  const std::string msg = run_error_of(test::write_file(dir, "small.yaml", small));
  CAPTURE(msg);
  CHECK(msg.find("periodic.x") != std::string::npos);
  CHECK(msg.find("less than 3 search cells") != std::string::npos);
  // a good one: summary.json lists each axis with its control and strain
  const fs::path good = test::write_file(dir, "good.yaml", base + "  x: {from: 0, to: 0.12, strain_rate: -0.5}\n" + cell_y);
  const std::string json = compact_summary_of(load_scene_file(good.string()), dir / "out");
  CHECK(json.find(R"("periodic":{"x":{"from":)") != std::string::npos);
  CHECK(json.find(R"("control":"strain_rate"})") != std::string::npos);
  CHECK(json.find(R"("y":{"from":0,"to":0.10392304845413264,"strain":0,"control":"fixed"})") != std::string::npos);
  fs::remove_all(dir);
}

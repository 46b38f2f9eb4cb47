// Matrix files: expressions, key paths, expansion into jobs, ids, prerequisites and the errors a
// bad matrix gives before any job runs.
#include <doctest/doctest.h>

#include <set>
#include <string>

#include "runner/matrix/expression.hpp"
#include "runner/matrix/matrix_file.hpp"
#include "runner/matrix/matrix_plan.hpp"
#include "runner/matrix/yaml_path.hpp"
#include "runner/yaml_reader.hpp"
#include "tests/temp_files.hpp"

using namespace dssi::runner;
using namespace dssi::runner::matrix;
using dssi::test::fresh_dir;
using dssi::test::write_file;

namespace {

double eval(const std::string& e) {
  return std::get<double>(evaluate(e, [](const std::string& n) -> std::optional<Value> {
    if (n == "count") return 1500.0;
    if (n == "fn.natural_frequency_fft") return 9.6;
    return std::nullopt;
  }));
}

const char* kScene = R"(name: tiny
gravity: [0, -9.81]
dt: 1.0e-4
duration: 0.01
materials:
  soil: {density: 1000, k_n: 1.0e4, c_n: 2.0}
particles:
  - disk: {material: soil, group: base, x: 0, y: 0, radius: 0.05, fixed: true}
  - disk: {material: soil, group: top, x: 0, y: 0.0995, radius: 0.05, mass: 1.0}
record: {every: 1.0e-3, quantities: [group.top.uy]}
)";

// Loads a matrix written into a scratch dir next to the scene above; returns the error text or "".
std::string matrix_error(const std::string& text, const std::string& name) {
  const auto d = fresh_dir(name);
  write_file(d, "scene.yaml", kScene);
  try {
    const auto spec = load_matrix_file(write_file(d, "m.yaml", text).string());
    auto plan = make_plan(spec);
    check_job_scenes(plan);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST_CASE("matrix expressions: precedence - functions - names and their errors") {
  CHECK(eval("1 + 2 * 3") == 7);
  CHECK(eval("(1 + 2) * 3") == 9);
  CHECK(eval("2 ^ 3 ^ 2") == 512);  // right-associative
  CHECK(eval("-2 ^ 2") == -4);
  CHECK(eval("2 ^ -1") == 0.5);
  CHECK(eval("5e-5 * sqrt(1500 / count)") == doctest::Approx(5e-5));
  CHECK(eval("0.2 * fn.natural_frequency_fft") == doctest::Approx(1.92));
  CHECK(eval("min(3, max(1, 2)) + pow(2, 10)") == 1026);
  CHECK_THROWS_AS(eval("1 +"), ExpressionError);
  CHECK_THROWS_AS(eval("2 * unknown"), ExpressionError);
  CHECK_THROWS_AS(eval("nosuch(2)"), ExpressionError);
  const auto text = evaluate("bed.state", [](const std::string&) -> std::optional<Value> { return std::string("a.csv"); });
  CHECK(std::get<std::string>(text) == "a.csv");
  CHECK_THROWS_AS(evaluate("2 * bed.state", [](const std::string&) -> std::optional<Value> { return std::string("a.csv"); }),
                  ExpressionError);
  CHECK(names_in("ratio * fn.f + scene.loads[0].fy.sine.frequency") ==
        std::vector<std::string>{"ratio", "fn.f", "scene.loads[0].fy.sine.frequency"});
}

TEST_CASE("key paths address maps and lists - and refuse what the document lacks") {
  CHECK(to_string(parse_path("particles[3].random.count")) == "particles[3].random.count");
  CHECK(parse_path("particles.3.random.count") == parse_path("particles[3].random.count"));
  CHECK_THROWS_AS(parse_path("a..b"), std::invalid_argument);
  CHECK_THROWS_AS(parse_path("a[x]"), std::invalid_argument);
  YAML::Node doc = YAML::Load("{materials: {soil: {k_n: 1}}, loads: [{fy: 2}]}");
  CHECK(assign(doc, parse_path("materials.soil.k_n"), YAML::Node(5)).empty());
  CHECK(doc["materials"]["soil"]["k_n"].as<int>() == 5);
  CHECK(assign(doc, parse_path("materials.soil.c_n"), YAML::Node(3)).empty());  // a new key of a map
  CHECK(assign(doc, parse_path("loads[0].fy"), YAML::Node(7)).empty());
  CHECK(doc["loads"][0]["fy"].as<int>() == 7);
  CHECK(assign(doc, parse_path("materials.sand.k_n"), YAML::Node(1)).find("does not exist") != std::string::npos);
  CHECK(assign(doc, parse_path("loads[4]"), YAML::Node(1)).find("no index 4") != std::string::npos);
  CHECK(assign(doc, parse_path("loads[4].fy"), YAML::Node(1)).find("'loads[4]' does not exist") != std::string::npos);
  CHECK(shortest(0.1) == "0.1");
  CHECK(std::stod(shortest(1.0 / 3.0)) == 1.0 / 3.0);
}

TEST_CASE("expansion: cartesian product over blocks - zip groups - ranges - stable distinct ids") {
  const auto d = fresh_dir("matrix_expand");
  write_file(d, "scene.yaml", kScene);
  const auto m = write_file(d, "m.yaml", R"(name: product
scene: scene.yaml
axes:
  k: {path: materials.soil.k_n, range: {from: 1.0e3, to: 1.0e5, count: 3, scale: log}}
  c: {path: materials.soil.c_n, values: [1, 2]}
  mass: {path: "particles[1].disk.mass", values: [1, 2]}
  dur: {path: duration, range: {from: 0.01, to: 0.03, step: 0.01}}
zip:
  - [c, mass]
)");
  const auto spec = load_matrix_file(m.string());
  const auto plan = make_plan(spec);
  // 3 (k) x 2 (c with mass) x 3 (dur)
  REQUIRE(plan.jobs.size() == 18);
  std::set<std::string> ids;
  for (const auto& j : plan.jobs) ids.insert(j.id);
  CHECK(ids.size() == 18);
  // the last block varies fastest; zipped axes move together
  CHECK(plan.jobs[0].params == std::vector<std::pair<std::string, std::string>>{{"k", "1000"}, {"c", "1"}, {"mass", "1"}, {"dur", "0.01"}});
  CHECK(plan.jobs[1].params[3].second == "0.02");
  CHECK(plan.jobs[3].params[1].second == "2");
  CHECK(plan.jobs[3].params[2].second == "2");
  CHECK(plan.jobs[6].params[0].second == "10000");  // the log range's middle point
  CHECK(plan.jobs[17].params[0].second == "100000");
  CHECK(plan.jobs[5].scene["materials"]["soil"]["c_n"].as<double>() == 2);
  CHECK(plan.jobs[5].scene["particles"][1]["disk"]["mass"].as<double>() == 2);
  // ids come from what the job runs: the same file planned again gives the same ids
  const auto again = make_plan(load_matrix_file(m.string()));
  for (std::size_t i = 0; i < plan.jobs.size(); ++i) CHECK(again.jobs[i].id == plan.jobs[i].id);
}

TEST_CASE("prerequisites: one job per distinct resolved scene - run before the jobs that need them") {
  const auto d = fresh_dir("matrix_needs");
  write_file(d, "scene.yaml", kScene);
  const auto m = write_file(d, "m.yaml", R"(name: needs
scene: scene.yaml
needs:
  soft: {scene: scene.yaml, set: {duration: 0.02}}
  probe:
    scene: scene.yaml
    derive: {duration: "0.01 + 0 * soft.steps", materials.soil.k_n: "1e4 * stiff"}
axes:
  stiff: {values: [1, 2]}
  mass: {path: "particles[1].disk.mass", values: [1, 2, 3]}
derive:
  materials.soil.c_n: "probe.natural_frequency_fft"
)");
  const auto plan = make_plan(load_matrix_file(m.string()));
  // soft: 1 distinct scene; probe: 1 per stiff value; jobs: 6
  REQUIRE(plan.jobs.size() == 1 + 2 + 6);
  CHECK(plan.jobs[0].need == "soft");
  CHECK(plan.jobs[1].need == "probe");
  CHECK(plan.jobs[1].depends == std::vector<std::string>{plan.jobs[0].id});
  CHECK(plan.jobs[2].need == "probe");
  for (std::size_t i = 3; i < plan.jobs.size(); ++i) {
    CHECK(plan.jobs[i].need.empty());
    CHECK(plan.jobs[i].waiting.size() == 1);  // c_n waits for the probe's result
    REQUIRE(plan.jobs[i].depends.size() == 2);
    // each job depends on the probe of its own stiffness
    const std::string stiff = plan.jobs[i].params[0].second;
    CHECK(plan.jobs[i].depends[1] == plan.jobs[stiff == "1" ? 1 : 2].id);
  }
}

TEST_CASE("bad matrices are refused before any job runs - naming file - line and key") {
  const std::string unknown = matrix_error("scene: scene.yaml\naxes:\n  k: {path: materials.sand.k_n, values: [1]}\n", "mx_unknown");
  CHECK(unknown.find("m.yaml:3:") != std::string::npos);
  CHECK(unknown.find("axes.k.path") != std::string::npos);
  CHECK(unknown.find("'materials.sand' does not exist") != std::string::npos);

  const std::string type = matrix_error("scene: scene.yaml\naxes:\n  k: {path: materials.soil.k_n, values: [stiff]}\n", "mx_type");
  CHECK(type.find("type mismatch") != std::string::npos);
  CHECK(type.find("m.yaml:3:") != std::string::npos);

  const std::string empty = matrix_error("scene: scene.yaml\naxes:\n  k: {path: materials.soil.k_n, values: []}\n", "mx_empty");
  CHECK(empty.find("empty axis") != std::string::npos);
  CHECK(empty.find("axes.k") != std::string::npos);

  const std::string cycle = matrix_error(R"(scene: scene.yaml
needs:
  a: {scene: scene.yaml, derive: {duration: "b.steps"}}
  b: {scene: scene.yaml, derive: {duration: "a.steps"}}
)", "mx_cycle");
  CHECK(cycle.find("cycle") != std::string::npos);
  CHECK(cycle.find("needs.") != std::string::npos);

  const std::string zip = matrix_error(R"(scene: scene.yaml
axes:
  a: {path: duration, values: [0.01, 0.02]}
  b: {path: dt, values: [1.0e-4]}
zip: [[a, b]]
)", "mx_zip");
  CHECK(zip.find("m.yaml:5:") != std::string::npos);
  CHECK(zip.find("equal lengths") != std::string::npos);

  const std::string name = matrix_error("scene: scene.yaml\nderive:\n  duration: \"2 * nosuch\"\n", "mx_name");
  CHECK(name.find("m.yaml:3:") != std::string::npos);
  CHECK(name.find("unknown name 'nosuch'") != std::string::npos);

  // a value the scene reader refuses, found by reading every resolved scene
  const std::string bad = matrix_error("scene: scene.yaml\naxes:\n  k: {path: materials.soil.k_n, values: [1.0e4, -5]}\n", "mx_scene");
  CHECK(bad.find("1 of the matrix's job scenes are invalid") != std::string::npos);
  CHECK(bad.find("k = -5") != std::string::npos);
  CHECK(bad.find("materials.soil.k_n: must be positive") != std::string::npos);
  // located where the value is written: the axis's line of the matrix file, not a line of the
  // scene text the plan emitted
  CHECK(bad.find("m.yaml:3:3 (the matrix sets materials.soil.k_n): materials.soil.k_n: must be positive") != std::string::npos);

  const std::string same = matrix_error("scene: scene.yaml\naxes:\n  x: {values: [1, 2]}\n", "mx_same");
  CHECK(same.find("resolve to the same scene") != std::string::npos);
}

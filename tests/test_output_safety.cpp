// Nothing lost, nothing mixed (issue 13): one writer per output directory, and a refused input
// that leaves an earlier result as it was. These run the dssi command itself.
#include <doctest/doctest.h>
#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <map>
#include <string>
#include <thread>

#include "runner/output_lock.hpp"
#include "runner/run_scene.hpp"
#include "runner/scene_file.hpp"
#include "tests/matrix_helpers.hpp"

namespace fs = std::filesystem;
using dssi::runner::OutputLock;
using namespace dssi::test;

namespace {

// Two disks, one dropped on the other: a run of a few milliseconds.
const std::string kScene = R"(dt: 2.0e-5
steps: 200
gravity: [0, -9.81]
materials:
  sand: {density: 2500, k_n: 1.0e6, c_n: 50}
particles:
  - disk: {material: sand, x: 0, y: 0, radius: 0.01, fixed: true}
  - disk: {material: sand, x: 0, y: 0.02, radius: 0.01, vy: -0.1}
record: {every: 1.0e-3, quantities: [kinetic_energy]}
)";

std::string scene_with(const std::string& from, const std::string& to) {
  std::string s = kScene;
  s.replace(s.find(from), from.size(), to);
  return s;
}

// Every regular file under dir (the lock file aside) and its bytes.
std::map<std::string, std::string> contents(const fs::path& dir) {
  std::map<std::string, std::string> out;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    if (e.is_regular_file() && e.path().filename() != ".dssi.lock") out[fs::relative(e.path(), dir).string()] = read_file(e.path());
  return out;
}

// Starts `dssi ARGS` in the background, its output in `log`.
pid_t spawn_dssi(const std::vector<std::string>& args, const fs::path& log) {
  const pid_t pid = fork();
  if (pid == 0) {
    const int fd = ::open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    dup2(fd, STDOUT_FILENO);
    dup2(fd, STDERR_FILENO);
    std::vector<char*> argv;
    std::string exe = dssi_exe();
    argv.push_back(exe.data());
    std::vector<std::string> copy = args;
    for (auto& a : copy) argv.push_back(a.data());
    argv.push_back(nullptr);
    execv(exe.c_str(), argv.data());
    _exit(127);
  }
  return pid;
}

// Waits until `file` contains `text`, for at most 20 s.
bool wait_for_text(const fs::path& file, const std::string& text) {
  for (int i = 0; i < 2000; ++i) {
    if (fs::exists(file) && read_file(file).find(text) != std::string::npos) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return false;
}

int wait_exit(pid_t pid) {
  int status = 0;
  waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

}  // namespace

TEST_CASE("a run into a directory another process holds is refused - naming the holder - and touches nothing") {
  const auto d = fresh_dir("lock_run");
  write_file(d, "s.yaml", kScene);
  REQUIRE(run_dssi("run " + (d / "s.yaml").string() + " -o " + (d / "out").string(), d / "first.log") == 0);
  const auto before = contents(d / "out");
  REQUIRE(before.count("summary.json"));
  {
    const OutputLock held(d / "out", OutputLock::Mode::exclusive, "the test");
    CHECK(run_dssi("run " + (d / "s.yaml").string() + " -o " + (d / "out").string(), d / "second.log") == 2);
    const std::string msg = read_file(d / "second.log");
    CHECK(msg.find("dssi: " + (d / "out").string() + " is in use by pid " + std::to_string(getpid())) != std::string::npos);
    CHECK(msg.find("(the test)") != std::string::npos);
    CHECK(contents(d / "out") == before);
  }
  // released with the holder: the same command now runs
  CHECK(run_dssi("run " + (d / "s.yaml").string() + " -o " + (d / "out").string(), d / "third.log") == 0);
  fs::remove_all(d);
}

TEST_CASE("two dssi run at once into one directory: the second is refused - the lock dies with the first") {
  const auto d = fresh_dir("lock_two");
  write_file(d, "long.yaml", scene_with("steps: 200", "steps: 2000000000"));
  write_file(d, "s.yaml", kScene);
  const pid_t first = spawn_dssi({"run", (d / "long.yaml").string(), "-o", (d / "out").string()}, d / "first.log");
  // the run log grows while the run runs, a line at a time
  REQUIRE(wait_for_text(d / "out" / "run.log", "2 particles"));
  CHECK(run_dssi("run " + (d / "s.yaml").string() + " -o " + (d / "out").string(), d / "second.log") == 2);
  CHECK(read_file(d / "second.log").find("is in use by pid " + std::to_string(first)) != std::string::npos);
  CHECK_FALSE(fs::exists(d / "out" / "summary.json"));
  kill(first, SIGKILL);
  CHECK(wait_exit(first) == 128 + SIGKILL);
  // nothing to clean up after kill -9: the kernel released the lock, and the stale partial
  // series is removed by the next run
  REQUIRE(run_dssi("run " + (d / "s.yaml").string() + " -o " + (d / "out").string(), d / "third.log") == 0);
  for (const auto& e : fs::directory_iterator(d / "out")) CHECK(e.path().extension() != ".partial");
  fs::remove_all(d);
}

TEST_CASE("a scene refused while the world is built leaves an earlier run's results byte for byte") {
  const auto d = fresh_dir("refused_keeps");
  write_file(d, "s.yaml", scene_with("steps: 200", "steps: 200\nsave_state: true"));
  REQUIRE(run_dssi("run " + (d / "s.yaml").string() + " -o " + (d / "out").string(), d / "first.log") == 0);
  const auto before = contents(d / "out");
  REQUIRE(before.count("state.csv"));
  REQUIRE(before.count("run.log"));
  // dt far above the critical step: refused by the engine, not by the scene reader
  write_file(d, "bad.yaml", scene_with("dt: 2.0e-5", "dt: 2.0e-2"));
  CHECK(run_dssi("run " + (d / "bad.yaml").string() + " -o " + (d / "out").string(), d / "bad.log") == 2);
  CHECK(read_file(d / "bad.log").find("critical") != std::string::npos);
  CHECK(contents(d / "out") == before);
  fs::remove_all(d);
}

TEST_CASE("matrices: a held directory refuses a second run untouched - shards share it - a shard runs once") {
  const auto d = fresh_dir("lock_matrix");
  write_file(d, "s.yaml", kScene);
  write_file(d, "m.yaml", "name: m\nscene: s.yaml\naxes:\n  k: {path: materials.sand.k_n, values: [1.0e6, 2.0e6]}\n");
  const std::string m = (d / "m.yaml").string(), out = (d / "out").string();
  {
    const OutputLock whole(d / "out", OutputLock::Mode::exclusive, "the test");
    CHECK(run_dssi("matrix run " + m + " -o " + out, d / "a.log") == 2);
    CHECK(read_file(d / "a.log").find("is in use by pid " + std::to_string(getpid())) != std::string::npos);
    CHECK_FALSE(fs::exists(d / "out" / "jobs"));
    CHECK_FALSE(fs::exists(d / "out" / "matrix.log"));
  }
  {
    // this process as shard 0 of 2: shard 1 runs beside it, a second shard 0 and a whole run do not
    const OutputLock dir(d / "out", OutputLock::Mode::shared, "shard 0");
    const OutputLock share(d / "out", OutputLock::Mode::exclusive, "shard 0", ".dssi-all-shard-0-of-2.lock");
    CHECK(run_dssi("matrix run " + m + " -o " + out + " --shard 1/2", d / "b.log") == 0);
    CHECK(finished_jobs(d / "out") == 1);
    CHECK(run_dssi("matrix run " + m + " -o " + out + " --shard 0/2", d / "c.log") == 2);
    CHECK(run_dssi("matrix run " + m + " -o " + out, d / "d.log") == 2);
    CHECK(finished_jobs(d / "out") == 1);
  }
  CHECK(run_dssi("matrix run " + m + " -o " + out, d / "e.log") == 0);
  CHECK(finished_jobs(d / "out") == 2);
  fs::remove_all(d);
}

TEST_CASE("SIGTERM and SIGINT stop a run at the end of a step - status interrupted - the series so far in whole rows") {
  for (const int sig : {SIGTERM, SIGINT}) {
    const auto d = fresh_dir("interrupt");
    write_file(d, "long.yaml", scene_with("steps: 200", "steps: 2000000000\nvtk: {every: 0.01}"));
    const pid_t run = spawn_dssi({"run", (d / "long.yaml").string(), "-o", (d / "out").string()}, d / "run.out");
    REQUIRE(wait_for_text(d / "out" / "run.log", "2 particles"));
    REQUIRE(wait_for_text(d / "out" / "series.csv.partial", "\n0.002,"));  // a few rows in
    kill(run, sig);
    CHECK(wait_exit(run) == 128 + sig);
    const std::string summary = read_file(d / "out" / "summary.json");
    CHECK(summary.find("\"status\": \"interrupted\"") != std::string::npos);
    CHECK(summary.find(sig == SIGTERM ? "\"signal\": \"SIGTERM\"" : "\"signal\": \"SIGINT\"") != std::string::npos);
    // rows of time and kinetic energy, each whole, one every 1e-3 s from 0
    const auto rows = read_csv(d / "out" / "series.csv.partial");
    REQUIRE(rows.size() >= 3);
    const std::string text = read_file(d / "out" / "series.csv.partial");
    CHECK(text.back() == '\n');
    for (std::size_t k = 0; k < rows.size(); ++k) {
      CHECK(rows[k].size() == 3);
      CHECK(std::stod(rows[k].at("time")) == doctest::Approx(1e-3 * static_cast<double>(k)).epsilon(1e-9));
    }
    // nothing else half-written, nothing under a final name that holds part of the run
    CHECK_FALSE(fs::exists(d / "out" / "series.csv"));
    CHECK_FALSE(fs::exists(d / "out" / "particles.pvd"));
    for (const auto& e : fs::recursive_directory_iterator(d / "out"))
      if (e.path().extension() == ".partial") CHECK(e.path().filename() == "series.csv.partial");
    fs::remove_all(d);
  }
}

namespace {

// Two disks, one resting on the other, with the history of their contact: a whole version 2 file.
const std::string kState = R"(# dssi state 2
# time 0 thickness 1
# counts particles 2 contacts 1 bonds 0 walls 0 cell 0
# materials sand
particles
material,group,fixed,x,y,theta,vx,vy,omega,radius,mass,inertia
sand,bed,1,0,0,0,0,0,0,0.01,0.7853981633974483,3.926990816987242e-05
sand,bed,0,0,0.019999,0,0,0,0,0.01,0.7853981633974483,3.926990816987242e-05
contacts
i,j,tangential,rolling
0,1,1e-07,0
bonds
i,j,rest_gap,tangential,rolling
walls
wall,i,tangential,rolling
cell
axis,centre,length,strain_rate,servo_response
end
)";

const std::string kStateScene = R"(dt: 2.0e-5
steps: 100
gravity: [0, -9.81]
materials:
  sand: {density: 2500, k_n: 1.0e6, k_t: 5.0e5, mu_t: 0.5, c_n: 50}
particles:
  - state: {file: state.csv}
record: {every: 1.0e-3, quantities: [kinetic_energy]}
)";

std::string replaced(std::string s, const std::string& from, const std::string& to) {
  const auto at = s.find(from);
  REQUIRE(at != std::string::npos);
  return s.replace(at, from.size(), to);
}

}  // namespace

TEST_CASE("state files prove they are whole - a cut or missing section or non-finite value or bad index is refused at file:line") {
  const auto d = fresh_dir("state_checks");
  write_file(d, "s.yaml", kStateScene);
  write_file(d, "state.csv", kState);
  const std::string cmd = "run " + (d / "s.yaml").string() + " -o " + (d / "out").string();
  REQUIRE(run_dssi(cmd, d / "good.log") == 0);
  const auto before = contents(d / "out");
  const std::string state = (d / "state.csv").string();
  struct Case {
    const char* what;
    std::string text, message;
  };
  const Case cases[] = {
      {"cut after its first particle", kState.substr(0, kState.find("sand,bed,0")), state + ":7: the 'contacts' section is missing"},
      {"cut before its closing line", replaced(kState, "end\n", ""), "no closing 'end' line: the file was cut short"},
      {"a contact row lost", replaced(kState, "0,1,1e-07,0\n", ""), "the 'contacts' section has 0 rows, the header says 1"},
      {"no contacts section", replaced(kState, "contacts\ni,j,tangential,rolling\n0,1,1e-07,0\n", ""), "the 'contacts' section is missing"},
      {"a NaN", replaced(kState, "0,1,1e-07,0", "0,1,nan,0"), state + ":11: expected a finite number, got 'nan'"},
      {"an index out of range", replaced(kState, "0,1,1e-07,0", "0,7,1e-07,0"),
       state + ":11: particle index 7 is out of range (the state has 2 particles)"},
      {"empty", "", state + ": the state file is empty"},
  };
  for (const auto& c : cases) {
    write_file(d, "state.csv", c.text);
    CHECK(run_dssi(cmd, d / "bad.log") == 2);
    const std::string msg = read_file(d / "bad.log");
    INFO(c.what, ": ", msg);
    CHECK(msg.find(c.message) != std::string::npos);
    CHECK(msg.find("particles[0].state.file") != std::string::npos);  // the scene's key, located
    CHECK(contents(d / "out") == before);
  }
  // version 1 (before 2026-12-16: no counts, no closing line) is read, with a warning
  std::string v1 = replaced(replaced(replaced(kState, "# dssi state 2", "# dssi state 1"),
                                     "# counts particles 2 contacts 1 bonds 0 walls 0 cell 0\n# materials sand\n", ""), "end\n", "");
  write_file(d, "state.csv", v1);
  CHECK(run_dssi(cmd, d / "v1.log") == 0);
  CHECK(read_file(d / "out" / "summary.json").find("a version 1 state file") != std::string::npos);
  fs::remove_all(d);
}

namespace {

// Runs SCENE straight into DIR/straight, then with checkpoints into DIR/cut, stops that one with
// SIGTERM once a checkpoint is written, resumes it, and returns the two directories.
std::pair<fs::path, fs::path> straight_and_resumed(const fs::path& d, const std::string& scene, const std::string& every,
                                                   const std::string& checkpoint_holds = "\nend\n") {
  write_file(d, "s.yaml", scene);
  const std::string s = (d / "s.yaml").string();
  REQUIRE(run_dssi("run " + s + " -o " + (d / "straight").string(), d / "straight.log") == 0);
  const pid_t cut = spawn_dssi({"run", s, "-o", (d / "cut").string(), "--checkpoint-every", every}, d / "cut.log");
  REQUIRE(wait_for_text(d / "cut" / "checkpoint.csv", checkpoint_holds));
  kill(cut, SIGTERM);
  const int rc = wait_exit(cut);
  // it may have run to its end before the signal came: then there is nothing to resume
  REQUIRE(rc == 128 + SIGTERM);
  CHECK(read_file(d / "cut" / "summary.json").find("\"status\": \"interrupted\"") != std::string::npos);
  CHECK(run_dssi("run --resume " + (d / "cut").string(), d / "resume.log") == 0);
  CHECK(read_file(d / "resume.log").find("resumed at step") != std::string::npos);
  CHECK_FALSE(fs::exists(d / "cut" / "checkpoint.csv"));  // a whole run leaves nothing to resume
  return {d / "straight", d / "cut"};
}

// summary.json's results section (the analyses' numbers), which a resumed run must match
std::string results_of(const fs::path& dir) {
  const std::string s = read_file(dir / "summary.json");
  const auto a = s.find("\"results\"");
  return a == std::string::npos ? "" : s.substr(a, s.find('}', s.find('}', a) + 1) - a);
}

}  // namespace

TEST_CASE("an interrupted run resumed from its checkpoint ends as the straight run - series and VTK and analysis bit for bit") {
  // the bundled footing (a bed settling, a bonded footing under a ramped load, VTK frames) with
  // a settlement analysis, whose snapshot at 0.1 s the checkpoint resumed from must carry; in the
  // engine's spatial order too, which the checkpoint carries (its reference section's place),
  // and sorted again every 100 steps (20 times in the run, before and after the checkpoint: the
  // resumed run must sort at the same steps, and the snapshot follow its particles)
  for (const std::string order : {"input", "spatial", "spatial\n  reorder_every: 100"}) {
    CAPTURE(order);
    const auto d = fresh_dir("resume_footing_" + std::to_string(order.size()));
    std::string scene = read_file(source_path("experiments/examples/footing.yaml")) +
                        "analysis:\n  settlement: {group: soil, initial_time: 0.1, center: 0.2615, half_width: 0.04, "
                        "force: 400, young_2d: 1.0e7, reference: 0.15}\n";
    const std::string search = "search:\n";
    REQUIRE(scene.find(search) != std::string::npos);
    scene.insert(scene.find(search) + search.size(), "  order: " + order + "\n");
    const auto [straight, resumed] = straight_and_resumed(d, scene, "0.05", "\nsnapshot_particles_by_id\nkey,id,x,y\n0.1,0,");
    CHECK(read_file(straight / "series.csv") == read_file(resumed / "series.csv"));
    CHECK(read_file(straight / "particles.pvd") == read_file(resumed / "particles.pvd"));
    CHECK(read_file(straight / "vtk" / "particles_000004.vtp") == read_file(resumed / "vtk" / "particles_000004.vtp"));
    CHECK(results_of(straight).size() > 20);
    CHECK(results_of(straight) == results_of(resumed));
    CHECK(read_file(straight / "profile.csv") == read_file(resumed / "profile.csv"));
    if (order.find("reorder_every") != std::string::npos) {
      const std::string summary = read_file(straight / "summary.json");
      const auto at = summary.find("\"reorders\": ");
      REQUIRE(at != std::string::npos);
      CHECK(std::stoi(summary.substr(at + 12)) > 1);
    }
    fs::remove_all(d);
  }
}

TEST_CASE("a resumed run carries a periodic cell's servo and wraps - and flat servo walls - bit for bit") {
  const std::string materials = R"(materials:
  sand: {density: 2500, k_n: 1.0e6, c_n: 30, k_t: 2.5e5, c_t: 10, mu_t: 0.4, mu_r: 0.1, rolling: epsd}
  wall: {density: 2500, k_n: 1.0e6, c_n: 30, k_t: 2.5e5, c_t: 10, mu_t: 0.4}
)";
  SUBCASE("periodic cell") {
    const auto d = fresh_dir("resume_cell");
    const std::string scene = "dt: 2.0e-5\nsteps: 60000\nsearch: {skin: 0.0005}\n" + materials +
                              "particles:\n  - random: {material: sand, lower: [0, 0], upper: [0.1, 0.08], count: 70, "
                              "diameter: [0.006, 0.009], seed: 5, vx: 0.3, vy: -0.2}\n"
                              "periodic:\n  x: {from: 0, to: 0.1, stress: 2.0e4, max_strain_rate: 2}\n"
                              "  y: {from: 0, to: 0.08, stress: 1.0e4, max_strain_rate: 2}\n"
                              "record: {every: 1.0e-3, quantities: [cell.lx, cell.ey, cell.sxx, group.sand.ux, particle.3.x]}\n";
    const auto [straight, resumed] = straight_and_resumed(d, scene, "0.1");
    CHECK(read_file(straight / "series.csv") == read_file(resumed / "series.csv"));
    fs::remove_all(d);
  }
  SUBCASE("servo walls") {
    const auto d = fresh_dir("resume_walls");
    const std::string scene = "gravity: [0, -9.81]\ndt: 2.0e-5\nsteps: 60000\nsearch: {skin: 0.0005}\n" + materials +
                              "particles:\n  - random: {material: sand, lower: [0.002, 0.002], upper: [0.198, 0.15], count: 150, "
                              "diameter: [0.006, 0.009], seed: 4}\n" + R"(walls:
  - {name: floor, material: wall, plane: {point: [0, 0], normal: [0, 1]}}
  - {name: left, material: wall, segment: {from: [0, 0], to: [0, 0.3]}}
  - {name: right, material: wall, segment: {from: [0.2, 0], to: [0.2, 0.3]}, servo: {force: 20, direction: [-1, 0], max_speed: 0.05}}
  - {name: lid, material: wall, segment: {from: [-0.01, 0.16], to: [0.21, 0.16]}, servo: {force: 30, direction: [0, -1], max_speed: 0.05}}
record: {every: 1.0e-3, quantities: [kinetic_energy, wall.lid.uy, wall.lid.fy, wall.right.ux]}
)";
    const auto [straight, resumed] = straight_and_resumed(d, scene, "0.1");
    CHECK(read_file(straight / "series.csv") == read_file(resumed / "series.csv"));
    fs::remove_all(d);
  }
}

TEST_CASE("a matrix stopped by SIGTERM resumes its jobs from their checkpoints - the table of a run never stopped") {
  const auto d = fresh_dir("resume_matrix");
  // two settling beds in a box with a servo lid, 1.2 s each
  write_file(d, "s.yaml", R"(gravity: [0, -9.81]
dt: 2.0e-5
steps: 60000
search: {skin: 0.0005}
materials:
  sand: {density: 2500, k_n: 1.0e6, c_n: 30, k_t: 2.5e5, c_t: 10, mu_t: 0.4, mu_r: 0.1, rolling: epsd}
  wall: {density: 2500, k_n: 1.0e6, c_n: 30, k_t: 2.5e5, c_t: 10, mu_t: 0.4}
particles:
  - random: {material: sand, lower: [0.002, 0.002], upper: [0.198, 0.15], count: 150, diameter: [0.006, 0.009], seed: 4}
walls:
  - {name: floor, material: wall, plane: {point: [0, 0], normal: [0, 1]}}
  - {name: left, material: wall, segment: {from: [0, 0], to: [0, 0.3]}}
  - {name: right, material: wall, segment: {from: [0.2, 0], to: [0.2, 0.3]}}
  - {name: lid, material: wall, segment: {from: [-0.01, 0.16], to: [0.21, 0.16]}, servo: {force: 30, direction: [0, -1], max_speed: 0.05}}
record: {every: 1.0e-3, quantities: [kinetic_energy, wall.lid.uy]}
analysis:
  mean: {quantity: wall.lid.uy, from: 0.8, to: 1.2}
)");
  write_file(d, "m.yaml", "name: m\nscene: s.yaml\naxes:\n  f: {path: \"walls[3].servo.force\", values: [30, 60]}\n");
  const std::string m = (d / "m.yaml").string();
  REQUIRE(run_dssi("matrix run " + m + " -o " + (d / "straight").string(), d / "straight.log") == 0);
  const pid_t runner = spawn_dssi({"matrix", "run", m, "-o", (d / "cut").string(), "--checkpoint-every", "0.2"}, d / "cut.log");
  // both jobs run at once (2 cores, or 1 each): stop them once one has a checkpoint
  bool checkpointed = false;
  for (int i = 0; i < 2000 && !checkpointed; ++i) {
    if (fs::exists(d / "cut" / "jobs"))
      for (const auto& e : fs::directory_iterator(d / "cut" / "jobs"))
        checkpointed |= fs::exists(e.path() / "checkpoint.csv") && read_file(e.path() / "checkpoint.csv").find("\nend\n") != std::string::npos;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  REQUIRE(checkpointed);
  kill(runner, SIGTERM);
  CHECK(wait_exit(runner) == 130);  // the runner's "interrupted"
  REQUIRE(run_dssi("matrix run " + m + " -o " + (d / "cut").string() + " --checkpoint-every 0.2", d / "again.log") == 0);
  CHECK(read_file(d / "cut" / "matrix.log").find("resumed from its checkpoint") != std::string::npos);
  // the resumed process builds its contact list anew, so its count of builds is its own
  auto table = [](const fs::path& f) {
    auto rows = physics_columns(read_csv(f));
    for (auto& r : rows) r.erase("contact_list_builds");
    return rows;
  };
  CHECK(table(d / "cut" / "results.csv") == table(d / "straight" / "results.csv"));
  fs::remove_all(d);
}

TEST_CASE("every message true - duplicate keys - initial overlap - particles outside the domain - usage errors - threads") {
  const auto d = fresh_dir("messages");
  write_file(d, "good.yaml", kScene);
  const std::string out = (d / "out").string();
  REQUIRE(run_dssi("run " + (d / "good.yaml").string() + " -o " + out, d / "good.log") == 0);
  const auto before = contents(d / "out");
  struct Case {
    const char* what;
    std::string scene, message;
  };
  const std::string two_disks = R"(dt: 2.0e-5
steps: 10
materials:
  sand: {density: 2500, k_n: 1.0e6}
particles:
  - disk: {material: sand, x: 0, y: 0, radius: 0.01}
  - lattice: {material: sand, kind: rectangular, origin: [0.005, 0], columns: 2, rows: 1, radius: 0.01, spacing: 0.02}
)";
  const Case cases[] = {
      {"dt twice", scene_with("steps: 200", "steps: 200\ndt: 1.0e-5"), "s.yaml:3:1: dt: duplicate key: it is already given at line 1"},
      {"a key twice in a flow map", scene_with("k_n: 1.0e6,", "k_n: 1.0e6, k_n: 2.0e6,"), "materials.sand.k_n: duplicate key"},
      {"disks on top of each other", two_disks,
       "s.yaml:7:70: particles[1].lattice: particle 1 overlaps particle 0 (made by " + (d / "s.yaml").string() +
           ":6:12: particles[0].disk) by 0.015 m at the start, 1.50 of the depth"},
      {"a lattice of 1e6 x 1e6 disks", replaced(two_disks, "columns: 2, rows: 1,", "columns: 1000000, rows: 1000000,"),
       "particles[1].lattice: 1e+12 disks would need about"},
      {"a disk outside the domain", kScene + "domain: {lower: [-1, 0.021], upper: [1, 1]}\n",  // the fixed disk may be
       "domain: particle 1 (" + (d / "s.yaml").string() + ":8:12: particles[1].disk) starts at (0, 0.02), outside the domain"},
  };
  for (const auto& c : cases) {
    write_file(d, "s.yaml", c.scene);
    CHECK(run_dssi("run " + (d / "s.yaml").string() + " -o " + out, d / "bad.log") == 2);
    const std::string msg = read_file(d / "bad.log");
    INFO(c.what, ": ", msg);
    CHECK(msg.find(c.message) != std::string::npos);
    CHECK(contents(d / "out") == before);
  }
  // allowed, the overlap runs, and the blow-up it causes is blamed on it, not on dt
  write_file(d, "s.yaml", two_disks + "allow_initial_overlap: true\n");
  CHECK(run_dssi("run " + (d / "s.yaml").string() + " -o " + (d / "allowed").string(), d / "allowed.log") == 1);
  const std::string failed = read_file(d / "allowed" / "summary.json");
  CHECK(failed.find("overlapping by 1.50 of their pass-through depth at the start") != std::string::npos);
  CHECK(failed.find("not dt, at 0.028 of the critical step") != std::string::npos);
  // a job scene's error in a key the matrix leaves alone is cited at the base scene's line
  write_file(d, "radius.yaml", replaced(kScene, "x: 0, y: 0.02, radius: 0.01", "x: 0, y: 0.02, radius: -0.01"));
  write_file(d, "mr.yaml", "name: m\nscene: radius.yaml\naxes:\n  k: {path: materials.sand.k_n, values: [1.0e6, 2.0e6]}\n");
  CHECK(run_dssi("matrix plan " + (d / "mr.yaml").string(), d / "mr.log") == 2);
  CHECK(read_file(d / "mr.log").find((d / "radius.yaml").string() + ":8:51: particles[1].disk.radius: must be positive") !=
        std::string::npos);
  // usage errors: exit 2, the dssi: prefix, ranges as people write them
  CHECK(run_dssi("run --bogus", d / "u1.log") == 2);
  CHECK(read_file(d / "u1.log").rfind("dssi: ", 0) == 0);
  CHECK(run_dssi("", d / "u2.log") == 2);
  CHECK(run_dssi("run " + (d / "missing.yaml").string() + " -o " + out, d / "u3.log") == 2);
  CHECK(run_dssi("matrix run " + (d / "good.yaml").string() + " -o " + out + " --jobs 0", d / "u4.log") == 2);
  CHECK(read_file(d / "u4.log").find("--jobs: expected a whole number of 1 or more, got '0'") != std::string::npos);
  CHECK(run_dssi("--version", d / "u5.log") == 0);
  // a range of a billion values is refused with its size, not with std::bad_alloc
  write_file(d, "m.yaml", "name: m\nscene: good.yaml\naxes:\n  k: {path: materials.sand.k_n, range: {from: 1, to: 1.0e9, step: 1}}\n");
  CHECK(run_dssi("matrix plan " + (d / "m.yaml").string(), d / "m.log") == 2);
  CHECK(read_file(d / "m.log").find("m.yaml:4:67: axes.k.range.step: this range has 1e+09 values; an axis takes at most 1000000") != std::string::npos);
  CHECK(read_file(d / "m.log").find("empty axis") == std::string::npos);
  // more threads than cores: run, and say so
  CHECK(run_dssi("run " + (d / "good.yaml").string() + " -o " + (d / "threads").string() + " --threads 4096", d / "t.log") == 0);
  CHECK(read_file(d / "threads" / "run.log").find("--threads 4096 is more than the") != std::string::npos);
  fs::remove_all(d);
}

TEST_CASE("the thread tuner switching counts as it measures leaves the run's output as on 1 thread") {
  // the bundled footing (1,850 disks: the parallel loops run) for 3,000 steps
  const auto d = fresh_dir("tuner");
  const std::string scene = replaced(read_file(source_path("experiments/examples/footing.yaml")), "duration: 0.6", "duration: 0.06");
  write_file(d, "s.yaml", scene);
  dssi::runner::RunOptions fixed;
  fixed.out = d / "one";
  fixed.threads = 1;
  fixed.fixed_threads = true;
  fixed.progress_seconds = 1e9;
  dssi::runner::RunOptions tuned = fixed;
  tuned.out = d / "tuned";
  tuned.threads = 2;
  tuned.fixed_threads = false;
  tuned.tuner_window_seconds = 0;  // a new window every 3 steps: the count changes all the time
  tuned.tuner_free_cores = false;   // even where the other tests keep the cores busy
  REQUIRE(dssi::runner::run_scene(dssi::runner::load_scene_file((d / "s.yaml").string()), fixed).ok);
  const auto o = dssi::runner::run_scene(dssi::runner::load_scene_file((d / "s.yaml").string()), tuned);
  REQUIRE(o.ok);
  REQUIRE(o.thread_steps.size() == 2);  // it ran at both counts
  // A probe at least every 100 * 3 + 9 steps (a hold of 100 windows and a probe of 3, each 3
  // steps long), so 9 in 3,000 steps; each runs two windows at 1 thread and one at 2, which may
  // end after 1 step where it is clearly slower (the other tests busy on the cores).
  CHECK(o.thread_steps.at(1) >= 9 * 6);
  CHECK(o.thread_steps.at(2) >= 9 * 1);
  CHECK(read_file(d / "one" / "series.csv") == read_file(d / "tuned" / "series.csv"));
  fs::remove_all(d);
}

#include "runner/run_scene.hpp"

#include <omp.h>
#include <spdlog/sinks/basic_file_sink.h>
#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>

#include <unistd.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <fstream>
#include <chrono>
#include <cstdio>
#include <functional>
#include <limits>
#include <map>
#include <optional>
#include <sstream>

#include "engine/stability.hpp"
#include "engine/world.hpp"
#include "runner/atomic_file.hpp"
#include "runner/blow_up_watch.hpp"
#include "runner/checkpoint_file.hpp"
#include "runner/free_cores.hpp"
#include "runner/interrupt_signals.hpp"
#include "runner/json_writer.hpp"
#include "runner/output_lock.hpp"
#include "runner/series_recorder.hpp"
#include "runner/state_file.hpp"
#include "runner/study/study.hpp"
#include "runner/thread_tuner.hpp"
#include "runner/vtk_writer.hpp"
#include "runner/yaml_reader.hpp"

namespace dssi::runner {
namespace {

namespace fs = std::filesystem;

// A scene the engine refuses, pointed at its key: the longest prefix of the error's key path
// that the file holds ("materials.soil.tangential", else "materials.soil", else the file).
std::string scene_error_message(const RunSpec& spec, const SceneError& e) {
  if (e.key == "dt") return spec.dt_location + ": dt: " + e.what();  // dt or accuracy
  std::string key = e.key;
  while (!key.empty()) {
    if (auto it = spec.key_locations.find(key); it != spec.key_locations.end())
      return it->second + ": " + e.key + ": " + e.what();
    const auto cut = key.find_last_of(".[");
    key = cut == std::string::npos ? "" : key.substr(0, cut);
  }
  return spec.source + ": " + (e.key.empty() ? "" : e.key + ": ") + e.what();
}

// Deeper than this share of the pass-through depth at the start is an error (allow_initial_overlap
// lifts it): a settled bed under its own weight holds well under 1 %.
constexpr double kInitialOverlapLimit = 0.1;

// "particles[2].random", and where the file has it: the entry of the scene that made particle i
std::string source_of(const RunSpec& spec, std::size_t i) {
  std::string out = spec.source;
  for (const auto& [first, path] : spec.particle_sources)
    if (first <= i) {
      // the entry's own line is not kept, its keys' are: the first of them (by name) is in it
      const auto at = spec.key_locations.lower_bound(path + ".");
      const bool inside = at != spec.key_locations.end() && at->first.rfind(path + ".", 0) == 0;
      out = (inside ? at->second : spec.source) + ": " + path;
    }
  return out;
}

// A slot's model name as a scene spells it (the bond slot as `bonded`'s value).
std::string model_name(contact::Slot slot, std::uint8_t m) {
  if (slot == contact::kBond) return m ? "true" : "false";
  return std::string(contact::slots()[slot].models[m].name);
}

// The model choices of a material or pair, then the values of the keys its models use.
void write_models_and_keys(JsonWriter& j, const contact::ModelChoice& models, auto&& value_of) {
  using namespace contact;
  for (std::size_t s = 0; s < kSlotCount; ++s) j.field(std::string(kSlotKeys[s]), model_name(static_cast<Slot>(s), models[s]));
  const auto& keys = all_keys();
  for (std::size_t k = 0; k < keys.size(); ++k) {
    bool used = false;
    for (std::size_t s = 0; s < kSlotCount; ++s)
      for (const Key& mk : slots()[s].models[models[s]].keys) used |= mk.name == keys[k].name;
    if (used) j.field(std::string(keys[k].name), value_of(k));
  }
}

void write_inputs(JsonWriter& j, const RunSpec& spec, const World& w) {
  const Scene& s = w.scene();
  const Particles& p = w.particles();
  j.key("inputs").begin_object();
  j.field("scene_file", spec.source);
  j.field("thickness_m", s.thickness);
  j.key("gravity").begin_array().value(s.gravity.x).value(s.gravity.y).end_array();
  j.field("dt", s.dt);
  j.field("steps", spec.steps);
  j.field("record_every_steps", spec.record_every);
  j.field("skin", s.skin);
  j.field("bond_tolerance", s.bond_tolerance);
  j.field("allow_unstable_dt", s.allow_unstable_dt);
  j.key("materials").begin_object();
  for (const auto& m : s.materials) {
    j.key(m.name).begin_object();
    j.field("density", m.density);
    const std::vector<double> values = resolved_keys(m);
    write_models_and_keys(j, m.model, [&](std::size_t k) { return values[k]; });
    j.end_object();
  }
  j.end_object();
  // the resolved contact parameters of every pair of materials, as the kernel uses them
  j.key("contact_pairs").begin_array();
  const PairTable& t = w.pairs();
  for (std::size_t a = 0; a < t.n; ++a)
    for (std::size_t b = a; b < t.n; ++b) {
      const ContactParams& c = t(a, b);
      j.begin_object();
      j.key("materials").begin_array().value(s.materials[a].name).value(s.materials[b].name).end_array();
      write_models_and_keys(j, c.model, [&](std::size_t k) { return t.key(a, b, k); });
      j.key("runs").begin_object();
      for (auto slot : {contact::kNormal, contact::kTangential, contact::kRolling})
        j.field(std::string(contact::kSlotKeys[slot]), model_name(slot, c.runs[slot]));
      j.end_object();
      j.end_object();
    }
  j.end_array();
  j.key("groups").begin_array();
  for (std::size_t g = 0; g < s.groups.size(); ++g) {
    const auto members = w.groups().of(g);
    std::uint64_t fixed = 0;
    for (auto i : members) fixed += p.fixed[i];
    const auto count = static_cast<std::uint64_t>(members.size());
    j.begin_object().field("name", s.groups[g]).field("particles", count).field("fixed", fixed).end_object();
  }
  j.end_array();
  // flat walls as they stand at the end of the run, with what moves them
  j.key("walls").begin_array();
  for (const Wall& wall : w.walls().walls) {
    j.begin_object().field("name", wall.name).field("material", s.materials[wall.material].name);
    if (wall.kind == Wall::Kind::segment) {
      j.field("kind", std::string("segment"));
      j.key("from").begin_array().value(wall.ax).value(wall.ay).end_array();
      j.key("to").begin_array().value(wall.bx).value(wall.by).end_array();
    } else {
      j.field("kind", std::string("plane"));
      j.key("point").begin_array().value(wall.ax).value(wall.ay).end_array();
      j.key("normal").begin_array().value(wall.nx).value(wall.ny).end_array();
    }
    // a servo's target at the end of the run
    if (wall.servo.on) {
      const auto kind = wall.servo.kind;
      j.field(kind == WallServo::Target::force ? "servo_force" : kind == WallServo::Target::stress ? "servo_stress" : "servo_pressure",
              wall.servo.target(w.time()));
    }
    else j.key("velocity").begin_array().value(wall.vx).value(wall.vy).end_array();
    j.end_object();
  }
  j.end_array();
  // a periodic cell as the run left it, with what controls each axis (only where there is one)
  const CellState& cell = w.cell();
  if (cell.any()) {
    j.key("periodic").begin_object();
    for (int a = 0; a < 2; ++a) {
      if (!cell.periodic[a]) continue;
      const CellAxisControl& c = s.periodic.control[a];
      j.key(a == 0 ? "x" : "y").begin_object();
      j.field("from", cell.lower(a)).field("to", cell.lower(a) + cell.length[a]).field("strain", cell.strain(a));
      const char* control = c.kind == CellAxisControl::Kind::fixed ? "fixed" : c.kind == CellAxisControl::Kind::strain_rate ? "strain_rate" : "stress";
      j.field("control", std::string(control));
      if (c.kind == CellAxisControl::Kind::stress) j.field("max_strain_rate", c.max_strain_rate).field("gain_factor", c.alpha);
      j.end_object();
    }
    j.end_object();
  }
  j.field("loads", static_cast<std::uint64_t>(s.loads.size()));
  j.field("motions", static_cast<std::uint64_t>(s.motions.size()));
  j.end_object();
}

// The process's resident memory now (Linux /proc/self/statm), 0 where unknown: at the end of a
// run it is the steady footprint, without the transient peaks of parsing and list rebuilds.
double resident_memory_bytes() {
  std::FILE* f = std::fopen("/proc/self/statm", "r");
  if (!f) return 0;
  unsigned long pages_total = 0, pages_resident = 0;
  const int got = std::fscanf(f, "%lu %lu", &pages_total, &pages_resident);
  std::fclose(f);
  return got == 2 ? static_cast<double>(pages_resident) * static_cast<double>(sysconf(_SC_PAGESIZE)) : 0.0;
}

// Particle-steps per second of stepping time (PhaseTimes::stepping), the one rate dssi reports.
double stepping_rate(const World& w, std::uint64_t steps_run) {
  const double t = w.phase_times().stepping();
  return t > 0 ? static_cast<double>(w.particles().size()) * static_cast<double>(steps_run) / t : 0.0;
}

std::string summary_json(const RunSpec& spec, const World* w, const RunOutcome& out, int threads,
                         bool generic, const std::vector<StudyResult>& results) {
  JsonWriter j;
  j.begin_object();
  j.field("dssi_version", DSSI_VERSION);
  j.field("name", spec.name);
  j.field("status", out.interrupted_by ? "interrupted" : out.ok ? "ok" : "failed");
  if (out.interrupted_by) j.field("signal", signal_name(out.interrupted_by));
  else if (!out.ok) j.field("error", out.error);
  if (!spec.warnings.empty()) {
    j.key("warnings").begin_array();
    for (const auto& warning : spec.warnings) j.value(warning);
    j.end_array();
  }
  if (!results.empty()) {
    j.key("results").begin_object();
    for (const auto& r : results) {
      j.key(r.name).begin_object().field("value", r.value).field("unit", r.unit);
      if (r.paper) j.field("paper", *r.paper);
      if (r.analytic) j.field("analytic", *r.analytic);
      j.end_object();
    }
    j.end_object();
  }
  j.field("thickness_m", spec.scene.thickness);
  j.field("resident_memory_bytes", resident_memory_bytes());
  j.field("threads", threads);
  // how many steps ran at each thread count (the runner picks the faster on a busy machine)
  if (!out.thread_steps.empty()) {
    j.key("steps_at_threads").begin_object();
    for (const auto& [t, n] : out.thread_steps) j.field(std::to_string(t), n);
    j.end_object();
  }
  if (w) {
    j.field("particles", static_cast<std::uint64_t>(w->particles().size()));
    j.field("dt", w->dt());
    j.field("critical_dt", w->critical_step().dt);
    j.field("dt_over_critical", w->dt() / w->critical_step().dt);
    j.field("steps", w->step_count());
    j.field("simulated_time", w->time());
    j.field("setup_time_s", out.setup_seconds);
    j.field("wall_time_s", out.wall_seconds);
    j.field("stepping_time_s", w->phase_times().stepping());
    // over the steps this process ran (a resumed run's are fewer than its step count) and the
    // time inside them: recording, frames and analyses are in wall_time_s only
    j.field("particle_steps_per_second", stepping_rate(*w, out.steps_run));
    j.key("phase_time_s").begin_object();
    j.field("search", w->phase_times().search).field("forces", w->phase_times().forces);
    j.field("update", w->phase_times().update).end_object();
    // the same, flat, for the matrices' tables
    j.field("search_time_s", w->phase_times().search).field("forces_time_s", w->phase_times().forces);
    j.field("update_time_s", w->phase_times().update);
    j.field("contact_list_builds", w->contacts().builds);
    j.field("listed_pairs", static_cast<std::uint64_t>(w->contacts().size()));
    // pairs whose partner lies in a later force-pass block: they go through slots and the gather
    j.field("cross_block_pairs", static_cast<std::uint64_t>(w->contacts().fj_x.size()));
    j.field("reorders", w->reorders());  // sorts into spatial order again, mid-run
    j.field("escaped_particles", w->escaped());
    j.field("bonds", static_cast<std::uint64_t>(w->bonds().size()));
    j.key("kernel").begin_object();
    const contact::Features& f = w->features();
    for (auto slot : {contact::kNormal, contact::kTangential, contact::kRolling})
      j.field(std::string(contact::kSlotKeys[slot]), f.mixed(slot) ? "mixed" : model_name(slot, f.only(slot)));
    j.field("damping", f.damping).field("bonds", f.bonds);
    j.field("generic", generic || f.mixed(contact::kNormal));  // forced, or normal models mixed
    j.field("lanes", pair_lanes_name(w->pair_lanes()));
    j.field("lane_steps", w->lane_steps());  // of the steps this process ran, those whose kernel ran in lanes
    j.end_object();
    write_inputs(j, spec, *w);
  }
  j.end_object();
  return j.str();
}

// The stop criterion of the scene, if any (checked at record steps).
bool settled(const RunSpec& spec, const World& w) {
  if (spec.stop_ratio <= 0 && spec.stop_energy <= 0) return false;
  if (w.time() < spec.stop_after) return false;
  const Particles& p = w.particles();
  const Gravity g = w.scene().gravity;
  const double g_norm = std::hypot(g.x, g.y);
  // a rattler touches nothing, so nothing will stop its motion: left out where the scene says
  const double ke = kinetic_energy(p) - (spec.stop_without_rattlers ? rattler_kinetic_energy(w) : 0.0);
  double lowest = std::numeric_limits<double>::infinity(), pe = 0;
  for (std::size_t i = 0; i < p.size(); ++i)
    if (!p.fixed[i] && g_norm > 0) lowest = std::min(lowest, -(g.x * p.x[i] + g.y * p.y[i]) / g_norm);
  if (spec.stop_energy > 0 && ke < spec.stop_energy) return true;
  if (spec.stop_ratio > 0) {
    for (std::size_t i = 0; i < p.size(); ++i)
      if (!p.fixed[i]) pe += p.mass[i] * (-(g.x * p.x[i] + g.y * p.y[i]) / g_norm - lowest) * g_norm;
    return ke < spec.stop_ratio * pe;
  }
  return false;
}

// The log goes to the terminal and to DIR/run.log, a line at a time (`tail -f` follows a run).
std::shared_ptr<spdlog::logger> make_logger(const fs::path& dir, bool truncate) {
  auto console = std::make_shared<spdlog::sinks::stderr_color_sink_mt>();
  auto file = std::make_shared<spdlog::sinks::basic_file_sink_mt>((dir / "run.log").string(), truncate);
  auto log = std::make_shared<spdlog::logger>("dssi", spdlog::sinks_init_list{console, file});
  log->set_pattern("[%H:%M:%S] %v");
  log->flush_on(spdlog::level::trace);
  return log;
}

// What an earlier run in this directory left: none of it may survive beside this run's files.
// Called with the directory's lock held, so every .partial here is stale too (a run killed with
// -9 mid-rename). The matrix's own files of a job directory (scene.yaml, job.json, output.log)
// stay.
// A resumed run keeps what its checkpoint vouches for: the series (read before this), the
// frames and the checkpoint itself.
void remove_earlier_results(const fs::path& dir, bool resuming) {
  for (const char* stale : {"summary.json", "series.csv", "profile.csv", "particles.pvd", "contacts.pvd", "state.csv"})
    fs::remove(dir / stale);
  if (!resuming) fs::remove_all(dir / "vtk"), fs::remove(dir / "checkpoint.csv");
  std::vector<fs::path> partial;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.path().extension() == ".partial") partial.push_back(e.path());
  for (const auto& f : partial) fs::remove(f);
}

std::string read_text(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

RunOutcome run(RunSpec spec, const RunOptions& opt, const Checkpoint* resume) {
  const int threads = thread_count(opt.threads);
  // The world is built, and so the scene checked to its end, before the output directory is
  // touched: a refused scene leaves an earlier run's results as they were.
  // A particle the domain does not hold at the start would be frozen before the first step.
  if (spec.scene.has_domain && !resume) {
    const Scene& sc = spec.scene;
    const Particles& p = sc.particles;
    for (std::size_t i = 0; i < p.size(); ++i)
      if (!p.fixed[i] && !(p.x[i] >= sc.domain_lower[0] && p.x[i] <= sc.domain_upper[0] && p.y[i] >= sc.domain_lower[1] &&
                           p.y[i] <= sc.domain_upper[1])) {
        const auto at = spec.key_locations.find("domain.lower");
        throw InputError(fmt::format("{}: domain: particle {} ({}) starts at ({:.6g}, {:.6g}), outside the domain [{:.6g}, {:.6g}] x [{:.6g}, {:.6g}]",
                                     at != spec.key_locations.end() ? at->second : spec.source, i, source_of(spec, i), p.x[i], p.y[i],
                                     sc.domain_lower[0], sc.domain_upper[0], sc.domain_lower[1], sc.domain_upper[1]));
      }
  }
  std::unique_ptr<World> world;
  try {
    // the particles move into the world rather than being copied: one copy of a million-disk
    // bed is 130 MB
    Scene scene;
    std::swap(scene.particles, spec.scene.particles);
    Scene rest = spec.scene;
    rest.particles = std::move(scene.particles);
    // Beside a CPU-bound process on a 2-core machine each of the setup's parallel loops (the
    // first list, the spatial order) waits a scheduler slice for its second thread: the footing's
    // setup took 30 ms at 2 threads there, 3 ms at 1. The tuner starts at 1 thread anyway.
    const std::optional<int> free =
        opt.fixed_threads || threads == 1 || !opt.tuner_free_cores ? std::nullopt : free_cores();
    world = std::make_unique<World>(std::move(rest), no_core_for_second_thread(free) ? 1 : threads);
  } catch (const SceneError& e) {
    throw InputError(scene_error_message(spec, e));
  }
  // Disks placed deep in each other start with forces of k_n times the overlap: the run blows up
  // and the watch can only guess why. Refused here, naming both and what made them.
  Overlap start = resume ? Overlap{} : deepest_initial_overlap(world->particles(), world->contacts(), spec.scene.restored_particles, world->ids());
  start.i = world->id_of(start.i), start.j = world->id_of(start.j);  // the scene's numbers, for the messages
  if (start.ratio > kInitialOverlapLimit && !spec.allow_initial_overlap)
    throw InputError(fmt::format(
        "{}: particle {} overlaps particle {} (made by {}) by {:.4g} m at the start, {:.2f} of the depth at which one "
        "passes through the other; move them apart, or set allow_initial_overlap: true",
        source_of(spec, start.j), start.j, start.i, source_of(spec, start.i), start.depth, start.ratio));
  const std::uint64_t first_step = world->step_count();  // 0, or a resumed run's checkpoint step
  RunProgress progress;
  if (opt.checkpoint_every > 0) {
    if (spec.scene.energy)
      throw InputError("--checkpoint-every: checkpoints do not carry the energy ledger's books; record no energy.* quantity, or run without checkpoints");
    const fs::path scene_file = fs::absolute(spec.source);
    if (!fs::is_regular_file(scene_file)) throw InputError("--checkpoint-every: the scene must come from a file, to resume from");
    progress.scene_file = scene_file.string();
    progress.scene_hash = scene_text_hash(read_text(scene_file));
    progress.checkpoint_every = opt.checkpoint_every;
  }
  const OutputLock lock(opt.out, OutputLock::Mode::exclusive, "dssi run " + spec.source);
  // the series the checkpoint counts, read before anything here is removed
  const std::string earlier_series = resume ? read_text(opt.out / "series.csv.partial") : std::string();
  remove_earlier_results(opt.out, resume != nullptr);
  auto log = make_logger(opt.out, resume == nullptr);
  const InterruptSignals signals;
  RunOutcome out;
  std::vector<StudyResult> results;
  std::optional<VtkWriter> vtk;
  const auto t0 = std::chrono::steady_clock::now();
  out.setup_seconds = std::chrono::duration<double>(t0 - opt.started).count();
  auto elapsed = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(); };
  try {
    // auto: the widest lanes, on the lists where they pay, and only from AVX2 up (SSE2's two
    // lanes were not measured where the choice is made); a width named: those lanes on every step
    const bool lanes_where_they_pay = opt.lanes == "auto";
    if (lanes_where_they_pay) {
      if (cpu_has_pair_lanes(PairLanes::avx2)) world->use_pair_lanes_where_they_pay(widest_pair_lanes());
    } else if (opt.lanes != "scalar") {
      const std::optional<PairLanes> lanes = pair_lanes_named(opt.lanes);
      if (!lanes) throw std::runtime_error("--lanes " + opt.lanes + ": not auto, scalar, sse2, avx2 or avx512");
      if (!cpu_has_pair_lanes(*lanes)) throw std::runtime_error("--lanes " + opt.lanes + ": this CPU does not run them");
      world->use_pair_lanes(*lanes);
    }
    if (opt.generic_kernel) world->use_generic_kernel();
    const World& w = *world;
    for (const auto& warning : spec.warnings) log->warn("{}: {}", spec.source, warning);
    if (opt.threads > omp_get_num_procs())
      log->warn("--threads {} is more than the {} cores here: the threads take turns on them, slower than {}", opt.threads,
                omp_get_num_procs(), omp_get_num_procs());
    log->info("{}: {} particles ({} contact pairs listed, {} bonds), dt = {:.4g} s = {:.3f} of critical, {} steps, {} threads, "
              "contact kernel in {} lanes{}",
              spec.name, w.particles().size(), w.contacts().size(), w.bonds().size(), w.dt(),
              w.dt() / w.critical_step().dt, spec.steps, threads, pair_lanes_name(w.pair_lanes()),
              lanes_where_they_pay && w.pair_lanes() != PairLanes::scalar ? " where they time faster, else scalar" : "");
    std::optional<SeriesRecorder> recorder;
    if (resume) recorder.emplace(spec, opt.out / "series.csv", earlier_series, resume->progress.series_rows);
    else recorder.emplace(spec, w, opt.out / "series.csv");
    SeriesRecorder& series = *recorder;
    if (!resume) series.record(w);
    if (spec.vtk_every > 0) {
      vtk.emplace(opt.out, spec.vtk_contacts);
      if (resume) vtk->resume(resume->progress.particle_frames, resume->progress.contact_frames);
      else vtk->write_frame(w);
    }
    if (resume)
      log->info("resumed at step {}, t = {:.6g} s, from {}", w.step_count(), w.time(), (opt.out / "checkpoint.csv").string());
    // the analyses' snapshots, taken at the first step at or after each requested time
    std::vector<double> pending = snapshot_times(spec.analysis);
    std::map<double, Snapshot> snapshots = resume ? resume->progress.snapshots : std::map<double, Snapshot>{};
    auto take_due_snapshots = [&] {
      for (double t : pending)
        if (!snapshots.count(t) && w.time() >= t - 0.5 * w.dt()) snapshots[t] = take_snapshot(w);
    };
    take_due_snapshots();
    BlowUpWatch watch(spec.blow_up);
    if (start.ratio > kInitialOverlapLimit)
      watch.note_initial_overlap(fmt::format("particles {} and {} overlapping by {:.2f} of their pass-through depth at the start "
                                             "(allow_initial_overlap: true)", start.i, start.j, start.ratio));
    if (resume) watch.resume(resume->progress.watch_last_ke, resume->progress.watch_growing);
    double next_progress = opt.progress_seconds;
    // the first checkpoint time after the start (or the resumed step)
    const double every = opt.checkpoint_every;
    double next_checkpoint = every > 0 ? every * (std::floor(w.time() / every + 0.5 * w.dt() / every) + 1) : 0;
    auto write_checkpoint_now = [&] {
      progress.series_rows = series.rows();
      progress.snapshots = snapshots;
      progress.particle_frames = vtk ? vtk->particle_frames() : VtkFrames{};
      progress.contact_frames = vtk ? vtk->contact_frames() : VtkFrames{};
      progress.watch_last_ke = watch.last_kinetic_energy();
      progress.watch_growing = watch.growing_intervals();
      series.flush();
      write_checkpoint(opt.out / "checkpoint.csv", w, progress);
    };
    ThreadTuner tuner(threads, opt.fixed_threads, opt.tuner_window_seconds, 100,
                      opt.tuner_free_cores ? std::function<std::optional<int>()>(free_cores) : nullptr);
    int running_threads = tuner.current();
    world->set_threads(running_threads);
    for (std::uint64_t s = w.step_count() + 1; s <= spec.steps; ++s) {
      world->step();
      // The tuner's clock runs only in the force and update phases. Output between steps costs the
      // same at either count but makes the window it lands in look slow, and so does a step
      // that rebuilds the list (the footing: 0.45 ms against 40 us): either could decide a probe.
      const PhaseTimes& phase = w.phase_times();
      if (const int t = tuner.after_step(phase.forces + phase.update); t != running_threads)
        world->set_threads(running_threads = t);
      if (signals.received()) {
        out.interrupted_by = signals.received();
        break;
      }
      if (!pending.empty()) take_due_snapshots();
      if (s % spec.record_every == 0 || s == spec.steps) {
        if (auto why = watch.check(w)) throw std::runtime_error(*why);
        series.record(w);
        if (settled(spec, w)) {
          log->info("settled at t = {:.4g} s (step {}): kinetic energy below the stop criterion", w.time(), s);
          break;
        }
      }
      if (vtk && (s % spec.vtk_every == 0 || s == spec.steps)) vtk->write_frame(w);
      if (every > 0 && w.time() >= next_checkpoint - 0.5 * w.dt()) {
        write_checkpoint_now();
        while (next_checkpoint <= w.time() + 0.5 * w.dt()) next_checkpoint += every;
      }
      if (const double t = elapsed(); t >= next_progress) {
        const double frac = static_cast<double>(s) / static_cast<double>(spec.steps);
        log->info("step {}/{} ({:.1f} %), t = {:.4g} s, {:.3g} M particle-steps/s, ETA {:.0f} s", s,
                  spec.steps, 100 * frac, w.time(), stepping_rate(w, s - first_step) / 1e6,
                  t * (1 - frac) / frac);
        next_progress = t + opt.progress_seconds;
      }
    }
    out.wall_seconds = elapsed();
    out.thread_steps = tuner.steps_at();
    out.probes_skipped = tuner.probes_skipped();
    if (out.interrupted_by) {
      // what was recorded stays, whole rows only, as series.csv.partial; nothing else is written
      series.flush();
      log->warn("{}: interrupted by {} at step {}, t = {:.6g} s; the series so far is in series.csv.partial",
                spec.name, signal_name(out.interrupted_by), w.step_count(), w.time());
    } else {
      if (vtk) vtk->write_indexes();
      if (spec.save_state) write_state(opt.out / "state.csv", w);
      const std::string dir = opt.out.string();
      results = evaluate_studies(spec.analysis, StudyInputs{w, series, snapshots, dir});
      series.commit();
      fs::remove(opt.out / "checkpoint.csv");  // the run is whole: nothing to resume
      out.ok = true;
    }
  } catch (const std::exception& e) {
    out.ok = false;
    out.error = e.what();
    out.wall_seconds = elapsed();
    log->error("{}: failed: {}", spec.name, e.what());
    try {
      if (vtk) vtk->write_indexes();  // the frames up to the failure, for looking at it
    } catch (const std::exception& index_error) {
      log->error("{}: {}", spec.name, index_error.what());
    }
  }
  out.steps = world ? world->step_count() : 0;
  out.steps_run = out.steps - first_step;
  out.results = results;
  write_file_atomically(opt.out / "summary.json", summary_json(spec, world.get(), out, threads, opt.generic_kernel, results));
  if (world && world->escaped() > 0)
    log->warn("{}: {} particles left the domain and were frozen where they left it", spec.name, world->escaped());
  if (out.ok)
    log->info("{}: done, {} steps in {:.2f} s after {:.2f} s of setup ({:.3g} M particle-steps/s of stepping); results in {}",
              spec.name, out.steps, out.wall_seconds, out.setup_seconds, stepping_rate(*world, out.steps_run) / 1e6,
              opt.out.string());
  // A scene without a skin rebuilds its list every step (the lattices did, unnoticed, at 64 % of
  // their stepping): say what the search took, and what a skin would save.
  if (world && out.ok && world->scene().skin == 0 && out.steps_run >= 1000)
    log->info("{}: search.skin is 0, so the contact list was rebuilt every step: {:.2f} of {:.2f} s of stepping. A skin "
              "of a fraction of the smallest radius lets one list serve many steps (docs/physics.md, \"Contact search\")",
              spec.name, world->phase_times().search, world->phase_times().stepping());
  if (out.thread_steps.size() > 1) {
    std::string spread;
    for (const auto& [t, n] : out.thread_steps) spread += fmt::format("{}{} steps on {} thread{}", spread.empty() ? "" : ", ", n, t, t == 1 ? "" : "s");
    log->info("{}: {} (the faster count as the machine's load went; --fixed-threads pins it)", spec.name, spread);
  }
  if (out.probes_skipped > 0)
    log->info("{}: {} time{} no core was free for a second thread (another process was busy): 1 thread, not timed at {}",
              spec.name, out.probes_skipped, out.probes_skipped == 1 ? "" : "s", threads);
  if (!results.empty()) {
    log->info("{:<34} {:>14} {:>14} {:>14}", "result", "dssi", "paper", "analytic");
    auto num = [](const std::optional<double>& v) { return v ? fmt::format("{:.6g}", *v) : std::string("-"); };
    for (const auto& r : results)
      log->info("{:<34} {:>14} {:>14} {:>14}", r.name + " (" + r.unit + ")", fmt::format("{:.6g}", r.value), num(r.paper), num(r.analytic));
  }
  log->flush();
  return out;
}

}  // namespace

RunOutcome run_scene(RunSpec spec, const RunOptions& opt) { return run(std::move(spec), opt, nullptr); }

RunOutcome resume_run(const fs::path& dir, RunOptions opt) {
  const fs::path file = dir / "checkpoint.csv";
  if (!fs::exists(file)) throw InputError(file.string() + ": no checkpoint to resume from (run with --checkpoint-every T)");
  Checkpoint c;
  try {
    c = read_checkpoint(file);
  } catch (const std::exception& e) {
    throw InputError(e.what());
  }
  const std::string text = read_text(c.progress.scene_file);
  if (text.empty() && !fs::exists(c.progress.scene_file))
    throw InputError(file.string() + ": the scene it was made from, " + c.progress.scene_file + ", is gone");
  if (scene_text_hash(text) != c.progress.scene_hash)
    throw InputError(c.progress.scene_file + ": the scene file has changed since the checkpoint; a resume would not be the same run");
  RunSpec spec = load_scene_file(c.progress.scene_file);
  // the checkpoint's particles replace the scene's own, matched by material and group name
  Scene& sc = spec.scene;
  sc.particles = Particles{};
  for (std::size_t k = 0; k < c.state.particles.size(); ++k) {
    ParticleSpec ps = c.state.particles[k];
    const auto m = std::find_if(sc.materials.begin(), sc.materials.end(), [&](const Material& x) { return x.name == c.state.materials[k]; });
    const auto g = std::find(sc.groups.begin(), sc.groups.end(), c.state.groups[k]);
    if (m == sc.materials.end() || g == sc.groups.end())
      throw InputError(fmt::format("{}: particle {} has material '{}' and group '{}', which the scene does not define", file.string(), k,
                                   c.state.materials[k], c.state.groups[k]));
    ps.material = static_cast<std::uint16_t>(m - sc.materials.begin());
    ps.group = static_cast<std::uint16_t>(g - sc.groups.begin());
    sc.particles.add(ps);
  }
  sc.contact_history = c.state.contacts;
  sc.saved_bonds = c.state.bonds;
  sc.wall_history = c.state.walls;
  sc.saved_cell = c.state.cell;
  sc.restored_particles = c.state.particles.size();
  sc.resume = c.resume;
  for (const auto& w : c.state.warnings) spec.warnings.push_back(w);
  opt.out = dir;
  if (opt.checkpoint_every <= 0) opt.checkpoint_every = c.progress.checkpoint_every;  // as the run had them
  return run(std::move(spec), opt, &c);
}

}  // namespace dssi::runner

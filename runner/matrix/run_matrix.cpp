#include "runner/matrix/run_matrix.hpp"

#include <fcntl.h>
#include <omp.h>
#include <spdlog/sinks/basic_file_sink.h>
#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <csignal>
#include <fstream>
#include <map>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <thread>

#include "runner/atomic_file.hpp"
#include "runner/json_writer.hpp"
#include "runner/matrix/job_summary.hpp"
#include "runner/output_lock.hpp"

namespace dssi::runner::matrix {
namespace fs = std::filesystem;

Shard parse_shard(const std::string& text) {
  const auto slash = text.find('/');
  Shard s;
  try {
    if (slash == std::string::npos) throw std::invalid_argument(text);
    s.index = std::stoi(text.substr(0, slash));
    s.count = std::stoi(text.substr(slash + 1));
  } catch (const std::exception&) {
    throw std::invalid_argument("--shard: expected i/n, got '" + text + "'");
  }
  if (s.count < 1 || s.index < 0 || s.index >= s.count)
    throw std::invalid_argument("--shard " + text + ": need 0 <= i < n");
  return s;
}

bool plan_finished(const Plan& plan, const fs::path& out, bool only_ok) {
  return std::all_of(plan.jobs.begin(), plan.jobs.end(), [&](const Job& j) {
    const auto s = read_job_summary(job_dir(out, j.id));
    return s && (!only_ok || s->status == "ok");
  });
}

namespace {

std::atomic<int> g_signal{0};
extern "C" void on_signal(int sig) { g_signal = sig; }

std::string tail_of(const fs::path& file, std::size_t max_chars) {
  std::ifstream in(file);
  std::stringstream s;
  s << in.rdbuf();
  std::string t = s.str();
  while (!t.empty() && (t.back() == '\n' || t.back() == ' ')) t.pop_back();
  return t.size() > max_chars ? "..." + t.substr(t.size() - max_chars) : t;
}

// A job the runner itself marks failed (it never ran, or died without a summary).
void record_failure(const fs::path& dir, const Job& job, const std::string& error) {
  fs::create_directories(dir);
  JsonWriter j;
  j.begin_object().field("name", job.id).field("status", "failed").field("error", error)
      .field("recorded_by", "dssi matrix").end_object();
  write_file_atomically(dir / "summary.json", j.str());
}

void write_job_json(const fs::path& dir, const Job& job) {
  JsonWriter j;
  write_job(j, job);
  write_file_atomically(dir / "job.json", j.str());
}

std::string format_duration(double s) {
  if (!(s >= 0) || s > 1e8) return "?";
  const auto t = static_cast<long long>(s + 0.5);
  if (t >= 3600) return fmt::format("{}h{:02}m", t / 3600, (t / 60) % 60);
  if (t >= 60) return fmt::format("{}m{:02}s", t / 60, t % 60);
  return fmt::format("{}s", t);
}

class Pool {
 public:
  Pool(Plan& plan, const MatrixRunOptions& opt) : plan_(plan), opt_(opt) {
    cores_ = std::max(1, omp_get_num_procs());
    if (opt.jobs > 0 && opt.threads > 0) jobs_ = opt.jobs, threads_ = opt.threads;
    else if (opt.jobs > 0) jobs_ = opt.jobs, threads_ = std::max(1, cores_ / opt.jobs);
    else if (opt.threads > 0) threads_ = opt.threads, jobs_ = std::max(1, cores_ / opt.threads);
    else jobs_ = cores_, threads_ = 0;  // threads chosen per job from the free cores
    tty_ = isatty(STDERR_FILENO) != 0;
  }

  MatrixRunReport run() {
    // taken before the first file: an unsharded run holds the directory alone, shards share it
    // and each holds its own share (stage and shard) alone
    const bool whole = opt_.shard.count == 1 && opt_.stage == Stage::all;
    const std::string holder = fmt::format("dssi matrix run {}{}", plan_.spec->source.string(),
                                           whole ? "" : fmt::format(" --shard {}/{}", opt_.shard.index, opt_.shard.count));
    const OutputLock dir_lock(opt_.out, whole ? OutputLock::Mode::exclusive : OutputLock::Mode::shared, holder);
    std::optional<OutputLock> share_lock;
    if (!whole)
      share_lock.emplace(opt_.out, OutputLock::Mode::exclusive, holder,
                         fmt::format(".dssi-{}-shard-{}-of-{}.lock", stage_name(opt_.stage), opt_.shard.index, opt_.shard.count));
    open_log();
    write_file_atomically(opt_.out / "plan.json", plan_json(plan_));
    std::vector<std::size_t> mine;
    std::size_t k = 0;
    for (std::size_t i = 0; i < plan_.jobs.size(); ++i) {
      const bool is_need = !plan_.jobs[i].need.empty();
      if ((opt_.stage == Stage::needs && !is_need) || (opt_.stage == Stage::jobs && is_need)) continue;
      if (static_cast<int>(k++ % static_cast<std::size_t>(opt_.shard.count)) == opt_.shard.index) mine.push_back(i);
    }
    for (std::size_t i = 0; i < plan_.jobs.size(); ++i) index_[plan_.jobs[i].id] = i;
    std::vector<std::size_t> todo;
    for (auto i : mine) {
      const auto s = read_job_summary(dir(i));
      if (s && (s->status == "ok" || !opt_.retry_failed)) ++report_.skipped;
      else todo.push_back(i);
    }
    total_ = todo.size();
    if (opt_.jobs > 0 && opt_.threads > 0 && opt_.jobs * opt_.threads > cores_)
      log_->warn("{} jobs x {} threads oversubscribe the {} cores: expect each job to run many times slower",
                 opt_.jobs, opt_.threads, cores_);
    log_->info("matrix {}: {} jobs in the plan, {} to run here ({} already finished){}; up to {} at once, {} on {} cores",
               plan_.spec->name, plan_.jobs.size(), todo.size(), report_.skipped,
               opt_.shard.count > 1 ? fmt::format(", shard {}/{}", opt_.shard.index, opt_.shard.count) : "",
               jobs_, threads_ > 0 ? fmt::format("{} threads each", threads_) : "threads shared out", cores_);

    std::signal(SIGINT, on_signal);
    std::signal(SIGTERM, on_signal);
    const auto t0 = std::chrono::steady_clock::now();
    auto now = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(); };
    double next_progress = 0, waited_since = -1;
    while (!todo.empty() || !running_.empty()) {
      if (g_signal != 0) break;
      // A freed slot is filled before the ended job's summary is read and logged, and the next
      // job's directory was made ready while the slots were busy: a 100-disk job's slot stood
      // idle about 7 ms after each job for that (docs/performance.md, "Small jobs").
      bool progressed = reap_exits();
      // launch what is ready, in plan order
      std::size_t ready = 0;
      for (auto i : todo) ready += deps_state(i) == Deps::ready;
      // with threads shared out, a job starts only on a free core: a job that took every core
      // while it ran alone keeps them (oversubscribed OpenMP threads spin each other to a crawl)
      for (auto it = todo.begin(); it != todo.end() && static_cast<int>(running_.size()) < jobs_ &&
                                   (threads_ > 0 || busy_threads() < cores_);) {
        const Deps d = deps_state(*it);
        if (d == Deps::failed) {
          finish_failed(*it, "a prerequisite failed: " + failed_dep(*it));
          it = todo.erase(it);
          progressed = true;
        } else if (d == Deps::ready) {
          start(*it, ready);
          ready = ready > 0 ? ready - 1 : 0;
          it = todo.erase(it);
          progressed = true;
        } else {
          ++it;
        }
      }
      collect_ended();
      if (running_.empty() && !todo.empty() && !progressed) {
        // every job left waits for another shard's prerequisite
        if (waited_since < 0) {
          waited_since = now();
          log_->info("waiting for prerequisites run elsewhere (another shard): {}", failed_dep(todo.front(), true));
        }
        if (now() - waited_since > opt_.wait_seconds) {
          for (auto i : todo) finish_failed(i, "gave up waiting for prerequisite " + failed_dep(i, true));
          todo.clear();
        }
      } else if (progressed) {
        waited_since = -1;
      }
      if (progressed || now() >= next_progress) {
        progress(now(), todo.size());
        next_progress = now() + (tty_ ? 1.0 : opt_.progress_seconds);
      }
      if (!progressed) {
        prepare_ahead(todo);
        wait_for_a_job(std::chrono::milliseconds(100));
      }
    }
    if (g_signal != 0) {
      report_.interrupted = true;
      for (auto& [pid, r] : running_) kill(pid, SIGTERM);
      while (!running_.empty()) {
        int status = 0;
        const pid_t pid = waitpid(-1, &status, 0);
        if (pid <= 0) break;
        running_.erase(pid);
      }
    }
    report_.left = static_cast<int>(total_) - report_.ran;
    if (tty_) fmt::print(stderr, "\n");
    std::signal(SIGINT, SIG_DFL);
    std::signal(SIGTERM, SIG_DFL);
    if (report_.interrupted) {
      log_->warn("interrupted: {} jobs finished in this run, the others left unfinished; run the same command again to resume", report_.ran);
    } else {
      log_->info("matrix {}: {} ran, {} failed, {} already finished", plan_.spec->name, report_.ran - report_.failed,
                 report_.failed, report_.skipped);
    }
    log_->flush();
    return report_;
  }

 private:
  // matrix.log is opened once the directory is locked: a refused run writes nothing
  void open_log() {
    auto file = std::make_shared<spdlog::sinks::basic_file_sink_mt>((opt_.out / "matrix.log").string(), false);
    auto err = std::make_shared<spdlog::sinks::stderr_color_sink_mt>();
    log_ = std::make_shared<spdlog::logger>("matrix", spdlog::sinks_init_list{err, file});
    log_->set_pattern("[%Y-%m-%d %H:%M:%S] %v");
    log_->flush_on(spdlog::level::trace);
    // on a terminal the progress bar owns stderr: job lines go to matrix.log only
    if (tty_) err->set_level(spdlog::level::warn);
  }

  static const char* stage_name(Stage s) { return s == Stage::needs ? "needs" : s == Stage::jobs ? "jobs" : "all"; }

  // Sleeps until a running job ends, or `most` at the latest (the loop also prints progress
  // and watches other shards' prerequisites). A fixed 100 ms sleep left every slot idle that
  // long after each job: 97 ms per job against 20 ms of stepping for a 100-disk job
  // (tools/bench_small_jobs.sh).
  void wait_for_a_job(std::chrono::milliseconds most) {
    const auto until = std::chrono::steady_clock::now() + most;
    while (std::chrono::steady_clock::now() < until && g_signal == 0) {
      siginfo_t info{};
      // WNOWAIT: only look; reap_exits() collects it
      if (!running_.empty() && waitid(P_ALL, 0, &info, WEXITED | WNOHANG | WNOWAIT) == 0 && info.si_pid != 0) return;
      std::this_thread::sleep_for(std::chrono::milliseconds(2));
    }
  }

  enum class Deps { ready, waiting, failed };
  struct Running {
    std::size_t job;
    int threads;
    double started;
  };

  fs::path dir(std::size_t i) const { return job_dir(opt_.out, plan_.jobs[i].id); }

  // A finished job's summary, read once: the loop asks ten times a second.
  std::optional<JobSummary> summary_of(const std::string& id) {
    if (auto it = finished_.find(id); it != finished_.end()) return it->second;
    auto s = read_job_summary(job_dir(opt_.out, id));
    if (s) finished_[id] = *s;
    return s;
  }

  Deps deps_state(std::size_t i) {
    Deps d = Deps::ready;
    for (const auto& dep : plan_.jobs[i].depends) {
      const auto s = summary_of(dep);
      if (!s) d = Deps::waiting;
      else if (s->status != "ok") return Deps::failed;
    }
    return d;
  }

  std::string failed_dep(std::size_t i, bool waiting = false) {
    for (const auto& dep : plan_.jobs[i].depends) {
      const auto s = summary_of(dep);
      if (waiting ? !s : (s && s->status != "ok")) return dep + (s ? " (" + s->error + ")" : "");
    }
    return "?";
  }

  void finish_failed(std::size_t i, const std::string& error) {
    record_failure(dir(i), plan_.jobs[i], error);
    ++report_.ran;
    ++report_.failed;
    log_->error("job {} failed: {}", plan_.jobs[i].id, error);
  }

  int busy_threads() const {
    int n = 0;
    for (const auto& [pid, r] : running_) n += r.threads;
    return n;
  }

  // Makes job i's directory ready to run (scene.yaml, job.json; or its checkpoint to resume
  // from); false if that failed, and the job is then recorded as failed.
  bool prepare(std::size_t i) {
    Job& job = plan_.jobs[i];
    const fs::path d = dir(i);
    // a job stopped by a signal with a checkpoint goes on from it rather than from the start
    const bool resume = job_interrupted(d) && fs::exists(d / "checkpoint.csv");
    // Held while the directory is made ready: a job of a runner killed a moment ago may still be
    // ending its interrupted step there, and is waited for rather than clashed with. The run
    // takes the lock over.
    std::optional<OutputLock> ready_lock;
    try {
      ready_lock.emplace(d, OutputLock::Mode::exclusive, "dssi matrix run, preparing job " + job.id, ".dssi.lock", 30.0);
    } catch (const DirectoryInUse& e) {
      finish_failed(i, e.what());
      return false;
    }
    finished_.erase(job.id);
    if (!resume) {
      fs::remove(d / "summary.json");
      std::string text;
      try {
        text = resolve_scene_text(job, opt_.out);
      } catch (const std::exception& e) {
        finish_failed(i, e.what());
        return false;
      }
      write_file_atomically(d / "scene.yaml", text);
      write_job_json(d, job);
    }
    prepared_[i] = resume;
    return true;
  }

  // While every slot is busy, the next ready job's directory is made ready, so that a slot that
  // frees only has to fork. At most one job ahead per slot.
  void prepare_ahead(std::vector<std::size_t>& todo) {
    for (auto it = todo.begin(); it != todo.end() && prepared_.size() < static_cast<std::size_t>(jobs_);) {
      if (prepared_.count(*it) || deps_state(*it) != Deps::ready) {
        ++it;
      } else if (prepare(*it)) {
        return;  // one per wait: a job that ends meanwhile is not kept waiting
      } else {
        it = todo.erase(it);
      }
    }
  }

  void start(std::size_t i, std::size_t ready) {
    if (!prepared_.count(i) && !prepare(i)) return;
    const bool resume = prepared_[i];
    prepared_.erase(i);
    Job& job = plan_.jobs[i];
    const fs::path d = dir(i);
    int threads = threads_;
    if (threads <= 0) {
      const int free_cores = std::max(1, cores_ - busy_threads());
      const int sharing = static_cast<int>(std::clamp<std::size_t>(ready, 1, static_cast<std::size_t>(jobs_ - static_cast<int>(running_.size()))));
      threads = std::max(1, free_cores / sharing);
    }
    const std::string exe = opt_.exe.string(), scene = (d / "scene.yaml").string(), out = d.string();
    const std::string threads_text = std::to_string(threads);
    const std::string every_text = fmt::format("{}", opt_.checkpoint_every);
    const pid_t pid = fork();
    if (pid < 0) {
      finish_failed(i, "fork failed");
      return;
    }
    if (pid == 0) {
      prctl(PR_SET_PDEATHSIG, SIGTERM);  // a killed runner takes its jobs with it
      std::signal(SIGINT, SIG_DFL);
      std::signal(SIGTERM, SIG_DFL);
      const int fd = open((d / "output.log").c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
      if (fd >= 0) {
        dup2(fd, STDOUT_FILENO);
        dup2(fd, STDERR_FILENO);
        close(fd);
      }
      setenv("OMP_NUM_THREADS", threads_text.c_str(), 1);
      if (resume)
        execl(exe.c_str(), exe.c_str(), "run", "--resume", out.c_str(), "-t", threads_text.c_str(), static_cast<char*>(nullptr));
      else if (opt_.checkpoint_every > 0)
        execl(exe.c_str(), exe.c_str(), "run", scene.c_str(), "-o", out.c_str(), "-t", threads_text.c_str(), "--checkpoint-every",
              every_text.c_str(), static_cast<char*>(nullptr));
      else
        execl(exe.c_str(), exe.c_str(), "run", scene.c_str(), "-o", out.c_str(), "-t", threads_text.c_str(),
              static_cast<char*>(nullptr));
      _exit(127);
    }
    running_[pid] = {i, threads, std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count()};
    log_->info("job {} {} ({} threads){}", job.id, resume ? "resumed from its checkpoint" : "started", threads, describe(job));
  }

  static std::string describe(const Job& job) {
    std::string s;
    for (const auto& [k, v] : job.params) s += (s.empty() ? ": " : ", ") + k + " = " + v;
    if (!job.need.empty()) s = " [prerequisite " + job.need + "]" + s;
    return s;
  }

  // Collects the jobs that ended, freeing their slots; collect_ended() reads what they left.
  bool reap_exits() {
    bool any = false;
    for (;;) {
      int status = 0;
      const pid_t pid = waitpid(-1, &status, WNOHANG);
      if (pid <= 0) break;
      const auto it = running_.find(pid);
      if (it == running_.end()) continue;
      const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count() -
                          it->second.started;
      ended_.push_back({it->second.job, status, wall});
      running_.erase(it);
      any = true;
    }
    return any;
  }

  void collect_ended() {
    for (const Ended& e : ended_) {
      const Job& job = plan_.jobs[e.job];
      const fs::path d = dir(e.job);
      if (g_signal != 0) continue;  // this runner was interrupted: the job is left for the next run
      const auto s = read_job_summary(d);
      if (!s && job_interrupted(d)) {
        // stopped by a signal of its own (scancel of one task, say): not failed, run again next time
        ++report_.interrupted_jobs;
        log_->warn("job {} was interrupted; the same command runs it again", job.id);
        continue;
      }
      if (!s) {
        const std::string why = WIFSIGNALED(e.status)
                                    ? fmt::format("killed by signal {}", WTERMSIG(e.status))
                                    : fmt::format("exit code {}: {}", WEXITSTATUS(e.status), tail_of(d / "output.log", 600));
        finish_failed(e.job, why);
        continue;
      }
      ++report_.ran;
      walls_.push_back(e.wall);
      if (s->status == "ok") {
        log_->info("job {} done in {}", job.id, format_duration(e.wall));
      } else {
        ++report_.failed;
        log_->error("job {} failed: {}", job.id, s->error);
      }
    }
    ended_.clear();
  }

  void progress(double t, std::size_t waiting) {
    const std::size_t finished = static_cast<std::size_t>(report_.ran);
    std::string eta = "?";
    if (!walls_.empty()) {
      double mean = 0;
      for (double w : walls_) mean += w;
      mean /= static_cast<double>(walls_.size());
      eta = format_duration(mean * static_cast<double>(waiting + running_.size()) / std::max(1, jobs_));
    }
    const double frac = total_ == 0 ? 1.0 : static_cast<double>(finished) / static_cast<double>(total_);
    const int width = 30, filled = static_cast<int>(frac * width);
    const std::string line = fmt::format("[{}{}] {}/{} jobs, {} running, {} failed, elapsed {}, ETA {}",
                                         std::string(static_cast<std::size_t>(filled), '#'),
                                         std::string(static_cast<std::size_t>(width - filled), '.'), finished,
                                         total_, running_.size(), report_.failed, format_duration(t), eta);
    if (tty_) fmt::print(stderr, "\r{}\x1b[K", line);
    else log_->info("{}", line);
  }

  Plan& plan_;
  const MatrixRunOptions& opt_;
  int cores_ = 1, jobs_ = 1, threads_ = 0;
  bool tty_ = false;
  std::shared_ptr<spdlog::logger> log_;
  std::map<pid_t, Running> running_;
  struct Ended {
    std::size_t job;
    int status;
    double wall;
  };
  std::vector<Ended> ended_;             // reaped, their summaries not read yet
  std::map<std::size_t, bool> prepared_;  // directories made ready ahead: job -> resumes from a checkpoint
  std::map<std::string, std::size_t> index_;
  std::map<std::string, JobSummary> finished_;
  std::vector<double> walls_;
  std::size_t total_ = 0;
  MatrixRunReport report_;
};

}  // namespace

MatrixRunReport run_matrix(Plan& plan, const MatrixRunOptions& opt) { return Pool(plan, opt).run(); }

}  // namespace dssi::runner::matrix

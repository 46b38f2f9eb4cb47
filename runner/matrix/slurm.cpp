#include "runner/matrix/slurm.hpp"

#include <fmt/format.h>
#include <sys/stat.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <stdexcept>

#include "runner/atomic_file.hpp"
#include "runner/matrix/matrix_plan.hpp"

namespace dssi::runner::matrix {
namespace fs = std::filesystem;

namespace {

std::string quoted(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

std::string header(const std::string& name, const fs::path& log, const SlurmOptions& opt, int tasks) {
  std::string h = "#!/bin/bash\n# written by dssi matrix submit\n";
  h += "#SBATCH --job-name=" + name + "\n";
  if (tasks > 0) h += fmt::format("#SBATCH --array=0-{}\n", tasks - 1);
  h += fmt::format("#SBATCH --ntasks=1\n#SBATCH --cpus-per-task={}\n", opt.cpus_per_task);
  h += "#SBATCH --output=" + log.string() + "\n";
  if (!opt.partition.empty()) h += "#SBATCH --partition=" + opt.partition + "\n";
  if (!opt.time.empty()) h += "#SBATCH --time=" + opt.time + "\n";
  if (!opt.account.empty()) h += "#SBATCH --account=" + opt.account + "\n";
  for (const auto& e : opt.extra) h += "#SBATCH " + e + "\n";
  h += "set -euo pipefail\n";
  return h;
}

std::string sbatch(const fs::path& script, const std::string& dependency) {
  std::string cmd = "sbatch --parsable";
  if (!dependency.empty()) cmd += " --dependency=" + dependency;
  cmd += fmt::format(" {} 2>&1", quoted(script.string()));
  std::FILE* p = popen(cmd.c_str(), "r");
  if (!p) throw std::runtime_error("cannot run sbatch");
  std::string out;
  std::array<char, 256> buf{};
  while (std::fgets(buf.data(), static_cast<int>(buf.size()), p)) out += buf.data();
  const int rc = pclose(p);
  while (!out.empty() && (out.back() == '\n' || out.back() == ' ')) out.pop_back();
  if (rc != 0 || out.empty() || out.find_first_not_of("0123456789;") != std::string::npos)
    throw std::runtime_error("sbatch " + script.string() + " failed: " + out);
  return out.substr(0, out.find(';'));
}

}  // namespace

SubmitReport submit_slurm(const Plan& plan, const fs::path& matrix_file, const fs::path& out_dir,
                          const fs::path& exe, const SlurmOptions& opt) {
  const fs::path out = fs::absolute(out_dir), m = fs::absolute(matrix_file), dir = out / "slurm";
  fs::create_directories(dir);
  int needs = 0, jobs = 0;
  for (const auto& j : plan.jobs) (j.need.empty() ? jobs : needs) += 1;
  auto tasks = [&](int n) { return opt.max_tasks > 0 ? std::min(n, opt.max_tasks) : n; };
  const std::string base = plan.spec->name;
  std::string run = fmt::format("{} matrix run {} -o {} --jobs 1 --threads {}", quoted(exe.string()),
                                quoted(m.string()), quoted(out.string()), opt.cpus_per_task);
  if (opt.retry_failed) run += " --retry-failed";
  if (opt.checkpoint_every > 0) run += fmt::format(" --checkpoint-every {}", opt.checkpoint_every);
  // `dssi matrix status` and `collect` read the plan: there from the moment submit returns
  write_file_atomically(out / "plan.json", plan_json(plan));
  SubmitReport rep;
  auto write = [&](const std::string& name, const std::string& text) {
    const fs::path f = dir / name;
    write_file_atomically(f, text);
    fs::permissions(f, fs::perms::owner_exec | fs::perms::group_exec | fs::perms::others_exec, fs::perm_options::add);
    rep.scripts.push_back(f);
    return f;
  };
  std::string dependency;
  if (needs > 0) {
    const int n = tasks(needs);
    const auto f = write("needs.sbatch", header(base + "-needs", dir / "needs-%A_%a.out", opt, n) +
                                             fmt::format("exec {} --stage needs --shard ${{SLURM_ARRAY_TASK_ID}}/{}\n", run, n));
    if (!opt.dry_run) {
      rep.slurm_ids.push_back(sbatch(f, ""));
      dependency = "afterok:" + rep.slurm_ids.back();
    }
  }
  const int n = tasks(jobs);
  const auto fj = write("jobs.sbatch", header(base + "-jobs", dir / "jobs-%A_%a.out", opt, n) +
                                           fmt::format("exec {} --stage jobs --shard ${{SLURM_ARRAY_TASK_ID}}/{}\n", run, n));
  SlurmOptions one = opt;
  one.cpus_per_task = 1;
  const auto fc = write("collect.sbatch", header(base + "-collect", dir / "collect-%j.out", one, 0) +
                                              fmt::format("exec {} matrix collect {}\n", quoted(exe.string()), quoted(out.string())));
  if (!opt.dry_run) {
    rep.slurm_ids.push_back(sbatch(fj, dependency));
    rep.slurm_ids.push_back(sbatch(fc, "afterany:" + rep.slurm_ids.back()));
  }
  return rep;
}

}  // namespace dssi::runner::matrix

// The `dssi` command.
#include <CLI/CLI.hpp>
#include <spdlog/spdlog.h>

#include <malloc.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>

#include "runner/matrix/collect.hpp"
#include "runner/model_table.hpp"
#include "runner/output_lock.hpp"
#include "runner/matrix/matrix_file.hpp"
#include "runner/matrix/matrix_plan.hpp"
#include "runner/matrix/run_matrix.hpp"
#include "runner/matrix/slurm.hpp"
#include "runner/run_scene.hpp"
#include "runner/scene_file.hpp"
#include "runner/text_number.hpp"
#include "runner/yaml_reader.hpp"

namespace {

namespace mx = dssi::runner::matrix;

// The running executable: matrix jobs run as child processes of this same dssi.
std::filesystem::path self_exe() {
  std::error_code ec;
  auto p = std::filesystem::read_symlink("/proc/self/exe", ec);
  return ec ? std::filesystem::path("dssi") : p;
}

void print_plan(const mx::Plan& plan) {
  std::size_t needs = 0;
  for (const auto& j : plan.jobs) needs += !j.need.empty();
  fmt::print("matrix {}: {} jobs{}\n", plan.spec->name, plan.jobs.size() - needs,
             needs ? fmt::format(" and {} prerequisite runs", needs) : "");
  for (const auto& j : plan.jobs) {
    std::string params;
    for (const auto& [k, v] : j.params) params += (params.empty() ? "" : ", ") + k + " = " + v;
    for (const auto& [k, v] : j.derived) params += (params.empty() ? "" : ", ") + k + " = " + v;
    for (const auto* d : j.waiting) params += (params.empty() ? "" : ", ") + d->name + " = " + d->expr;
    std::string after;
    for (const auto& d : j.depends) after += (after.empty() ? "  after " : ", ") + d;
    fmt::print("  {:<24} {:<10} {}{}\n", j.id, j.need.empty() ? "job" : j.need, params, after);
  }
}

// CLI11's PositiveNumber names its range as two 309-digit doubles: these say it as people do.
const CLI::Validator kAtLeastOne(
    [](const std::string& text) {
      const auto v = dssi::runner::parse_number(text);
      return v && *v >= 1 && *v == std::floor(*v) ? std::string() : "expected a whole number of 1 or more, got '" + text + "'";
    },
    "INT >= 1");
const CLI::Validator kZeroOrMore(
    [](const std::string& text) {
      const auto v = dssi::runner::parse_number(text);
      return v && *v >= 0 && *v == std::floor(*v) ? std::string() : "expected a whole number of 0 or more, got '" + text + "'";
    },
    "INT >= 0");
const CLI::Validator kPositiveSeconds(
    [](const std::string& text) {
      const auto v = dssi::runner::parse_number(text);
      return v && *v > 0 ? std::string() : "expected a positive number of seconds, got '" + text + "'";
    },
    "T > 0");

}  // namespace

int main(int argc, char** argv) {
  // glibc raises its mmap threshold each time a large block is freed, so after the first
  // contact-list rebuild the lists' arrays (megabytes each) come from the heap and what a rebuild
  // frees stays resident behind live blocks. A fixed threshold keeps every large array mapped on
  // its own and returned when freed: 1,000,000 disks held 377 B each at the end of a run with
  // rebuilds, 294 B with this (docs/performance.md, memory).
  mallopt(M_MMAP_THRESHOLD, 1 << 20);
  CLI::App app{"dssi: discrete element simulation of dynamic soil-structure interaction"};
  app.set_version_flag("--version", DSSI_VERSION);
  app.require_subcommand(1);

  std::string scene;
  dssi::runner::RunOptions opt;
  auto* run = app.add_subcommand("run", "run one scene file");
  std::string resume_dir;
  auto* scene_opt = run->add_option("scene", scene, "scene file (YAML)")->check(CLI::ExistingFile);
  auto* out_opt = run->add_option("-o,--out", opt.out, "output directory");
  run->add_option("--checkpoint-every", opt.checkpoint_every,
                  "write DIR/checkpoint.csv every T simulated seconds, to resume from")->check(kPositiveSeconds);
  auto* resume_opt = run->add_option("--resume", resume_dir, "go on from DIR/checkpoint.csv of an interrupted run")
                         ->check(CLI::ExistingDirectory);
  resume_opt->excludes(scene_opt)->excludes(out_opt);
  run->add_option("-t,--threads", opt.threads, "engine threads (default: OpenMP's)")->check(kZeroOrMore);
  run->add_flag("--fixed-threads", opt.fixed_threads,
                "run at --threads throughout, even where 1 thread would be faster (benchmarks)");
  run->add_flag("--generic-kernel", opt.generic_kernel,
                "run the contact kernel with every slot compiled in (for benchmarks)");
  run->add_option("--lanes", opt.lanes,
                  "the contact kernel's SIMD lanes: auto (the default: the widest this CPU has, from AVX2 up, on the "
                  "contact lists where they pay), scalar, or sse2, avx2 or avx512 on every step; the same results in each")
      ->check(CLI::IsMember({"auto", "scalar", "sse2", "avx2", "avx512"}));

  auto* models = app.add_subcommand("models", "list the contact models and the scene keys of each (Markdown)");

  auto* matrix = app.add_subcommand("matrix", "experiment matrices: many runs of one scene, collected into tables");
  matrix->require_subcommand(1);
  std::string mfile, mdir, shard = "0/1", stage = "all";
  mx::MatrixRunOptions mopt;
  mx::SlurmOptions sopt;
  auto* plan_cmd = matrix->add_subcommand("plan", "list the jobs of a matrix file, with their ids");
  plan_cmd->add_option("matrix", mfile, "matrix file (YAML)")->required()->check(CLI::ExistingFile);
  auto* mrun = matrix->add_subcommand("run", "run the jobs of a matrix (finished ones are skipped)");
  mrun->add_option("matrix", mfile, "matrix file (YAML)")->required()->check(CLI::ExistingFile);
  mrun->add_option("-o,--out", mopt.out, "output directory")->required();
  mrun->add_option("-j,--jobs", mopt.jobs, "jobs at once (default: the cores / threads)")->check(kAtLeastOne);
  mrun->add_option("-t,--threads", mopt.threads, "engine threads per job (default: 1 per job when all cores have "
                                                 "one; the free cores when fewer jobs are ready)")->check(kAtLeastOne);
  mrun->add_option("--shard", shard, "run only share i of n of the jobs (i/n, 0 <= i < n)");
  mrun->add_option("--stage", stage, "all, needs (prerequisites only) or jobs (the matrix's jobs only)")
      ->check(CLI::IsMember({"all", "needs", "jobs"}));
  mrun->add_flag("--retry-failed", mopt.retry_failed, "run failed jobs again (by default they count as finished)");
  mrun->add_option("--checkpoint-every", mopt.checkpoint_every,
                   "each job checkpoints every T simulated seconds; an interrupted job resumes from its last")
      ->check(kPositiveSeconds);
  auto* status = matrix->add_subcommand("status", "which jobs of a matrix run are finished, failed or left");
  status->add_option("dir", mdir, "output directory of `dssi matrix run`")->required()->check(CLI::ExistingDirectory);
  auto* collect = matrix->add_subcommand("collect", "build results.csv, results.jsonl and the summary tables");
  collect->add_option("dir", mdir, "output directory of `dssi matrix run` (all shards)")->required()->check(CLI::ExistingDirectory);
  auto* submit = matrix->add_subcommand("submit", "run a matrix on a cluster as Slurm job arrays");
  submit->add_option("matrix", mfile, "matrix file (YAML)")->required()->check(CLI::ExistingFile);
  submit->add_option("-o,--out", mopt.out, "output directory, on a file system every node sees")->required();
  bool slurm = false;
  submit->add_flag("--slurm", slurm, "submit with sbatch (the only scheduler supported)")->required();
  submit->add_option("--cpus-per-task", sopt.cpus_per_task, "cores (engine threads) per array task")->check(kAtLeastOne);
  submit->add_option("--max-tasks", sopt.max_tasks, "array tasks per stage (default: one per job)")->check(kAtLeastOne);
  submit->add_option("--partition", sopt.partition, "Slurm partition");
  submit->add_option("--time", sopt.time, "time limit per array task (sbatch --time)");
  submit->add_option("--account", sopt.account, "Slurm account");
  submit->add_option("--sbatch", sopt.extra, "a further sbatch option, e.g. --sbatch=--mem=4G (repeatable)");
  submit->add_flag("--dry-run", sopt.dry_run, "write the sbatch scripts without submitting them");
  submit->add_flag("--retry-failed", sopt.retry_failed, "run failed jobs again");
  submit->add_option("--checkpoint-every", sopt.checkpoint_every,
                     "each job checkpoints every T simulated seconds: a task stopped at its time limit resumes when resubmitted")
      ->check(kPositiveSeconds);

  // usage errors exit 2 with the dssi: prefix, as the README says; --help and --version exit 0
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::cerr << "dssi: " << e.what() << " (dssi --help lists the commands and options)\n";
    return 2;
  }
  try {
    if (*run) {
      if (resume_dir.empty() && (scene.empty() || opt.out.empty()))
        throw dssi::runner::InputError("run: give a scene file and -o DIR, or --resume DIR");
      const auto outcome = resume_dir.empty() ? dssi::runner::run_scene(dssi::runner::load_scene_file(scene), opt)
                                              : dssi::runner::resume_run(resume_dir, opt);
      if (outcome.interrupted_by) return 128 + outcome.interrupted_by;
      return outcome.ok ? 0 : 1;
    }
    if (*models) {
      fmt::print("{}", dssi::runner::contact_model_table());
      return 0;
    }
    if (*status) {
      fmt::print("{}", mx::matrix_status(mdir));
      return 0;
    }
    if (*collect) {
      const auto rep = mx::collect_matrix(mdir);
      fmt::print("{}", rep.tables_markdown);
      fmt::print("wrote {0}/results.csv, {0}/results.jsonl and {0}/tables.md\n", mdir);
      return rep.pending > 0 ? 3 : 0;
    }
    const auto spec = mx::load_matrix_file(mfile);
    auto plan = mx::make_plan(spec);
    mx::check_job_scenes(plan);
    if (*plan_cmd) {
      print_plan(plan);
      return 0;
    }
    if (*submit) {
      if (mx::plan_finished(plan, mopt.out, sopt.retry_failed)) {
        fmt::print("every job of {} in {} has finished{}: nothing submitted\n", spec.name, mopt.out.string(),
                   sopt.retry_failed ? " ok" : " (--retry-failed runs the failed ones again)");
        return 0;
      }
      const auto rep = mx::submit_slurm(plan, mfile, mopt.out, self_exe(), sopt);
      for (const auto& f : rep.scripts) fmt::print("wrote {}\n", f.string());
      if (!rep.slurm_ids.empty()) {
        std::string ids;
        for (const auto& id : rep.slurm_ids) ids += (ids.empty() ? "" : " ") + id;
        fmt::print("submitted Slurm jobs {} (the last collects the tables into {})\n", ids, mopt.out.string());
      }
      return 0;
    }
    if (*mrun) {
      mopt.exe = self_exe();
      mopt.shard = mx::parse_shard(shard);
      mopt.stage = stage == "needs" ? mx::Stage::needs : stage == "jobs" ? mx::Stage::jobs : mx::Stage::all;
      const auto rep = mx::run_matrix(plan, mopt);
      if (rep.interrupted) return 130;
      if (mx::plan_finished(plan, mopt.out)) {
        const auto c = mx::collect_matrix(mopt.out);
        fmt::print("{}", c.tables_markdown);
        fmt::print("results: {0}/results.csv ({1} ok, {2} failed)\n", mopt.out.string(), c.ok, c.failed);
      } else if (mopt.shard.count > 1 || mopt.stage != mx::Stage::all) {
        fmt::print("this share is done; run `dssi matrix collect {}` when every shard has finished\n", mopt.out.string());
      }
      return rep.failed > 0 ? 1 : 0;
    }
  } catch (const dssi::runner::InputError& e) {
    std::cerr << "dssi: " << e.what() << "\n";
    return 2;
  } catch (const dssi::runner::DirectoryInUse& e) {
    std::cerr << "dssi: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "dssi: error: " << e.what() << "\n";
    return 1;
  }
  return 0;
}

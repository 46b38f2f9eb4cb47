#pragma once
// A matrix expanded into jobs: the cartesian product of its axis blocks, each job's scene
// resolved, its prerequisites found (one job per distinct prerequisite scene) and every job given
// an id derived from what it runs.
#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "runner/json_writer.hpp"
#include "runner/matrix/expression.hpp"
#include "runner/matrix/matrix_file.hpp"

namespace dssi::runner::matrix {

struct Job {
  std::string id;
  std::string need;  // the prerequisite's name; empty for a job of the matrix itself
  std::vector<std::pair<std::string, std::string>> params;   // axis name, value as text
  std::vector<std::pair<std::string, std::string>> derived;  // derived column, value (known ones)
  std::vector<std::string> depends;                          // ids of prerequisite jobs
  YAML::Node scene;  // resolved, except the derived keys that wait for prerequisites' results
  std::vector<const Setting*> waiting;  // those derived keys
  std::map<std::string, Value> vars;    // the axis values its expressions see
  std::map<std::string, std::string> need_ids;  // prerequisite name -> job id
};

struct Plan {
  const MatrixSpec* spec = nullptr;
  std::vector<Job> jobs;  // prerequisites first, each after those it needs; then the matrix's jobs
};

// Throws InputError (file:line:key) when a job's scene cannot be resolved.
Plan make_plan(const MatrixSpec& spec);

// The job's scene with every derived key resolved from its prerequisites' results in
// `out`/jobs/<id>/, state files named relative to the job's directory; fills job.derived.
// Throws std::runtime_error when a prerequisite's result is missing.
std::string resolve_scene_text(Job& job, const std::filesystem::path& out);

// Reads every job scene that is already fully resolved with the scene reader, so that a bad value
// (a negative stiffness on one axis point) is reported before any job starts. Throws InputError.
void check_job_scenes(const Plan& plan);

// A job as a JSON object: id, need, params, derived, depends (plan.json and job.json).
void write_job(JsonWriter& j, const Job& job);

// The plan as JSON (DIR/plan.json): what `status` and `collect` read.
std::string plan_json(const Plan& plan);

std::filesystem::path job_dir(const std::filesystem::path& out, const std::string& id);

}  // namespace dssi::runner::matrix

#include "runner/matrix/collect.hpp"

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <optional>
#include <set>
#include <stdexcept>
#include <vector>

#include "runner/atomic_file.hpp"
#include "runner/json_writer.hpp"
#include "runner/matrix/job_summary.hpp"
#include "runner/matrix/matrix_file.hpp"
#include "runner/matrix/matrix_plan.hpp"
#include "runner/matrix/yaml_path.hpp"
#include "runner/text_number.hpp"

namespace dssi::runner::matrix {
namespace fs = std::filesystem;

namespace {

// A run's own figures; the *_time_s and per-second ones are the only columns that differ between
// two runs of the same matrix.
const std::vector<std::string> kRunColumns = {"particles",      "steps",           "simulated_time", "contact_list_builds",
                                              "setup_time_s",   "wall_time_s",     "stepping_time_s", "search_time_s",
                                              "forces_time_s",  "update_time_s",   "particle_steps_per_second"};

struct Row {
  std::string id, status, error;
  std::map<std::string, std::string> text;   // params and derived values
  std::map<std::string, double> number;      // results and run figures
};

struct PlanFile {
  std::string matrix;
  std::vector<std::string> axes, derived;
  YAML::Node tables, jobs;
};

PlanFile read_plan(const fs::path& dir) {
  const fs::path file = dir / "plan.json";
  if (!fs::exists(file))
    throw std::runtime_error(dir.string() + " holds no plan.json: not the output directory of `dssi matrix run`");
  const YAML::Node root = YAML::LoadFile(file.string());
  PlanFile p;
  p.matrix = root["matrix"].as<std::string>();
  for (const auto& a : root["axes"]) p.axes.push_back(a.as<std::string>());
  for (const auto& d : root["derived"]) p.derived.push_back(d.as<std::string>());
  p.tables = root["tables"];
  p.jobs = root["jobs"];
  return p;
}

std::string csv_field(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string q = "\"";
  for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

std::string number_text(double v) { return std::isfinite(v) ? shortest(v) : std::string(); }

std::vector<Row> read_rows(const fs::path& dir, const PlanFile& plan, std::set<std::string>& result_names) {
  std::vector<Row> rows;
  for (const auto& j : plan.jobs) {
    if (!j["need"].as<std::string>().empty()) continue;
    Row r;
    r.id = j["id"].as<std::string>();
    for (const auto& kv : j["params"]) r.text[kv.first.as<std::string>()] = kv.second.as<std::string>();
    YAML::Node derived = j["derived"];
    const fs::path jd = job_dir(dir, r.id);
    if (fs::exists(jd / "job.json")) {
      try {
        derived = YAML::LoadFile((jd / "job.json").string())["derived"];
      } catch (const YAML::Exception&) {
      }
    }
    for (const auto& kv : derived) r.text[kv.first.as<std::string>()] = kv.second.as<std::string>();
    if (const auto s = read_job_summary(jd)) {
      r.status = s->status;
      r.error = s->error;
      for (const auto& [k, v] : s->results) {
        r.number[k] = v;
        result_names.insert(k);
      }
      for (const auto& k : kRunColumns)
        if (auto it = s->numbers.find(k); it != s->numbers.end()) r.number[k] = it->second;
    } else {
      r.status = "pending";
    }
    rows.push_back(std::move(r));
  }
  return rows;
}

struct Stats {
  std::size_t n = 0;
  double mean = NAN, sd = NAN;
};

Stats stats(const std::vector<double>& v) {
  Stats s;
  for (double x : v)
    if (std::isfinite(x)) ++s.n;
  if (s.n == 0) return s;
  double sum = 0;
  for (double x : v)
    if (std::isfinite(x)) sum += x;
  s.mean = sum / static_cast<double>(s.n);
  if (s.n > 1) {
    double q = 0;
    for (double x : v)
      if (std::isfinite(x)) q += (x - s.mean) * (x - s.mean);
    s.sd = std::sqrt(q / static_cast<double>(s.n - 1));
  }
  return s;
}

double as_number(const std::string& s) { return parse_number(s).value_or(NAN); }

std::string value_of(const Row& r, const std::string& col) {
  if (auto it = r.text.find(col); it != r.text.end()) return it->second;
  if (auto it = r.number.find(col); it != r.number.end()) return number_text(it->second);
  return {};
}

struct TableOut {
  std::string csv, markdown;
};

// One summary table: rows grouped by (by..., x), each y as mean, standard deviation and count of
// the finished replicates; then per `by` group the stabilisation point and the peak.
TableOut make_table(const YAML::Node& t, const std::vector<Row>& rows) {
  const std::string name = t["name"].as<std::string>(), x = t["x"].as<std::string>();
  std::vector<std::string> ys, by;
  for (const auto& y : t["y"]) ys.push_back(y.as<std::string>());
  for (const auto& b : t["by"]) by.push_back(b.as<std::string>());
  const std::string stabilise = t["stabilise"].as<std::string>(), peak = t["peak"].as<std::string>();
  const double tol = t["tolerance"].as<double>();

  // group -> x -> y -> values
  std::map<std::vector<std::string>, std::map<double, std::map<std::string, std::vector<double>>>> g;
  for (const auto& r : rows) {
    if (r.status != "ok") continue;
    std::vector<std::string> key;
    for (const auto& b : by) key.push_back(value_of(r, b));
    const double xv = as_number(value_of(r, x));
    if (!std::isfinite(xv)) continue;
    auto& cell = g[key][xv];
    for (const auto& y : ys) cell[y].push_back(as_number(value_of(r, y)));
  }
  TableOut out;
  std::string header;
  for (const auto& b : by) header += csv_field(b) + ",";
  header += csv_field(x) + ",n";
  std::string md_header = "|";
  for (const auto& b : by) md_header += " " + b + " |";
  md_header += " " + x + " | n |";
  for (const auto& y : ys) {
    header += "," + csv_field(y + "_mean") + "," + csv_field(y + "_sd");
    md_header += " " + y + " (mean) | sd |";
  }
  out.csv = header + "\n";
  out.markdown = "### " + name + "\n\n" + md_header + "\n|" ;
  for (std::size_t c = 0; c < by.size() + 2 + 2 * ys.size(); ++c) out.markdown += "---|";
  out.markdown += "\n";
  std::string notes;
  for (const auto& [key, by_x] : g) {
    std::vector<double> xs;
    std::map<std::string, std::vector<double>> means;
    for (const auto& [xv, cells] : by_x) {
      std::string line, md = "|";
      for (const auto& k : key) line += csv_field(k) + ",", md += " " + k + " |";
      std::size_t n = 0;
      std::string rest, md_rest;
      for (const auto& y : ys) {
        const Stats s = stats(cells.at(y));
        n = std::max(n, s.n);
        rest += fmt::format(",{},{}", number_text(s.mean), number_text(s.sd));
        md_rest += fmt::format(" {} | {} |", std::isfinite(s.mean) ? fmt::format("{:.5g}", s.mean) : "-",
                               std::isfinite(s.sd) ? fmt::format("{:.2g}", s.sd) : "-");
        means[y].push_back(s.mean);
      }
      xs.push_back(xv);
      out.csv += line + number_text(xv) + "," + std::to_string(n) + rest + "\n";
      out.markdown += md + " " + fmt::format("{:.6g}", xv) + " | " + std::to_string(n) + " |" + md_rest + "\n";
    }
    std::string group;
    for (std::size_t b = 0; b < by.size(); ++b) group += (group.empty() ? " (" : ", ") + by[b] + " = " + key[b];
    if (!group.empty()) group += ")";
    if (!stabilise.empty() && means.count(stabilise) && !xs.empty()) {
      const auto& m = means[stabilise];
      const double ref = m.back();
      std::optional<double> stable;
      for (std::size_t k = m.size(); k-- > 0;) {
        if (!(std::fabs(m[k] - ref) <= tol * std::fabs(ref))) break;
        stable = xs[k];
      }
      notes += fmt::format("- {}{}: within {:g} % of its value at {} = {:g} ({:.5g}) from {} = {}\n", stabilise, group,
                           100 * tol, x, xs.back(), ref, x, stable ? fmt::format("{:g}", *stable) : "-");
    }
    if (!peak.empty() && means.count(peak) && !xs.empty()) {
      const auto& m = means[peak];
      std::size_t k = 0;
      for (std::size_t i = 1; i < m.size(); ++i)
        if (m[i] > m[k]) k = i;
      double xp = xs[k], yp = m[k];
      if (k > 0 && k + 1 < m.size()) {
        // vertex of the parabola through the three points around the largest
        const double x0 = xs[k - 1], x1 = xs[k], x2 = xs[k + 1], y0 = m[k - 1], y1 = m[k], y2 = m[k + 1];
        const double d = (x0 - x1) * (x0 - x2) * (x1 - x2);
        const double a = (x2 * (y1 - y0) + x1 * (y0 - y2) + x0 * (y2 - y1)) / d;
        const double b = (x2 * x2 * (y0 - y1) + x1 * x1 * (y2 - y0) + x0 * x0 * (y1 - y2)) / d;
        if (a < 0) {
          xp = -b / (2 * a);
          yp = y1 + a * (xp - x1) * (xp - x1) + (2 * a * x1 + b) * (xp - x1);
        }
      }
      notes += fmt::format("- peak of {}{}: {:.5g} at {} = {:.5g} (largest sampled: {:.5g} at {:g})\n", peak, group, yp,
                           x, xp, m[k], xs[k]);
    }
  }
  if (!notes.empty()) out.markdown += "\n" + notes;
  return out;
}

}  // namespace

CollectReport collect_matrix(const fs::path& dir) {
  const PlanFile plan = read_plan(dir);
  std::set<std::string> result_names;
  const std::vector<Row> rows = read_rows(dir, plan, result_names);
  CollectReport rep;
  rep.rows = rows.size();
  std::vector<std::string> cols = {"job_id"};
  cols.insert(cols.end(), plan.axes.begin(), plan.axes.end());
  cols.insert(cols.end(), plan.derived.begin(), plan.derived.end());
  cols.push_back("status");
  cols.insert(cols.end(), result_names.begin(), result_names.end());
  cols.insert(cols.end(), kRunColumns.begin(), kRunColumns.end());
  cols.push_back("error");
  std::string csv;
  for (std::size_t c = 0; c < cols.size(); ++c) csv += (c ? "," : "") + csv_field(cols[c]);
  csv += "\n";
  std::string jsonl;
  for (const auto& r : rows) {
    rep.ok += r.status == "ok";
    rep.failed += r.status == "failed";
    rep.pending += r.status == "pending";
    JsonWriter j(true);
    j.begin_object();
    for (std::size_t c = 0; c < cols.size(); ++c) {
      const std::string& col = cols[c];
      std::string v;
      if (col == "job_id") v = r.id;
      else if (col == "status") v = r.status;
      else if (col == "error") v = r.error;
      else v = value_of(r, col);
      // one line per row, for spreadsheets: a multi-line error is joined
      std::string cell = v;
      for (auto p = cell.find('\n'); p != std::string::npos; p = cell.find('\n', p)) cell.replace(p, 1, " | ");
      csv += (c ? "," : "") + csv_field(cell);
      const bool numeric = r.number.count(col) || (r.text.count(col) && is_number(v));
      if (r.number.count(col)) j.field(col, r.number.at(col));
      else if (numeric) j.field(col, parse_number(v).value_or(NAN));
      else if (col == "error" && v.empty()) continue;
      else j.field(col, v);
    }
    j.end_object();
    csv += "\n";
    jsonl += j.str();
  }
  write_file_atomically(dir / "results.csv", csv);
  write_file_atomically(dir / "results.jsonl", jsonl);
  std::string md = "# " + plan.matrix + ": summary tables\n\n" +
                   fmt::format("{} jobs: {} ok, {} failed, {} not run yet.\n\n", rep.rows, rep.ok, rep.failed, rep.pending);
  if (plan.tables && plan.tables.size() > 0) {
    fs::create_directories(dir / "tables");
    for (const auto& t : plan.tables) {
      const TableOut o = make_table(t, rows);
      write_file_atomically(dir / "tables" / (t["name"].as<std::string>() + ".csv"), o.csv);
      md += o.markdown + "\n";
    }
  }
  write_file_atomically(dir / "tables.md", md);
  rep.tables_markdown = md;
  return rep;
}

std::string matrix_status(const fs::path& dir) {
  const PlanFile plan = read_plan(dir);
  std::size_t needs = 0, needs_done = 0, jobs = 0, ok = 0, failed = 0, started = 0;
  std::string failures;
  for (const auto& j : plan.jobs) {
    const std::string id = j["id"].as<std::string>();
    const bool is_need = !j["need"].as<std::string>().empty();
    const auto s = read_job_summary(job_dir(dir, id));
    (is_need ? needs : jobs) += 1;
    if (!s) {
      started += fs::exists(job_dir(dir, id) / "scene.yaml");
      continue;
    }
    if (is_need) needs_done += 1;
    else if (s->status == "ok") ++ok;
    if (s->status != "ok") {
      failed += !is_need;
      failures += fmt::format("  {} failed: {}\n", id, s->error);
    }
  }
  std::string out = fmt::format("matrix {} in {}\n", plan.matrix, dir.string());
  if (needs > 0) out += fmt::format("  prerequisites: {} of {} finished\n", needs_done, needs);
  out += fmt::format("  jobs: {} of {} ok, {} failed, {} to run", ok, jobs, failed, jobs - ok - failed);
  if (started > 0) out += fmt::format(" ({} started and unfinished: interrupted, or running now)", started);
  out += "\n" + failures;
  return out;
}

}  // namespace dssi::runner::matrix

// `analysis: {uplift: ...}`: lift-offs and re-contacts of a foundation from a contacts.<a>.<b> count.
#include "runner/study/study.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <map>

#include "runner/analysis/elastic.hpp"
#include "runner/analysis/frequency.hpp"
#include "runner/analysis/repose.hpp"
#include "runner/analysis/settlement.hpp"
#include "runner/analysis/uplift.hpp"
#include "runner/atomic_file.hpp"

namespace dssi::runner {
namespace {

using YAML::Node;

struct UpliftSpec {
  std::size_t column = 0;  // a contacts.<a>.<b> quantity
  double reference_time = 0;
};

std::vector<StudyResult> evaluate(const UpliftSpec& s, const StudyInputs& in) {
  [[maybe_unused]] const World& w = in.world;
  [[maybe_unused]] const Particles& p = w.particles();
  [[maybe_unused]] const SeriesRecorder& series = in.series;
  [[maybe_unused]] const auto& snapshots = in.snapshots;
  [[maybe_unused]] const std::string& dir = in.dir;
  std::vector<StudyResult> out;
  const auto e = analysis::detect_uplift(series.times(), series.column(s.column), s.reference_time);
  out.push_back({"lift_offs", "-", static_cast<double>(e.lift_off.size()), std::nullopt, std::nullopt});
  out.push_back({"first_lift_off", "s", e.lift_off.empty() ? NAN : e.lift_off.front(), std::nullopt, std::nullopt});
  out.push_back({"first_re_contact", "s", e.re_contact.empty() ? NAN : e.re_contact.front(), std::nullopt, std::nullopt});
  out.push_back({"time_airborne", "s", e.time_airborne, std::nullopt, std::nullopt});
  out.push_back({"min_contact_fraction", "-", e.min_contact_fraction, std::nullopt, std::nullopt});
  return out;
}

Study make_study(const UpliftSpec& spec) {
  Study study;
  study.evaluate = [spec](const StudyInputs& in) { return evaluate(spec, in); };
  return study;
}

}  // namespace

std::optional<Study> read_uplift(SectionReader& r, const Node& n, const std::string& p) {
  YamlReader& in_ = r.in();
  UpliftSpec u;
  const auto c = r.column(n, p, "quantity");
  u.reference_time = r.time_in_run(n, p, "reference_time");
  if (!c) return std::nullopt;
  u.column = *c;
  return make_study(u);
}

}  // namespace dssi::runner

// `analysis: {uplift: ...}`: lift-offs and re-contacts of a foundation from a contacts.<a>.<b>
// count.
#include "runner/study/study.hpp"

#include <cmath>

#include "runner/analysis/uplift.hpp"

namespace dssi::runner {
namespace {

using YAML::Node;

struct UpliftSpec {
  std::size_t column = 0;  // a contacts.<a>.<b> quantity
  double reference_time = 0;
};

std::vector<StudyResult> results_of(const UpliftSpec& s, const StudyInputs& in) {
  const SeriesRecorder& series = in.series;
  std::vector<StudyResult> out;
  const auto e = analysis::detect_uplift(series.times(), series.column(s.column), s.reference_time);
  out.push_back({"lift_offs", "-", static_cast<double>(e.lift_off.size()), std::nullopt, std::nullopt});
  out.push_back({"first_lift_off", "s", e.lift_off.empty() ? NAN : e.lift_off.front(), std::nullopt, std::nullopt});
  out.push_back({"first_re_contact", "s", e.re_contact.empty() ? NAN : e.re_contact.front(), std::nullopt, std::nullopt});
  out.push_back({"time_airborne", "s", e.time_airborne, std::nullopt, std::nullopt});
  out.push_back({"min_contact_fraction", "-", e.min_contact_fraction, std::nullopt, std::nullopt});
  return out;
}

}  // namespace

std::optional<Study> read_uplift(SectionReader& r, const Node& n, const std::string& p) {
  UpliftSpec u;
  const auto c = r.column(n, p, "quantity");
  u.reference_time = r.time_in_run(n, p, "reference_time");
  if (!c) return std::nullopt;
  u.column = *c;
  return make_study(u, results_of);
}

}  // namespace dssi::runner

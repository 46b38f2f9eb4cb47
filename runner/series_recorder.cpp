#include "runner/series_recorder.hpp"

#include <fmt/format.h>

#include "runner/quantity.hpp"

namespace dssi::runner {

SeriesRecorder::SeriesRecorder(const RunSpec& spec, const World& /*w*/, const std::filesystem::path& file)
    : spec_(spec), file_(file), columns_(spec.quantities.size()) {
  std::string header = "time";
  for (const auto& q : spec_.quantities) header += "," + q.column;
  // Forces and energies are for a slab of this thickness (2D: per metre when it is 1 m).
  header += ",thickness_m\n";
  file_.write(header);
}

void SeriesRecorder::record(const World& w) {
  line_ = fmt::format("{}", w.time());
  times_.push_back(w.time());
  for (std::size_t k = 0; k < spec_.quantities.size(); ++k) {
    const double v = evaluate(spec_.quantities[k], w);
    columns_[k].push_back(v);
    line_ += fmt::format(",{}", v);
  }
  line_ += fmt::format(",{}\n", w.scene().thickness);
  file_.write(line_);
}

}  // namespace dssi::runner

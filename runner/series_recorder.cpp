#include "runner/series_recorder.hpp"

#include <fmt/format.h>

#include <cstdlib>
#include <stdexcept>

#include "runner/quantity.hpp"
#include "runner/text_number.hpp"

namespace dssi::runner {

std::string SeriesRecorder::header() const {
  std::string header = "time";
  for (const auto& q : spec_.quantities) header += "," + q.column;
  // Forces and energies are for a slab of this thickness (2D: per metre when it is 1 m).
  return header + ",thickness_m\n";
}

SeriesRecorder::SeriesRecorder(const RunSpec& spec, const World& /*w*/, const std::filesystem::path& file)
    : spec_(spec), file_(file), columns_(spec.quantities.size()) {
  file_.write(header());
}

SeriesRecorder::SeriesRecorder(const RunSpec& spec, const std::filesystem::path& file, const std::string& earlier,
                               std::size_t rows)
    : spec_(spec), file_(file), columns_(spec.quantities.size()) {
  const std::string head = header();
  if (earlier.compare(0, head.size(), head) != 0)
    throw std::runtime_error("the interrupted run's series has other columns than this scene records");
  std::size_t at = head.size();
  for (std::size_t r = 0; r < rows; ++r) {
    const std::size_t end = earlier.find('\n', at);
    if (end == std::string::npos)
      throw std::runtime_error(fmt::format("the interrupted run's series holds {} whole rows, the checkpoint counts {}", r, rows));
    const auto cells = split_cells(std::string_view(earlier).substr(at, end - at));
    if (cells.size() != spec.quantities.size() + 2) throw std::runtime_error(fmt::format("row {} of the interrupted run's series is not whole", r + 1));
    std::vector<double> v;
    for (std::size_t k = 0; k + 1 < cells.size(); ++k) {
      // values print as "{}" writes them: nan and inf included, read back exactly
      const std::string cell(cells[k]);
      char* stop = nullptr;
      const double x = std::strtod(cell.c_str(), &stop);
      if (stop != cell.c_str() + cell.size()) throw std::runtime_error(fmt::format("row {} of the interrupted run's series: '{}' is not a number", r + 1, cell));
      v.push_back(x);
    }
    times_.push_back(v[0]);
    for (std::size_t q = 0; q < columns_.size(); ++q) columns_[q].push_back(v[q + 1]);
    at = end + 1;
  }
  file_.write(std::string_view(earlier).substr(0, at));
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

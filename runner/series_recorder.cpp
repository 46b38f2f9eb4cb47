#include "runner/series_recorder.hpp"

#include <fmt/format.h>

#include "engine/stability.hpp"

#include <algorithm>
#include <limits>

namespace dssi::runner {
namespace {

double field_of(const Particles& p, std::size_t i, Field f) {
  switch (f) {
    case Field::x: return p.x[i];
    case Field::y: return p.y[i];
    case Field::vx: return p.vx[i];
    case Field::vy: return p.vy[i];
    case Field::omega: return p.omega[i];
    case Field::theta: return p.theta[i];
    case Field::ux: return p.x[i] - p.x0[i];
    case Field::uy: return p.y[i] - p.y0[i];
    case Field::fx: return p.fx[i];
    case Field::fy: return p.fy[i];
    case Field::torque: return p.torque[i];
    case Field::height:
    case Field::width: return 0;  // group extents, computed over the group below
  }
  return 0;
}

// Extent of a group along y (height) or x (width), from the disks' outer edges.
double extent(const Particles& p, std::span<const std::uint32_t> members, Field f) {
  if (members.empty()) return 0;
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (auto i : members) {
    const double c = f == Field::height ? p.y[i] : p.x[i];
    lo = std::min(lo, c - p.radius[i]);
    hi = std::max(hi, c + p.radius[i]);
  }
  return hi - lo;
}

bool is_resultant(Field f) { return f == Field::fx || f == Field::fy || f == Field::torque; }

}  // namespace

namespace {
template <class Keep>
std::size_t count_touching(const World& w, Keep keep) {
  std::size_t n = 0;
  for_each_touching(w.particles(), w.contacts(), [&](std::uint32_t i, std::uint32_t j, std::uint32_t, double) {
    n += keep(i, j) ? 1 : 0;
  });
  return n;
}
}  // namespace

std::size_t touching_contacts(const World& w) {
  return count_touching(w, [](std::uint32_t, std::uint32_t) { return true; });
}

std::size_t touching_contacts_between(const World& w, std::size_t a, std::size_t b) {
  const auto& g = w.particles().group;
  return count_touching(w, [&](std::uint32_t i, std::uint32_t j) {
    return (g[i] == a && g[j] == b) || (g[i] == b && g[j] == a);
  });
}

double evaluate(const Quantity& q, const World& w) {
  const Particles& p = w.particles();
  switch (q.kind) {
    case Quantity::Kind::kinetic_energy:
      return kinetic_energy(p);
    case Quantity::Kind::potential_energy: {
      const Gravity g = w.scene().gravity;
      double e = 0;
      for (std::size_t i = 0; i < p.size(); ++i)
        if (!p.fixed[i]) e -= p.mass[i] * (g.x * p.x[i] + g.y * p.y[i]);
      return e;
    }
    case Quantity::Kind::contacts: return static_cast<double>(touching_contacts(w));
    case Quantity::Kind::bonds: return static_cast<double>(w.bonds().size());
    // the blow-up watch's measure: deepest overlap over its pair's pass-through depth
    case Quantity::Kind::max_overlap: return deepest_overlap(p, w.contacts()).ratio;
    case Quantity::Kind::contacts_between:
      return static_cast<double>(touching_contacts_between(w, q.index, q.index2));
    case Quantity::Kind::particle: return field_of(p, q.index, q.field);
    case Quantity::Kind::group: {
      const auto m = w.groups().of(q.index);
      if (q.field == Field::height || q.field == Field::width) return extent(p, m, q.field);
      double s = 0;
      for (auto i : m) s += field_of(p, i, q.field);
      return is_resultant(q.field) || m.empty() ? s : s / static_cast<double>(m.size());
    }
  }
  return 0;
}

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

#include "engine/stability.hpp"

#include "engine/contact_list.hpp"
#include "engine/parallel.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace dssi {

CriticalStep critical_time_step(const Particles& p, const PairTable& table,
                                const std::vector<std::uint8_t>& kinematic, const std::vector<bool>& in_contact) {
  using namespace contact;
  const std::size_t nm = table.n;
  constexpr double inf = std::numeric_limits<double>::infinity();
  std::vector<double> m_min(nm, inf), q_max(nm, 0.0), r_light(nm, 0.0);
  for (std::size_t i = 0; i < p.size(); ++i) {
    const auto a = p.material[i];
    if (p.fixed[i] || (!kinematic.empty() && kinematic[i])) continue;
    if (p.mass[i] < m_min[a]) {
      m_min[a] = p.mass[i];
      r_light[a] = p.radius[i];
    }
    q_max[a] = std::max(q_max[a], p.radius[i] * p.radius[i] / p.inertia[i]);
  }
  CriticalStep best;
  best.dt = inf;
  for (std::size_t a = 0; a < nm; ++a) {
    if (m_min[a] == inf) continue;  // no free particle of this material
    for (std::size_t b = 0; b < nm; ++b) {
      if (!in_contact[b]) continue;
      const ContactParams& c = table(a, b);
      // damping ratios are those of the pair mode of two such particles (m_eff = m / 2): the
      // larger ratio gives the smaller stable step
      const double m_eff = 0.5 * m_min[a];
      auto bound = [&]<class M>() { return M::bound(c.get<M>(), r_light[a], m_eff); };
      const StiffnessBound normal = visit<NormalModels>(c.runs[kNormal], bound);
      // a bond keeps its tangential spring whether or not the contact law would slip
      const std::uint8_t t_model = c.bonded() ? c.model[kTangential] : c.runs[kTangential];
      const bool tangential = t_model != 0;
      double w2 = 6.0 * normal.stiffness / m_min[a];
      double zeta = normal.damping_ratio;
      if (tangential) {
        const StiffnessBound t = visit<TangentialModels>(t_model, bound);
        w2 += 12.0 * t.stiffness * q_max[a];
        zeta = std::max(zeta, t.damping_ratio);
      }
      const double k_roll = visit<RollingModels>(c.runs[kRolling], [&]<class M>() { return M::spring(c.get<M>()); });
      if (k_roll > 0) w2 += 6.0 * k_roll * q_max[a];
      if (w2 <= 0) continue;
      const double w = std::sqrt(w2);
      const double dt = 2 * (std::sqrt(1 + zeta * zeta) - zeta) / w;
      if (dt < best.dt) {
        best = {dt, w, zeta, static_cast<std::uint16_t>(a), static_cast<std::uint16_t>(b)};
      }
    }
  }
  return best;
}

double pass_through_depth(const Particles& p, std::size_t i, std::size_t j) {
  if (p.fixed[i]) return p.radius[j];
  if (p.fixed[j]) return p.radius[i];
  return std::min(p.radius[i], p.radius[j]);
}

Overlap deepest_overlap(const Particles& p, const ContactList& list) {
  Overlap worst;
  for_each_touching(p, list, [&](std::uint32_t i, std::uint32_t j, std::uint32_t, double d2) {
    const double depth = p.radius[i] + p.radius[j] - std::sqrt(d2);
    const double ratio = depth / pass_through_depth(p, i, j);
    if (ratio > worst.ratio) worst = {i, j, depth, ratio};
  });
  return worst;
}

Overlap deepest_initial_overlap(const Particles& p, const ContactList& list, std::size_t restored,
                                const std::vector<std::uint32_t>& ids) {
  Overlap worst;
  for_each_touching(p, list, [&](std::uint32_t i, std::uint32_t j, std::uint32_t, double d2) {
    if ((p.fixed[i] && p.fixed[j]) || (ids[i] < restored && ids[j] < restored)) return;
    const double depth = p.radius[i] + p.radius[j] - std::sqrt(d2);
    const double ratio = depth / pass_through_depth(p, i, j);
    if (ratio > worst.ratio) worst = {i, j, depth, ratio};
  });
  return worst;
}

std::optional<std::size_t> first_non_finite(const Particles& p, int threads) {
  const std::size_t n = p.size();
  std::size_t first = n;
  auto finite = [&p](std::size_t i) { return std::isfinite(p.x[i] + p.y[i] + p.vx[i] + p.vy[i] + p.omega[i] + p.theta[i]); };
  if (run_parallel(n, threads)) {
#pragma omp parallel for schedule(static) reduction(min : first) num_threads(thread_count(threads))
    for (std::size_t i = 0; i < n; ++i)
      if (!finite(i)) first = std::min(first, i);
  } else {
    for (std::size_t i = 0; i < n && first == n; ++i)
      if (!finite(i)) first = i;
  }
  if (first == n) return std::nullopt;
  return first;
}

}  // namespace dssi

#include "engine/loads.hpp"

#include <bit>
#include <cstdint>

namespace dssi {

std::vector<std::uint32_t> group_sizes(const GroupIndex& groups) {
  std::vector<std::uint32_t> sizes(groups.groups());
  for (std::size_t g = 0; g < sizes.size(); ++g) sizes[g] = static_cast<std::uint32_t>(groups.of(g).size());
  return sizes;
}

void evaluate_loads(const std::vector<GroupLoad>& loads, const std::vector<std::uint32_t>& sizes,
                    double t, StepLoads& out) {
  out.fx.assign(sizes.size(), 0.0);
  out.fy.assign(sizes.size(), 0.0);
  out.torque.assign(sizes.size(), 0.0);
  for (const auto& l : loads) {
    const double share = l.per_particle || sizes[l.group] == 0 ? 1.0 : 1.0 / sizes[l.group];
    out.fx[l.group] += l.fx(t) * share;
    out.fy[l.group] += l.fy(t) * share;
    out.torque[l.group] += l.torque(t) * share;
  }
  const auto same_bits = [](double a, double b) { return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b); };
  out.uniform = true;
  for (std::size_t g = 1; g < sizes.size(); ++g)
    out.uniform = out.uniform && same_bits(out.fx[g], out.fx[0]) && same_bits(out.fy[g], out.fy[0]) &&
                  same_bits(out.torque[g], out.torque[0]);
}

void evaluate_motion(const std::vector<GroupMotion>& motions, std::size_t n_groups, double t,
                     double dt, StepMotion& out) {
  out.mask.assign(n_groups, 0);
  for (auto* v : {&out.vx, &out.vy, &out.omega, &out.ux, &out.uy}) v->assign(n_groups, 0.0);
  const double t_half = t + 0.5 * dt, t_next = t + dt;
  for (const auto& m : motions) {
    auto& mask = out.mask[m.group];
    if (m.x == MotionKind::velocity) { mask |= kMoveVx; out.vx[m.group] = m.fx(t_half); }
    if (m.x == MotionKind::displacement) { mask |= kMoveUx; out.ux[m.group] = m.fx(t_next); }
    if (m.y == MotionKind::velocity) { mask |= kMoveVy; out.vy[m.group] = m.fy(t_half); }
    if (m.y == MotionKind::displacement) { mask |= kMoveUy; out.uy[m.group] = m.fy(t_next); }
    if (m.rotation == MotionKind::velocity) { mask |= kMoveOmega; out.omega[m.group] = m.frot(t_half); }
  }
}

}  // namespace dssi

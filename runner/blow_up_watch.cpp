#include "runner/blow_up_watch.hpp"

#include <fmt/format.h>

namespace dssi::runner {

std::optional<std::string> BlowUpWatch::check(const World& w) {
  const double ratio_dt = w.dt() / w.critical_step().dt;
  const std::string where = fmt::format("blow-up at step {} (t = {:.6g} s)", w.step_count(), w.time());
  // the cause named is the one the run shows: an overlap it started with, or a dt near the
  // critical step; a dt well below it is said to be ruled out
  std::string cause_dt = ratio_dt > 0.5 ? fmt::format("dt too large for the stiffest contact (dt / critical = {:.3f})", ratio_dt)
                                        : fmt::format("not dt, at {:.3f} of the critical step; look for a stiffer contact than "
                                                      "the critical step was estimated for", ratio_dt);
  if (!initial_overlap_.empty()) cause_dt = initial_overlap_ + "; " + cause_dt;
  if (auto bad = first_non_finite(w.particles(), w.threads()))
    return fmt::format("{}: particle {} has a non-finite position or velocity; likely cause: {} or an extreme load",
                       where, w.id_of(*bad), cause_dt);
  const Overlap o = deepest_overlap(w.particles(), w.contacts());
  if (o.ratio > limits_.max_overlap) {
    const Particles& p = w.particles();
    const auto role = [&](std::size_t k) { return p.fixed[k] ? "fixed" : "free"; };
    return fmt::format(
        "{}: particles {} and {} overlap by {:.4g} m, {:.3g} of the depth at which one passes through the other "
        "({:.4g} m, limit {}); likely cause: a contact too soft for its load (overlap = force / k_n), {}, or a "
        "prescribed motion driving a particle into another (radii {:.4g} m {} and {:.4g} m {})",
        where, w.id_of(o.i), w.id_of(o.j), o.depth, o.ratio, pass_through_depth(p, o.i, o.j), limits_.max_overlap, cause_dt,
        p.radius[o.i], role(o.i), p.radius[o.j], role(o.j));
  }
  const double ke = kinetic_energy(w.particles());
  growing_ = (last_ke_ > 0 && ke > limits_.growth * last_ke_) ? growing_ + 1 : 0;
  last_ke_ = ke;
  if (growing_ >= limits_.intervals)
    return fmt::format(
        "{}: kinetic energy grew more than {}x in each of the last {} record intervals (now {:.4g} J): an "
        "unstable integration; likely cause: {}, or a contact much stiffer than the one the critical step "
        "was estimated for",
        where, limits_.growth, limits_.intervals, ke, cause_dt);
  return std::nullopt;
}

}  // namespace dssi::runner

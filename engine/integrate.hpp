#pragma once
// Leapfrog Verlet (seed paper section 2, after Sullivan 2011), fused with the force gather.
//
// For each particle, in one pass: total force at t_n = what the force pass left in fx (its own
// pairs' share and the shares of pairs within its block) + the slots of its pairs from earlier
// blocks in ascending slot order + its bonds + gravity + group loads;
// then the kick v_{n+1/2} = v_{n-1/2} + a_n dt, the prescribed velocities, and the drift
// x_{n+1} = x_n + v_{n+1/2} dt. Returns the largest squared displacement since the contact list
// was built, for the skin criterion (a max reduction, exact in any order).
#include <algorithm>
#include <cstdint>

#include "engine/parallel.hpp"
#include "engine/bond_list.hpp"
#include "engine/contact_list.hpp"
#include "engine/loads.hpp"
#include "engine/particles.hpp"

namespace dssi {

struct Gravity {
  double x = 0, y = 0;
};

template <bool kBonds, bool kMotion>
double integrate_leapfrog(Particles& p, const ContactList& list, const BondList& bonds,
                          const StepLoads& loads, const StepMotion& motion, Gravity g, double dt, int threads) {
  const auto n = static_cast<std::int64_t>(p.size());
  double max_d2 = 0;
  // particle i's update; returns its squared displacement since the list was built
  auto update = [&](std::int64_t ii) -> double {
    const auto i = static_cast<std::size_t>(ii);
    double fx = p.fx[i], fy = p.fy[i], t = p.torque[i];
    for (std::uint32_t k = list.by_partner_offset[i]; k < list.by_partner_offset[i + 1]; ++k) {
      const std::uint32_t c = list.by_partner[k];
      fx += list.fj_x[c];
      fy += list.fj_y[c];
      t += list.tj[c];
    }
    if constexpr (kBonds) {
      for (std::uint32_t k = bonds.p_offset[i]; k < bonds.p_offset[i + 1]; ++k) {
        const std::uint32_t e = bonds.p_entry[k], b = e >> 1;
        if (e & 1u) {  // i is the bond's j
          fx += bonds.fj_x[b];
          fy += bonds.fj_y[b];
          t += bonds.tj[b];
        } else {
          fx -= bonds.fj_x[b];
          fy -= bonds.fj_y[b];
          t += bonds.ti[b];
        }
      }
    }
    const auto grp = p.group[i];
    fx += p.mass[i] * g.x + loads.fx[grp];
    fy += p.mass[i] * g.y + loads.fy[grp];
    t += loads.torque[grp];
    p.fx[i] = fx;
    p.fy[i] = fy;
    p.torque[i] = t;

    double vx = p.vx[i] + fx * p.inv_mass[i] * dt;
    double vy = p.vy[i] + fy * p.inv_mass[i] * dt;
    double w = p.omega[i] + t * p.inv_inertia[i] * dt;
    std::uint8_t mask = 0;
    if constexpr (kMotion) {
      mask = p.fixed[i] ? 0 : motion.mask[grp];
      if (mask & kMoveVx) vx = motion.vx[grp];
      if (mask & kMoveVy) vy = motion.vy[grp];
      if (mask & kMoveOmega) w = motion.omega[grp];
      if (mask & kMoveUx) vx = (p.x0[i] + motion.ux[grp] - p.x[i]) / dt;
      if (mask & kMoveUy) vy = (p.y0[i] + motion.uy[grp] - p.y[i]) / dt;
    }
    p.vx[i] = vx;
    p.vy[i] = vy;
    p.omega[i] = w;
    p.x[i] += vx * dt;
    p.y[i] += vy * dt;
    p.theta[i] += w * dt;
    if constexpr (kMotion) {
      // a prescribed displacement is met exactly, not up to the rounding of (u - x) / dt * dt
      if (mask & kMoveUx) p.x[i] = p.x0[i] + motion.ux[grp];
      if (mask & kMoveUy) p.y[i] = p.y0[i] + motion.uy[grp];
    }
    const double ex = p.x[i] - list.x_built[i], ey = p.y[i] - list.y_built[i];
    return ex * ex + ey * ey;
  };
  if (run_parallel(p.size(), threads)) {
#pragma omp parallel for schedule(static) reduction(max : max_d2) num_threads(thread_count(threads))
    for (std::int64_t ii = 0; ii < n; ++ii) max_d2 = std::max(max_d2, update(ii));
  } else {
    for (std::int64_t ii = 0; ii < n; ++ii) max_d2 = std::max(max_d2, update(ii));
  }
  return max_d2;
}

}  // namespace dssi

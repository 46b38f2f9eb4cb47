#pragma once
// Leapfrog Verlet (seed paper section 2, after Sullivan 2011), fused with the force gather.
//
// For each particle: total force at t_n = what the force pass left in fx (its own pairs' share
// and the shares of pairs within its block) + the slots of its pairs from earlier blocks in
// ascending slot order + its bonds + gravity + group loads; then the kick
// v_{n+1/2} = v_{n-1/2} + a_n dt, the prescribed velocities, and the drift
// x_{n+1} = x_n + v_{n+1/2} dt. Returns the largest squared displacement since the contact list
// was built, for the skin criterion (a max reduction, exact in any order).
//
// It runs over the force pass's blocks, each in two loops: the remote shares (an inner loop per
// particle), then the kick and drift, which has no inner loop and, without prescribed motion, no
// branch, so GCC runs it two particles to a vector. Every particle sees the same operations in
// the same order as in one loop: the same bits. Measured in docs/performance.md ("The update in
// SIMD lanes").
#include <algorithm>
#include <atomic>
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

// Adds the shares of particle i's pairs with earlier blocks (in ascending slot order), then of
// its bonds, to what the force pass left in its fx, fy and torque.
// kTurns false: no particle can turn (World::turns), every torque share is +0 and is not read.
template <bool kBonds, bool kTurns>
inline void gather_remote_shares(Particles& p, const ContactList& list, const BondList& bonds, std::size_t i) {
  static_assert(kTurns || !kBonds, "a bond turns its disks");
  const std::uint32_t k0 = list.by_partner_offset[i], k1 = list.by_partner_offset[i + 1];
  if (!kBonds && k0 == k1) return;
  double fx = p.fx[i], fy = p.fy[i], t = kTurns ? p.torque[i] : 0.0;
  for (std::uint32_t k = k0; k < k1; ++k) {
    const std::uint32_t c = list.by_partner[k];
    fx += list.fj_x[c];
    fy += list.fj_y[c];
    if constexpr (kTurns) t += list.tj[c];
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
  p.fx[i] = fx;
  p.fy[i] = fy;
  if constexpr (kTurns) p.torque[i] = t;
}

// The most particles the update takes at once: the largest block of the force pass
// (pair_block_bits). On several threads the update's unit is the force pass's block (the shares'
// unit); on one, ranges of this many whatever the block. Each range runs its loops (the remote
// shares, the translation, the rotation) one after the other, and each loop's start costs the
// hardware prefetchers their streams again: at 10^5 disks (then blocks of 1,024) the serial
// update of full physics took 710 us a step in blocks and 575 in ranges of 4,096
// (docs/performance.md, "The serial update in longer ranges"); 16,384 gained nothing more.
inline constexpr std::size_t kMaxLeapfrogRange = std::size_t{1} << 12;

// Particles [begin, end), at most kMaxLeapfrogRange: their largest squared displacement since the
// list was built. kUniformLoads: every group's loads are group 0's (StepLoads::uniform), read once.
// kTurns false: no particle can turn (World::turns): torque, omega and theta are neither read nor
// written. They would stay as they are bit for bit (omega + (+0) inv_I dt = omega, for omega and
// theta never -0 and inv_I finite, which World checks), and at 10^6 disks, where the update is
// bound by memory, they are 56 of its bytes a particle (32 read, 24 written).
template <bool kBonds, bool kMotion, bool kUniformLoads, bool kTurns>
double leapfrog_range(Particles& p, const ContactList& list, const BondList& bonds, const StepLoads& loads,
                      const StepMotion& motion, Gravity g, double dt, std::size_t begin, std::size_t end) {
  for (std::size_t i = begin; i < end; ++i) gather_remote_shares<kBonds, kTurns>(p, list, bonds, i);
  double* fx = p.fx.data();
  double* fy = p.fy.data();
  double* torque = p.torque.data();
  double* vx = p.vx.data();
  double* vy = p.vy.data();
  double* omega = p.omega.data();
  double* x = p.x.data();
  double* y = p.y.data();
  double* theta = p.theta.data();
  const double* mass = p.mass.data();
  const double* inv_mass = p.inv_mass.data();
  const double* inv_inertia = p.inv_inertia.data();
  const double* x_built = list.x_built.data();
  const double* y_built = list.y_built.data();
  const std::uint16_t* group = p.group.data();
  const double* load_x = loads.fx.data();
  const double* load_y = loads.fy.data();
  const double* load_t = loads.torque.data();
  const bool any_group = !loads.fx.empty();
  const double lx = any_group ? load_x[0] : 0.0, ly = any_group ? load_y[0] : 0.0, lt = any_group ? load_t[0] : 0.0;
  const double gx = g.x, gy = g.y;
  // the squared displacements, reduced after the loop: a max inside it keeps the loop scalar
  // (IEEE's max is no reduction GCC vectorises without -ffinite-math-only)
  double d2[kMaxLeapfrogRange];
  // the arrays are distinct: GCC cannot prove it, and gave up on the 81 run-time alias checks
#pragma GCC ivdep
  for (std::size_t i = begin; i < end; ++i) {
    const auto grp = group[i];
    const double fxi = fx[i] + (mass[i] * gx + (kUniformLoads ? lx : load_x[grp]));
    const double fyi = fy[i] + (mass[i] * gy + (kUniformLoads ? ly : load_y[grp]));
    fx[i] = fxi;
    fy[i] = fyi;
    double vxi = vx[i] + fxi * inv_mass[i] * dt;
    double vyi = vy[i] + fyi * inv_mass[i] * dt;
    [[maybe_unused]] std::uint8_t mask = 0;
    if constexpr (kMotion) {
      mask = p.fixed[i] ? 0 : motion.mask[grp];
      if (mask & kMoveVx) vxi = motion.vx[grp];
      if (mask & kMoveVy) vyi = motion.vy[grp];
      if (mask & kMoveUx) vxi = (p.x0[i] + motion.ux[grp] - x[i]) / dt;
      if (mask & kMoveUy) vyi = (p.y0[i] + motion.uy[grp] - y[i]) / dt;
    }
    vx[i] = vxi;
    vy[i] = vyi;
    double xi = x[i] + vxi * dt, yi = y[i] + vyi * dt;
    if constexpr (kMotion) {
      // a prescribed displacement is met exactly, not up to the rounding of (u - x) / dt * dt
      if (mask & kMoveUx) xi = p.x0[i] + motion.ux[grp];
      if (mask & kMoveUy) yi = p.y0[i] + motion.uy[grp];
    }
    x[i] = xi;
    y[i] = yi;
    const double ex = xi - x_built[i], ey = yi - y_built[i];
    d2[i - begin] = ex * ex + ey * ey;
  }
  // The rotation in a loop of its own: the same operations on each particle, in a loop of 7
  // arrays beside one of 17. Over arrays at one offset in their pages it took the friction bed's
  // update at 10^6 disks from 24.7 to 10.7 ms a step; with them apart (ParticleArray) it gains
  // 1.02x there and nothing in cache (docs/performance.md, "The update at 10^6 disks").
  if constexpr (kTurns) {
#pragma GCC ivdep
    for (std::size_t i = begin; i < end; ++i) {
      const double ti = torque[i] + (kUniformLoads ? lt : load_t[group[i]]);
      torque[i] = ti;
      double wi = omega[i] + ti * inv_inertia[i] * dt;
      if constexpr (kMotion)
        if (!p.fixed[i] && (motion.mask[group[i]] & kMoveOmega)) wi = motion.omega[group[i]];
      omega[i] = wi;
      theta[i] += wi * dt;
    }
  }
  double max_d2 = 0;
  for (std::size_t k = 0; k < end - begin; ++k) max_d2 = std::max(max_d2, d2[k]);
  return max_d2;
}

template <bool kBonds, bool kMotion, bool kUniformLoads, bool kTurns>
double integrate_leapfrog(Particles& p, const ContactList& list, const BondList& bonds,
                          const StepLoads& loads, const StepMotion& motion, Gravity g, double dt, int threads) {
  const std::size_t n = p.size();
  // on several threads the force pass's blocks, on the threads that ran them there
  // (list.shares): a thread updates the particles whose pairs it computed
  const bool parallel = run_parallel(n, threads);
  const std::size_t chunk = parallel ? std::min(kMaxLeapfrogRange, std::size_t{1} << list.block_bits) : kMaxLeapfrogRange;
  const auto chunks = static_cast<std::int64_t>((n + chunk - 1) / chunk);
  auto range = [&](std::int64_t c) {
    const std::size_t begin = static_cast<std::size_t>(c) * chunk;
    return leapfrog_range<kBonds, kMotion, kUniformLoads, kTurns>(p, list, bonds, loads, motion, g, dt, begin,
                                                          std::min(n, begin + chunk));
  };
  double max_d2 = 0;
  if (parallel) {
    // max is exact and order-free: the blocks' maxima meet in one atomic, as std::max(seen, m)
    // would take them (m only when seen < m, so a NaN is passed over as in the serial loop)
    std::atomic<double> shared_max{0.0};
    list.shares.run(static_cast<std::size_t>(chunks), threads, /*follow=*/false, [&](std::size_t c) {
      const double m = range(static_cast<std::int64_t>(c));
      double seen = shared_max.load(std::memory_order_relaxed);
      while (seen < m && !shared_max.compare_exchange_weak(seen, m, std::memory_order_relaxed)) {
      }
    });
    max_d2 = shared_max.load(std::memory_order_relaxed);
  } else {
    for (std::int64_t c = 0; c < chunks; ++c) max_d2 = std::max(max_d2, range(c));
  }
  return max_d2;
}

}  // namespace dssi

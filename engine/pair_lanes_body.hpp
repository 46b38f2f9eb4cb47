// The lane kernel's body, compiled once per instruction set by pair_lanes_{sse2,avx2,avx512}.cpp
// with DSSI_LANES_ENTRY naming the entry. Everything here has internal linkage (see
// pair_lanes_args.hpp for why), and each pair's arithmetic repeats the scalar kernel's,
// operation for operation: LinearNormal::force, coulomb_spring, ConstantRolling::moment,
// EpsdRolling::moment and PairKernel::operator() (engine/contact/, engine/pair_pass.hpp). A
// change to one of those must be made here too; tests/test_pair_lanes.cpp compares the two bit
// for bit on every variant.
// GCC 12's AVX-512 sqrt intrinsic passes an unset vector as its unused pass-through operand and
// warns about it at every inlined sqrt (libstdc++'s header, not this code)
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#include <experimental/simd>

#include "engine/pair_lanes_args.hpp"
#include "engine/pair_lanes_near.hpp"

#if !defined(DSSI_LANES_ENTRY) || !defined(DSSI_LANES_WIDTH)
#error "define DSSI_LANES_ENTRY and DSSI_LANES_WIDTH before including pair_lanes_body.hpp"
#endif

namespace dssi::pair_lanes {
namespace {

namespace stdx = std::experimental;
// the width is fixed by the file, not by the build's -march, so that a build for a newer baseline
// still has its 2- and 4-lane kernels
using V = stdx::simd<double, stdx::simd_abi::deduce_t<double, DSSI_LANES_WIDTH>>;
using Mask = V::mask_type;
constexpr std::size_t kLanes = V::size();
static_assert(kLanes == DSSI_LANES_WIDTH);
// Pairs per pass of the lanes: their results wait in L1-sized scratch (two windows of it, 25 KB)
// for the scalar sums.
constexpr std::size_t kWindow = 256;
static_assert(kWindow % kLanes == 0);

struct Window {
  alignas(64) std::uint32_t owner[kWindow + 8];  // (fill_and_compute's stores run up to 8 past)
  alignas(64) std::uint32_t partner[kWindow];
  alignas(64) double fx[kWindow];
  alignas(64) double fy[kWindow];
  alignas(64) double ti[kWindow];
  alignas(64) double tj[kWindow];
  alignas(64) double touching[kWindow];  // 1 where the pair touches, else 0
  std::size_t touching_count;            // of the window's lanes, padding included
  std::size_t lanes_filled;              // the window's pairs and padding
};

// v[l] = base[idx[l]], a load per lane: the CPU's own gather instruction (vgatherdpd, through
// intrinsics) made the force pass 1.1-1.4x slower on Zen 4 (docs/performance.md, "SIMD lanes").
[[gnu::always_inline]] inline V gather(const double* base, const std::uint32_t* idx) {
  return V([&](auto l) { return base[idx[l]]; });
}

// Whether a law turns its disks (contact::Law::torques): without friction or rolling every torque
// is +0, and the lanes, as BlockPass, leave the torques out.
template <bool kFriction, LaneRolling kRolling>
constexpr bool kTorques = kFriction || kRolling != LaneRolling::none;

// A history's lanes k.. of a window whose real pairs end at m, read and written where the list
// keeps them: a vector straddling m goes through a copy, so that no lane past m is touched (its
// lanes read 0).
[[gnu::always_inline]] inline V load_history(const double* h, std::size_t k, std::size_t m) {
  if (k + kLanes <= m) return V(h + k, stdx::element_aligned);
  alignas(64) double tail[kLanes];
  for (std::size_t l = 0; l < kLanes; ++l) tail[l] = k + l < m ? h[k + l] : 0.0;
  return V(tail, stdx::vector_aligned);
}
[[gnu::always_inline]] inline void store_history(const V& v, double* h, std::size_t k, std::size_t m) {
  if (k + kLanes <= m) {
    v.copy_to(h + k, stdx::element_aligned);
    return;
  }
  alignas(64) double tail[kLanes];
  v.copy_to(tail, stdx::vector_aligned);
  for (std::size_t l = k; l < m; ++l) h[l] = tail[l - k];
}

// The loads of the window's pairs [0, padded) (padded <= kWindow, a multiple of kLanes, the
// pairs from m on copies of a real pair), into the window's scratch. The histories of its m real
// pairs (tangential at xi_of with friction, rolling at rot_of with EPSD) are updated in place.
// Flattened: GCC otherwise left the gather's generator out of line in some of the kernels, a call
// per gathered value (1.09x on the 10^4 full-physics bed; docs/performance.md, "The owners in one
// load, and the sums one window behind").
template <bool kFriction, LaneRolling kRolling, bool kDamping, bool kUniform>
[[gnu::flatten]] void lane_loads(const LaneArgs& a, Window& w, double* __restrict xi_of, double* __restrict rot_of,
                                 std::size_t m, std::size_t padded) {
  constexpr bool kEpsd = kRolling == LaneRolling::epsd;
  const V zero(0.0);
  const V one(1.0);
  const V two(2.0);
  const V dt(a.dt);
  w.touching_count = 0;
  w.lanes_filled = padded;
  for (std::size_t k = 0; k < padded; k += kLanes) {
    const std::uint32_t* io = w.owner + k;
    const std::uint32_t* jo = w.partner + k;
    const auto partner_value = [&](const double* base) { return gather(base, jo); };
    // the vector's loads, its owners' values by owner_value(array)
    const auto vector_loads = [&](auto owner_value) {
      const V xi_ = owner_value(a.x);
      const V yi = owner_value(a.y);
      const V ri = owner_value(a.r);
      const V xj = partner_value(a.x);
      const V yj = partner_value(a.y);
      const V rj = partner_value(a.r);
      const V dx = xj - xi_;
      const V dy = yj - yi;
      const V reach = ri + rj;
      const V d2 = dx * dx + dy * dy;
      // the scalar kernel's `d2 >= reach * reach` means apart, so a NaN distance counts as touching
      const Mask touching = !(d2 >= reach * reach);
      if (stdx::none_of(touching)) {
        if constexpr (kFriction) store_history(zero, xi_of, k, m);
        if constexpr (kEpsd) store_history(zero, rot_of, k, m);
        for (double* out : {w.fx, w.fy, w.touching}) zero.copy_to(out + k, stdx::vector_aligned);
        if constexpr (kTorques<kFriction, kRolling>)
          for (double* out : {w.ti, w.tj}) zero.copy_to(out + k, stdx::vector_aligned);
        return;
      }
      V flag = zero;
      stdx::where(touching, flag) = one;
      flag.copy_to(w.touching + k, stdx::vector_aligned);
      w.touching_count += static_cast<std::size_t>(stdx::popcount(touching));
      const V d = stdx::sqrt(d2);
      const V dvx = partner_value(a.vx) - owner_value(a.vx);
      const V dvy = partner_value(a.vy) - owner_value(a.vy);
      const V wi = owner_value(a.w);
      const V wj = partner_value(a.w);
      // contact::kinematics
      const V nx = dx / d;
      const V ny = dy / d;
      const V v_n = dvx * nx + dvy * ny;
      const V v_t = -dvx * ny + dvy * nx - (wi * ri + wj * rj);
      const V overlap = reach - d;

      // the pair's parameters: broadcast, or gathered by its materials
      V k_n = zero, c_n = zero, k_t = zero, c_t = zero, mu_t = zero, mu_r = zero, k_roll = zero, roll_damping = zero;
      if constexpr (kUniform) {
        k_n = a.k_n[0], c_n = a.c_n[0], k_t = a.k_t[0], c_t = a.c_t[0], mu_t = a.mu_t[0], mu_r = a.mu_r[0];
        k_roll = a.k_roll[0], roll_damping = a.roll_damping[0];
      } else {
        alignas(64) std::uint32_t pair[kLanes];
        for (std::size_t l = 0; l < kLanes; ++l)
          pair[l] = a.mat[io[l]] * static_cast<std::uint32_t>(a.materials) + a.mat[jo[l]];
        k_n = gather(a.k_n, pair);
        if constexpr (kDamping) c_n = gather(a.c_n, pair);
        if constexpr (kFriction) {
          k_t = gather(a.k_t, pair);
          if constexpr (kDamping) c_t = gather(a.c_t, pair);
          mu_t = gather(a.mu_t, pair);
        }
        if constexpr (kRolling != LaneRolling::none) mu_r = gather(a.mu_r, pair);
        if constexpr (kEpsd) {
          k_roll = gather(a.k_roll, pair);
          roll_damping = gather(a.roll_damping, pair);
        }
      }

      // LinearNormal::force: max(0, k_n du - c_n v_n), std::max(0.0, f) being (0 < f) ? f : 0
      V f = k_n * overlap;
      if constexpr (kDamping) f = f - c_n * v_n;
      V f_n = zero;
      stdx::where(zero < f, f_n) = f;

      // coulomb_spring
      V f_t = zero;
      if constexpr (kFriction) {
        V xi = load_history(xi_of, k, m);
        xi = xi + v_t * dt;
        f_t = -k_t * xi;
        if constexpr (kDamping) f_t = f_t - c_t * v_t;
        const V limit = mu_t * stdx::abs(f_n);
        const Mask slip = touching && (stdx::abs(f_t) > limit);
        if (stdx::any_of(slip)) {  // the cap's division only where some lane slips
          stdx::where(slip, f_t) = stdx::copysign(limit, f_t);
          V spring = zero;
          stdx::where(k_t > zero, spring) = -f_t / k_t;
          stdx::where(slip, xi) = spring;
        }
        stdx::where(!touching, xi) = zero;  // a contact's history ends with it
        store_history(xi, xi_of, k, m);
      }

      // contact::kinematics' rolling rate and radius, for either rolling model
      V m_roll = zero, omega_rel = zero, r_eff = zero;
      if constexpr (kRolling != LaneRolling::none) {
        omega_rel = wi - wj;
        r_eff = ri * rj / (ri + rj);
      }
      // ConstantRolling::moment: 0 where omega_rel == 0, else -copysign(mu_r R* |F_n|, omega_rel)
      if constexpr (kRolling == LaneRolling::constant) {
        const V moment = -stdx::copysign(mu_r * r_eff * stdx::abs(f_n), omega_rel);
        stdx::where(omega_rel != zero, m_roll) = moment;
      }
      // EpsdRolling::moment: the spring on the accumulated rotation and its dashpot, or, past the
      // cap mu_r R* |F_n|, the cap with the rotation scaled back (the cap's division only where
      // some lane reaches it)
      if constexpr (kEpsd) {
        const V k_r = k_roll * r_eff * r_eff;
        V rot = load_history(rot_of, k, m);
        rot = rot + omega_rel * dt;
        const V limit = mu_r * r_eff * stdx::abs(f_n);
        const V spring = -k_r * rot;
        const V inertia_eff = one / (owner_value(a.inv_i) + partner_value(a.inv_i));
        m_roll = spring - two * roll_damping * stdx::sqrt(k_r * inertia_eff) * omega_rel;
        const Mask capped = touching && (stdx::abs(spring) > limit);
        if (stdx::any_of(capped)) {
          V back = zero;
          stdx::where(k_r > zero, back) = stdx::copysign(limit / k_r, rot);
          stdx::where(capped, rot) = back;
          stdx::where(capped, m_roll) = stdx::copysign(limit, spring);
        }
        stdx::where(!touching, rot) = zero;  // a contact's history ends with it
        store_history(rot, rot_of, k, m);
      }

      // PairKernel::operator(): force on j = f_n n + f_t t, t = (-n_y, n_x); +0 where apart (see
      // block_pass: adding it changes no sum)
      V out_fx = f_n * nx - f_t * ny, out_fy = f_n * ny + f_t * nx;
      for (V* out : {&out_fx, &out_fy}) stdx::where(!touching, *out) = zero;
      out_fx.copy_to(w.fx + k, stdx::vector_aligned);
      out_fy.copy_to(w.fy + k, stdx::vector_aligned);
      // (else every torque is +0, which the sums leave out as BlockPass does)
      if constexpr (kTorques<kFriction, kRolling>) {
        V out_ti = -ri * f_t + m_roll, out_tj = -rj * f_t - m_roll;
        for (V* out : {&out_ti, &out_tj}) stdx::where(!touching, *out) = zero;
        out_ti.copy_to(w.ti + k, stdx::vector_aligned);
        out_tj.copy_to(w.tj + k, stdx::vector_aligned);
      }
    };
    if (const NearOwners owners = near_owners(io, a.n); owners.near)
      vector_loads([&](const double* base) { return load_owners<V>(base, owners); });
    else
      vector_loads([&](const double* base) { return gather(base, io); });
  }
}

// The window's pairs [c0, c0 + m) of particles [first, last) (or, for a particle with more pairs
// than a window, a part of its own): owners and partners in, then loads in lanes, the histories
// updated where they are stored.
template <bool kFriction, LaneRolling kRolling, bool kDamping, bool kUniform>
void fill_and_compute(const LaneArgs& a, Window& w, std::size_t first, std::size_t last, std::size_t c0, std::size_t m) {
  // Each particle's index from its first pair on, 8 at a time: a vector store a particle, the
  // next particle's overwriting what runs past this one's pairs (a particle without pairs is
  // overwritten whole). A window of one particle's pairs is that particle's throughout.
  constexpr std::size_t kRun = 8;
  const auto first_owner = static_cast<std::uint32_t>(first);
  if (last == first + 1) {
    for (std::size_t k = 0; k < m; ++k) w.owner[k] = first_owner;
  } else {
    for (std::size_t p = first; p < last; ++p) {
      std::uint32_t* at = w.owner + (a.offset[p] - c0);
      const std::size_t pairs = a.offset[p + 1] - a.offset[p];
      for (std::size_t l = 0; l < kRun; ++l) at[l] = static_cast<std::uint32_t>(p);
      for (std::size_t q = kRun; q < pairs; q += kRun)
        for (std::size_t l = 0; l < kRun; ++l) at[q + l] = static_cast<std::uint32_t>(p);
    }
  }
  for (std::size_t k = 0; k < m; ++k) w.partner[k] = a.partner[c0 + k];
  const std::size_t padded = (m + kLanes - 1) / kLanes * kLanes;
  for (std::size_t k = m; k < padded; ++k) {  // copies of a real pair, never summed
    w.owner[k] = first_owner;
    w.partner[k] = w.partner[0];
  }
  // the next window's histories and partners, about as many pairs on: streams the hardware's
  // prefetchers lose among the particle arrays' (docs/performance.md, "The lanes take EPSD")
  constexpr std::size_t kLine = 64 / sizeof(double);
  if constexpr (kFriction)
    for (std::size_t k = 0; k < m; k += kLine) __builtin_prefetch(a.xi + c0 + m + k, 1);
  if constexpr (kRolling == LaneRolling::epsd)
    for (std::size_t k = 0; k < m; k += kLine) __builtin_prefetch(a.rot + c0 + m + k, 1);
  for (std::size_t k = 0; k < m; k += 2 * kLine) __builtin_prefetch(a.partner + c0 + m + k, 0);
  lane_loads<kFriction, kRolling, kDamping, kUniform>(a, w, kFriction ? a.xi + c0 : nullptr,
                                                      kRolling == LaneRolling::epsd ? a.rot + c0 : nullptr, m, padded);
}

// One block of particles [begin, end): the pairs' loads in lanes, a window of whole particles at
// a time, then the sums as BlockPass does them (engine/pair_pass.hpp), pair by pair in list
// order. A pair apart has loads +0 here where BlockPass skips it: the same bits, since no
// accumulator is ever -0 (each starts at +0, and x + y is -0 only for x = y = -0) and x + 0 = x
// for every other x, and x - 0 = x for all.
template <bool kFriction, LaneRolling kRolling, bool kDamping, bool kUniform>
void block_pass(const LaneArgs& a, std::size_t begin, std::size_t end) {
  const std::uint32_t* __restrict off = a.offset;
  const std::uint32_t* __restrict split = a.split;
  const std::uint32_t* __restrict slot_base = a.slot_base;
  double* __restrict fjx = a.fj_x;
  double* __restrict fjy = a.fj_y;
  double* __restrict tjs = a.tj;
  double* __restrict fx = a.fx;
  double* __restrict fy = a.fy;
  double* __restrict torque = a.torque;
  for (std::size_t i = begin; i < end; ++i) fx[i] = fy[i] = torque[i] = 0.0;

  Window windows[2];
  // The sums of particle i's pairs [c, c_end), window pairs from k0 on, onto i's running share.
  // A pair apart adds only zeros, so where fewer than a quarter of the window's pairs touch (a
  // loose or falling bed) the local sums skip them, as the scalar kernel does. Above that a
  // branch per pair is mispredicted more often than the adds it saves cost (some 15 cycles a
  // mispredict against about 4 for an apart pair's adds: they break even near a share of 0.2);
  // at 0.47, with the branch taken below a half, the relaxed frictionless bed's force pass ran
  // 1.12x slower (docs/performance.md, "Frictionless pairs add no torques").
  auto sum_pairs = [&](const Window& w, std::size_t i, std::size_t c, std::size_t c_end, std::size_t k, double& fxi,
                       double& fyi, double& ti) {
    const std::size_t local_end = split[i] < c_end ? (split[i] > c ? split[i] : c) : c_end;
    const bool sparse = 4 * w.touching_count < w.lanes_filled;
    for (; c < local_end; ++c, ++k) {  // local: j is in this block
      if (sparse && w.touching[k] == 0) continue;
      const std::uint32_t j = w.partner[k];
      fx[j] += w.fx[k];
      fy[j] += w.fy[k];
      fxi -= w.fx[k];
      fyi -= w.fy[k];
      if constexpr (kTorques<kFriction, kRolling>) {
        torque[j] += w.tj[k];
        ti += w.ti[k];
      }
    }
    for (; c < c_end; ++c, ++k) {  // remote: j's share waits in the pair's slot
      const std::uint32_t s = slot_base[i] + static_cast<std::uint32_t>(c - split[i]);
      fjx[s] = w.fx[k];
      fjy[s] = w.fy[k];
      fxi -= w.fx[k];
      fyi -= w.fy[k];
      if constexpr (kTorques<kFriction, kRolling>) {  // (else tj keeps the zeros of the list's build, as in BlockPass)
        tjs[s] = w.tj[k];
        ti += w.ti[k];
      }
    }
  };
  // A window's sums run after the next window's loads, from the other of two windows: right after
  // their own window's loads the frictionless bed's force pass ran 1.07-1.11x slower, and with
  // torques the same either way; why is not known (docs/performance.md, "The owners in one load,
  // and the sums one window behind"). Which window a sum reads from changes no sum's order.
  const Window* waiting = nullptr;
  std::size_t wait_first = 0, wait_last = 0;
  const auto sum_waiting = [&] {
    if (!waiting) return;
    const std::size_t c0 = off[wait_first];
    for (std::size_t p = wait_first; p < wait_last; ++p) {
      double fxi = 0, fyi = 0, ti = 0;
      sum_pairs(*waiting, p, off[p], off[p + 1], off[p] - c0, fxi, fyi, ti);
      fx[p] += fxi;
      fy[p] += fyi;
      if constexpr (kTorques<kFriction, kRolling>) torque[p] += ti;
    }
    waiting = nullptr;
  };
  std::size_t i = begin;
  int next = 0;  // the window the next loads go to
  while (i < end) {
    if (off[i + 1] - off[i] > kWindow) {  // more pairs than a window: this particle alone, in parts
      sum_waiting();
      Window& w = windows[0];
      double fxi = 0, fyi = 0, ti = 0;
      for (std::size_t c0 = off[i]; c0 < off[i + 1]; c0 += kWindow) {
        const std::size_t m = off[i + 1] - c0 < kWindow ? off[i + 1] - c0 : kWindow;
        fill_and_compute<kFriction, kRolling, kDamping, kUniform>(a, w, i, i + 1, c0, m);
        sum_pairs(w, i, c0, c0 + m, 0, fxi, fyi, ti);
      }
      fx[i] += fxi;
      fy[i] += fyi;
      if constexpr (kTorques<kFriction, kRolling>) torque[i] += ti;
      ++i;
      continue;
    }
    std::size_t last = i + 1;  // whole particles, as many as fit
    while (last < end && off[last + 1] - off[i] <= kWindow) ++last;
    fill_and_compute<kFriction, kRolling, kDamping, kUniform>(a, windows[next], i, last, off[i], off[last] - off[i]);
    sum_waiting();
    waiting = &windows[next];
    wait_first = i, wait_last = last;
    next ^= 1;
    i = last;
  }
  sum_waiting();
}

template <bool kFriction, LaneRolling kRolling, bool kDamping>
void with_uniform(const LaneArgs& a, bool uniform, std::size_t begin, std::size_t end) {
  if (uniform) block_pass<kFriction, kRolling, kDamping, true>(a, begin, end);
  else block_pass<kFriction, kRolling, kDamping, false>(a, begin, end);
}

template <bool kFriction, LaneRolling kRolling>
void with_damping(const LaneArgs& a, LaneLaw law, std::size_t begin, std::size_t end) {
  if (law.damping) with_uniform<kFriction, kRolling, true>(a, law.uniform, begin, end);
  else with_uniform<kFriction, kRolling, false>(a, law.uniform, begin, end);
}

}  // namespace

void DSSI_LANES_ENTRY(const LaneArgs& a, LaneLaw law, std::size_t begin, std::size_t end) {
  const auto with_rolling = [&]<bool kFriction>() {
    switch (law.rolling) {
      case LaneRolling::none: with_damping<kFriction, LaneRolling::none>(a, law, begin, end); break;
      case LaneRolling::constant: with_damping<kFriction, LaneRolling::constant>(a, law, begin, end); break;
      case LaneRolling::epsd: with_damping<kFriction, LaneRolling::epsd>(a, law, begin, end); break;
    }
  };
  if (law.friction) with_rolling.template operator()<true>();
  else with_rolling.template operator()<false>();
}

}  // namespace dssi::pair_lanes

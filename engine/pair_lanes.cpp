#include "engine/pair_lanes.hpp"

#include <algorithm>
#include <array>
#include <bit>
#include <cstdint>
#include <type_traits>

#include "engine/pair_lanes_args.hpp"
#include "engine/pair_pass.hpp"
#include "engine/parallel.hpp"

namespace dssi {

namespace {

using pair_lanes::LaneArgs;
using pair_lanes::LaneLaw;
using pair_lanes::LaneRolling;
using EntryFn = void (*)(const LaneArgs&, LaneLaw, std::size_t, std::size_t);

// Pairs of materials whose parameters the lanes hold on the stack; a scene with more materials
// runs the scalar kernel (the parameters are gathered per pair from these arrays).
constexpr std::size_t kMaxLaneMaterials = 16;

template <LaneRolling kRolling>
using RollingModelOf =
    std::conditional_t<kRolling == LaneRolling::epsd, contact::EpsdRolling,
                       std::conditional_t<kRolling == LaneRolling::constant, contact::ConstantRolling, contact::NoRolling>>;

template <bool kFriction, LaneRolling kRolling, bool kDamping>
using LaneLawOf = contact::Law<contact::LinearNormal, std::conditional_t<kFriction, contact::LinearTangential, contact::NoTangential>,
                               RollingModelOf<kRolling>, kDamping>;

template <EntryFn kEntry, bool kFriction, LaneRolling kRolling, bool kDamping>
void lane_contact_forces(Particles& p, const PairTable& table, ContactList& list, double dt, int threads) {
  constexpr bool kEpsd = kRolling == LaneRolling::epsd;
  const std::size_t pairs = table.n * table.n;
  if (table.n > kMaxLaneMaterials || (kFriction && list.tangential.size() != list.size()) ||
      (kEpsd && list.rolling.size() != list.size())) {
    pair_pass::contact_forces<LaneLawOf<kFriction, kRolling, kDamping>, false>(p, table, list, dt, threads);
    return;
  }
  constexpr std::size_t kMax = kMaxLaneMaterials * kMaxLaneMaterials;
  double k_n[kMax], c_n[kMax], k_t[kMax], c_t[kMax], mu_t[kMax], mu_r[kMax], k_roll[kMax], roll_damping[kMax];
  bool uniform = true;
  for (std::size_t q = 0; q < pairs; ++q) {
    const ContactParams& cp = table.params[q];
    k_n[q] = cp.get<contact::LinearNormal>().k_n;
    c_n[q] = cp.get<contact::LinearNormal>().c_n;
    k_t[q] = cp.get<contact::LinearTangential>().k_t;
    c_t[q] = cp.get<contact::LinearTangential>().c_t;
    mu_t[q] = cp.get<contact::LinearTangential>().mu_t;
    if constexpr (kEpsd) {
      const auto& epsd = cp.get<contact::EpsdRolling>();
      mu_r[q] = epsd.mu_r, k_roll[q] = epsd.k_roll, roll_damping[q] = epsd.damping_ratio;
    } else {
      mu_r[q] = cp.get<contact::ConstantRolling>().mu_r, k_roll[q] = 0, roll_damping[q] = 0;
    }
    // bitwise equal, so that a broadcast gives every pair the value a gather would
    const auto same = [q](const double* v) { return std::bit_cast<std::uint64_t>(v[q]) == std::bit_cast<std::uint64_t>(v[0]); };
    uniform = uniform && same(k_n) && same(c_n) && same(k_t) && same(c_t) && same(mu_t) && same(mu_r) && same(k_roll) &&
              same(roll_damping);
  }
  const std::size_t n = p.size();
  LaneArgs a{};
  a.n = n;
  a.block = std::size_t{1} << list.block_bits;
  a.x = p.x.data(), a.y = p.y.data(), a.vx = p.vx.data(), a.vy = p.vy.data(), a.w = p.omega.data();
  a.r = p.radius.data();
  a.inv_i = p.inv_inertia.data();
  a.mat = p.material.data();
  a.offset = list.offset.data(), a.split = list.split.data(), a.slot_base = list.slot_base.data();
  a.partner = list.partner.data();
  a.fj_x = list.fj_x.data(), a.fj_y = list.fj_y.data(), a.tj = list.tj.data();
  a.fx = p.fx.data(), a.fy = p.fy.data(), a.torque = p.torque.data();
  a.xi = kFriction ? list.tangential.data() : nullptr;
  a.rot = kEpsd ? list.rolling.data() : nullptr;
  a.materials = table.n;
  a.k_n = k_n, a.c_n = c_n, a.k_t = k_t, a.c_t = c_t, a.mu_t = mu_t, a.mu_r = mu_r, a.k_roll = k_roll, a.roll_damping = roll_damping;
  a.dt = dt;
  const LaneLaw law{kFriction, kRolling, kDamping, uniform};
  const std::size_t blocks = (n + a.block - 1) / a.block;
  const auto run_block = [&](std::size_t b) { kEntry(a, law, b * a.block, std::min(n, (b + 1) * a.block)); };
  if (!run_parallel(n, threads)) {
    for (std::size_t b = 0; b < blocks; ++b) run_block(b);
    return;
  }
  // the scalar kernel's shares, which the update follows (engine/block_shares.hpp)
  list.shares.run(blocks, threads, /*follow=*/true, run_block);
}

template <EntryFn kEntry, bool kFriction, LaneRolling kRolling>
constexpr std::array<ContactForceFn, 2> lane_kernels_damped() {
  return {&lane_contact_forces<kEntry, kFriction, kRolling, false>, &lane_contact_forces<kEntry, kFriction, kRolling, true>};
}

template <EntryFn kEntry, bool kFriction>
constexpr std::array<std::array<ContactForceFn, 2>, 3> lane_kernels_rolling() {
  return {lane_kernels_damped<kEntry, kFriction, LaneRolling::none>(), lane_kernels_damped<kEntry, kFriction, LaneRolling::constant>(),
          lane_kernels_damped<kEntry, kFriction, LaneRolling::epsd>()};
}

template <EntryFn kEntry>
ContactForceFn lane_kernel_of(bool friction, LaneRolling rolling, bool damping) {
  static constexpr std::array<std::array<std::array<ContactForceFn, 2>, 3>, 2> kKernels = {
      lane_kernels_rolling<kEntry, false>(), lane_kernels_rolling<kEntry, true>()};
  return kKernels[friction][static_cast<std::size_t>(rolling)][damping];
}

template <class M, class List>
constexpr std::uint8_t model_index() {
  return contact::IndexOf<List, M>::value;
}

}  // namespace

const char* pair_lanes_name(PairLanes lanes) {
  switch (lanes) {
    case PairLanes::scalar: return "scalar";
    case PairLanes::sse2: return "sse2";
    case PairLanes::avx2: return "avx2";
    case PairLanes::avx512: return "avx512";
  }
  return "scalar";
}

std::optional<PairLanes> pair_lanes_named(std::string_view name) {
  for (PairLanes l : {PairLanes::scalar, PairLanes::sse2, PairLanes::avx2, PairLanes::avx512})
    if (name == pair_lanes_name(l)) return l;
  return std::nullopt;
}

bool cpu_has_pair_lanes(PairLanes lanes) {
  __builtin_cpu_init();
#ifdef __clang__
  // clang 14 (the ThreadSanitizer preset's compiler) knows no level names: the levels' features
  // it can ask for (F16C, LZCNT and MOVBE come with AVX2 on every CPU that has it)
  const bool v3 = __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma") && __builtin_cpu_supports("bmi") &&
                  __builtin_cpu_supports("bmi2");
  const bool v4 = v3 && __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512bw") &&
                  __builtin_cpu_supports("avx512cd") && __builtin_cpu_supports("avx512dq") &&
                  __builtin_cpu_supports("avx512vl");
#else
  const bool v3 = __builtin_cpu_supports("x86-64-v3") != 0;
  const bool v4 = __builtin_cpu_supports("x86-64-v4") != 0;
#endif
  switch (lanes) {
    case PairLanes::scalar:
    case PairLanes::sse2: return true;
    case PairLanes::avx2: return v3;
    case PairLanes::avx512: return v4;
  }
  return false;
}

bool lanes_may_pay(double touching_share) { return touching_share >= kLaneTouchingShare; }

double touching_share(const Particles& p, const ContactList& list, int threads) {
  const std::size_t m = list.size();
  if (m == 0) return 0.0;
  const auto n = static_cast<std::int64_t>(list.offset.size() - 1);
  // i's pairs that touch, as for_each_touching finds them; at every build, so spread over the
  // threads (it was 2 % of a flowing bed's run, serial)
  auto touching_of = [&](std::int64_t k) {
    const auto i = static_cast<std::uint32_t>(k);
    std::size_t t = 0;
    double d2 = 0;
    for (std::uint32_t c = list.offset[i]; c < list.offset[i + 1]; ++c) t += pair_touches(p, list, i, list.partner[c], c, d2);
    return t;
  };
  std::size_t touching = 0;
  if (run_parallel(static_cast<std::size_t>(n), threads)) {
#pragma omp parallel for schedule(static) reduction(+ : touching) num_threads(thread_count(threads))
    for (std::int64_t i = 0; i < n; ++i) touching += touching_of(i);
  } else {
    for (std::int64_t i = 0; i < n; ++i) touching += touching_of(i);
  }
  return static_cast<double>(touching) / static_cast<double>(m);
}

PairLanes widest_pair_lanes() {
  for (PairLanes l : {PairLanes::avx512, PairLanes::avx2})
    if (cpu_has_pair_lanes(l)) return l;
  return PairLanes::sse2;
}

ContactForceFn select_lane_kernel(const contact::Features& f, bool periodic, PairLanes lanes) {
  using contact::kNormal, contact::kTangential, contact::kRolling;
  if (periodic || lanes == PairLanes::scalar || !cpu_has_pair_lanes(lanes)) return nullptr;
  if (f.mixed(kNormal) || f.mixed(kTangential) || f.mixed(kRolling)) return nullptr;
  if (f.only(kNormal) != model_index<contact::LinearNormal, contact::NormalModels>()) return nullptr;
  const std::uint8_t t = f.only(kTangential), r = f.only(kRolling);
  const bool friction = t == model_index<contact::LinearTangential, contact::TangentialModels>();
  if (!friction && t != model_index<contact::NoTangential, contact::TangentialModels>()) return nullptr;
  LaneRolling rolling = LaneRolling::none;
  if (r == model_index<contact::ConstantRolling, contact::RollingModels>()) rolling = LaneRolling::constant;
  else if (r == model_index<contact::EpsdRolling, contact::RollingModels>()) rolling = LaneRolling::epsd;
  else if (r != model_index<contact::NoRolling, contact::RollingModels>()) return nullptr;
  switch (lanes) {
    case PairLanes::sse2: return lane_kernel_of<&pair_lanes::block_forces_sse2>(friction, rolling, f.damping);
    case PairLanes::avx2: return lane_kernel_of<&pair_lanes::block_forces_avx2>(friction, rolling, f.damping);
    case PairLanes::avx512: return lane_kernel_of<&pair_lanes::block_forces_avx512>(friction, rolling, f.damping);
    case PairLanes::scalar: break;
  }
  return nullptr;
}

}  // namespace dssi

#include "engine/forces.hpp"

#include "engine/parallel.hpp"

#include <algorithm>
#include <cmath>
#include <array>
#include <utility>

namespace dssi {
namespace {

using contact::Kinematics;
using contact::PairForce;

// What a listed pair puts on its two disks this step: the force on j (i gets its negative) and
// each disk's torque; all zero when the disks do not touch, and then the pair's history ends.
struct PairLoads {
  double fx = 0, fy = 0, t_i = 0, t_j = 0;
};

template <class L>
struct PairKernel {
  const double* __restrict x;
  const double* __restrict y;
  const double* __restrict vx;
  const double* __restrict vy;
  const double* __restrict w;
  const double* __restrict r;
  const double* __restrict inv_m;
  const double* __restrict inv_i;
  const std::uint16_t* __restrict mat;
  double* __restrict xi_hist;   // null where the scene keeps no tangential history
  double* __restrict rot_hist;  // null where it keeps no rolling history
  const PairTable& table;
  double dt;

  // Returns false (and clears the history) when i and j do not touch.
  bool operator()(std::size_t i, std::uint32_t j, std::uint32_t c, PairLoads& out) const {
    const double dx = x[j] - x[i], dy = y[j] - y[i], reach = r[i] + r[j];
    const double d2 = dx * dx + dy * dy;
    if (d2 >= reach * reach) {
      // (a Mixed slot may run where no pair keeps history: its pointer is then null)
      if constexpr (L::tangential_history) if (!contact::is_mixed<typename L::Tangential> || xi_hist) xi_hist[c] = 0;
      if constexpr (L::rolling_history) if (!contact::is_mixed<typename L::Rolling> || rot_hist) rot_hist[c] = 0;
      return false;
    }
    const double d = std::sqrt(d2);
    contact::ContactState s;
    s.k = contact::kinematics(dx, dy, d, vx[j] - vx[i], vy[j] - vy[i], w[i], w[j], r[i], r[j]);
    s.overlap = reach - d;
    s.dt = dt;
    if constexpr (L::needs_mass) s.m_eff = 1.0 / (inv_m[i] + inv_m[j]);
    if constexpr (L::needs_inertia) s.inertia_eff = 1.0 / (inv_i[i] + inv_i[j]);
    const PairForce f = contact::touching_contact<L>(table(mat[i], mat[j]), s,
                                                     L::tangential_history && xi_hist ? &xi_hist[c] : nullptr,
                                                     L::rolling_history && rot_hist ? &rot_hist[c] : nullptr);
    // force on j = f_n n + f_t t, with t = (-n_y, n_x)
    out.fx = f.f_n * s.k.nx - f.f_t * s.k.ny;
    out.fy = f.f_n * s.k.ny + f.f_t * s.k.nx;
    out.t_i = -r[i] * f.f_t + f.m_roll;
    out.t_j = -r[j] * f.f_t - f.m_roll;
    return true;
  }
};

template <class L>
PairKernel<L> pair_kernel(const Particles& p, const PairTable& table, double* xi, double* rot, double dt) {
  return {p.x.data(),     p.y.data(),     p.vx.data(),       p.vy.data(),          p.omega.data(),
          p.radius.data(), p.inv_mass.data(), p.inv_inertia.data(), p.material.data(), xi, rot, table, dt};
}

// One block of the force pass: its particles' accumulators zeroed, then every pair of theirs.
template <class L>
struct BlockPass {
  PairKernel<L> pair;
  const std::uint32_t *off_, *split_, *slot_base_, *partner_;
  double *fjx_, *fjy_, *tj_, *fx_, *fy_, *torque_;

  void operator()(std::size_t begin, std::size_t end) const {
    // restrict-qualified locals: GCC honours them, and not on the struct's members
    const std::uint32_t* __restrict off = off_;
    const std::uint32_t* __restrict split = split_;
    const std::uint32_t* __restrict slot_base = slot_base_;
    const std::uint32_t* __restrict partner = partner_;
    double* __restrict fjx = fjx_;
    double* __restrict fjy = fjy_;
    double* __restrict tj = tj_;
    double* __restrict fx = fx_;
    double* __restrict fy = fy_;
    double* __restrict torque = torque_;
    std::fill(fx + begin, fx + end, 0.0);
    std::fill(fy + begin, fy + end, 0.0);
    std::fill(torque + begin, torque + end, 0.0);
    for (std::size_t i = begin; i < end; ++i) {
      double fxi = 0, fyi = 0, ti = 0;
      PairLoads l;
      // local pairs: j is in this block, so this thread adds j's share now
      for (std::uint32_t c = off[i]; c < split[i]; ++c) {
        const std::uint32_t j = partner[c];
        if (!pair(i, j, c, l)) continue;
        fx[j] += l.fx;
        fy[j] += l.fy;
        torque[j] += l.t_j;
        fxi -= l.fx;
        fyi -= l.fy;
        ti += l.t_i;
      }
      // remote pairs: j's share waits in the pair's slot for the gather
      for (std::uint32_t c = split[i]; c < off[i + 1]; ++c) {
        const std::uint32_t s = slot_base[i] + (c - split[i]);
        if (!pair(i, partner[c], c, l)) {
          fjx[s] = fjy[s] = tj[s] = 0;
          continue;
        }
        fjx[s] = l.fx;
        fjy[s] = l.fy;
        tj[s] = l.t_j;
        fxi -= l.fx;
        fyi -= l.fy;
        ti += l.t_i;
      }
      // i's local partner shares (from earlier particles of the block) are already in
      fx[i] += fxi;
      fy[i] += fyi;
      torque[i] += ti;
    }
  }
};

// Where a slot switches models per pair (Mixed), GCC left a model's force function, then the
// pair operator, out of line, and the calls pushed each pair's state to memory (forces 15 %
// slower on a biaxial sample of EPSD soil on constant-rolling boundaries): such a block is
// flattened, everything inlined into its loop. The other kernels keep the compiler's own
// choices, which forcing inlining everywhere made 4 % slower (frictionless bed).
template <class L>
[[gnu::flatten]] void flattened_block(const BlockPass<L>& pass, std::size_t begin, std::size_t end) {
  pass(begin, end);
}

template <class L>
void contact_forces(Particles& p, const PairTable& table, ContactList& list, double dt, int threads) {
  const std::size_t n = p.size();
  const BlockPass<L> pass{pair_kernel<L>(p, table, list.tangential.empty() ? nullptr : list.tangential.data(),
                                         list.rolling.empty() ? nullptr : list.rolling.data(), dt),
                          list.offset.data(), list.split.data(), list.slot_base.data(), list.partner.data(),
                          list.fj_x.data(),   list.fj_y.data(),  list.tj.data(),        p.fx.data(),
                          p.fy.data(),        p.torque.data()};
  const std::size_t block = std::size_t{1} << list.block_bits;
  const auto blocks = static_cast<std::int64_t>((n + block - 1) / block);
#pragma omp parallel for schedule(static) if (worth_parallel(n)) num_threads(thread_count(threads))
  for (std::int64_t b = 0; b < blocks; ++b) {
    const std::size_t begin = static_cast<std::size_t>(b) * block;
    const std::size_t end = std::min(n, begin + block);
    if constexpr (contact::has_mixed_slot<L>) flattened_block(pass, begin, end);
    else pass(begin, end);
  }
}

// One kernel per combination of the registry's models: normal x (tangential models + Mixed) x
// (rolling models + Mixed) x dashpots on/off, generated from the lists:
// index = ((n * T + t) * R + r) * 2 + d, with t = T - 1 and r = R - 1 for Mixed.
constexpr std::size_t kNormalCount = contact::NormalModels::size;
constexpr std::size_t kTangentialCount = contact::TangentialModels::size + 1;
constexpr std::size_t kRollingCount = contact::RollingModels::size + 1;
constexpr std::size_t kKernelCount = kNormalCount * kTangentialCount * kRollingCount * 2;

// The model at index I of List, or Mixed<List> at index List::size.
template <class List, std::size_t I>
struct SlotAt {
  using type = typename contact::ModelAt<List, I>::type;
};
template <class List, std::size_t I>
  requires(I == List::size)
struct SlotAt<List, I> {
  using type = contact::Mixed<List>;
};

template <std::size_t I>
using LawAt = contact::Law<typename contact::ModelAt<contact::NormalModels, I / (2 * kRollingCount * kTangentialCount)>::type,
                           typename SlotAt<contact::TangentialModels, (I / (2 * kRollingCount)) % kTangentialCount>::type,
                           typename SlotAt<contact::RollingModels, (I / 2) % kRollingCount>::type, I % 2 == 1>;

template <std::size_t... I>
constexpr std::array<ContactForceFn, kKernelCount> make_kernels(std::index_sequence<I...>) {
  return {&contact_forces<LawAt<I>>...};
}
constexpr auto kKernels = make_kernels(std::make_index_sequence<kKernelCount>{});

// A slot's index in the table: its one model, or Mixed.
std::size_t slot_index(const contact::Features& f, contact::Slot s, std::size_t count) {
  return f.mixed(s) ? count - 1 : f.only(s);
}

}  // namespace

ContactForceFn select_contact_kernel(const contact::Features& f) {
  using contact::kNormal, contact::kTangential, contact::kRolling;
  if (f.mixed(kNormal)) return generic_contact_kernel();
  const std::size_t index = ((f.only(kNormal) * kTangentialCount + slot_index(f, kTangential, kTangentialCount)) * kRollingCount +
                             slot_index(f, kRolling, kRollingCount)) * 2 + (f.damping ? 1 : 0);
  return kKernels[index];
}

ContactForceFn generic_contact_kernel() { return &contact_forces<contact::GenericLaw>; }

std::vector<double> contact_force_magnitudes(const Particles& p, const PairTable& table,
                                             const ContactList& list, double dt) {
  // the kernel advances the history it is given: hand it copies (zeros where the scene keeps none)
  const std::size_t m = list.size();
  std::vector<double> xi = list.tangential.empty() ? std::vector<double>(m, 0.0) : list.tangential;
  std::vector<double> rot = list.rolling.empty() ? std::vector<double>(m, 0.0) : list.rolling;
  const auto pair = pair_kernel<contact::GenericLaw>(p, table, xi.data(), rot.data(), dt);
  std::vector<double> out(m, 0.0);
  for_each_pair(list, [&](std::uint32_t i, std::uint32_t j, std::uint32_t c) {
    PairLoads l;
    if (pair(i, j, c, l)) out[c] = std::hypot(l.fx, l.fy);
  });
  return out;
}

void compute_bond_forces(const Particles& p, const PairTable& table, BondList& bonds, double dt, int threads) {
  using contact::LinearNormal, contact::LinearTangential, contact::LinearBond;
  const auto nb = static_cast<std::int64_t>(bonds.size());
#pragma omp parallel for schedule(static) if (worth_parallel(bonds.size())) num_threads(thread_count(threads))
  for (std::int64_t bb = 0; bb < nb; ++bb) {
    const auto b = static_cast<std::size_t>(bb);
    const std::uint32_t i = bonds.i[b], j = bonds.j[b];
    const double dx = p.x[j] - p.x[i], dy = p.y[j] - p.y[i];
    const double d = std::sqrt(dx * dx + dy * dy);
    const double ri = p.radius[i], rj = p.radius[j];
    contact::ContactState s;
    s.k = contact::kinematics(dx, dy, d, p.vx[j] - p.vx[i], p.vy[j] - p.vy[i], p.omega[i], p.omega[j], ri, rj);
    s.dt = dt;
    const ContactParams& cp = table(p.material[i], p.material[j]);
    // du: how much the surface gap has closed since the bond was made (negative in tension)
    const double du = bonds.rest_gap[b] - (d - ri - rj);
    const double f_n = LinearNormal::elastic_force<true>(cp.get<LinearNormal>(), du, s.k.v_n);
    const double f_t = LinearTangential::bonded_force<true>(cp.get<LinearTangential>(), s.k.v_t, dt, bonds.tangential[b]);
    const double m_roll = contact::visit<contact::RollingModels>(cp.runs[contact::kRolling], [&]<class M>() {
      if constexpr (M::needs_inertia) s.inertia_eff = 1.0 / (p.inv_inertia[i] + p.inv_inertia[j]);
      return M::moment(cp.get<M>(), s, f_n, &bonds.rolling[b]);
    });
    bonds.fj_x[b] = f_n * s.k.nx - f_t * s.k.ny;
    bonds.fj_y[b] = f_n * s.k.ny + f_t * s.k.nx;
    bonds.ti[b] = -ri * f_t + m_roll;
    bonds.tj[b] = -rj * f_t - m_roll;
    const auto& strength = cp.get<LinearBond>();
    if (-f_n > strength.tensile_strength || std::abs(f_t) > strength.shear_strength) bonds.broken[b] = 1;
  }
}

}  // namespace dssi

#pragma once
// The contact kernel's templates, shared by the two translation units that instantiate them:
// forces.cpp (open scenes) and forces_periodic.cpp (periodic cells), so that the two sets of
// kernels compile side by side. Internal to the engine: include forces.hpp instead.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <type_traits>
#include <utility>

#include "engine/contact/law.hpp"
#include "engine/contact_list.hpp"
#include "engine/forces.hpp"
#include "engine/materials.hpp"
#include "engine/parallel.hpp"
#include "engine/particles.hpp"
#include "engine/periodic_cell.hpp"

namespace dssi::pair_pass {

using contact::Kinematics;
using contact::PairForce;

// What a listed pair puts on its two disks this step: the force on j (i gets its negative) and
// each disk's torque; all zero when the disks do not touch, and then the pair's history ends.
struct PairLoads {
  double fx = 0, fy = 0, t_i = 0, t_j = 0;
};

// kPeriodic: pairs join i to an image of j (the list's image_x/y in cell lengths), relative
// velocities include the cell's streaming field rate (.) b, and each touching pair adds to the
// cell's sums (engine/periodic_cell.hpp).
template <class L, bool kPeriodic>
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
  const std::int8_t* __restrict image_x = nullptr;  // kPeriodic only
  const std::int8_t* __restrict image_y = nullptr;
  double length_x = 0, length_y = 0, rate_x = 0, rate_y = 0;
  bool servo = false;  // the cell's servo needs K and C this step

  // Disk i's values and its row of the pair table, read once for all of its pairs: the pair's
  // stores into the force arrays keep GCC from holding them in registers across pairs, so
  // without this every pair reloaded them (and recomputed the row) from memory.
  // (GCC did not hoist omega_i r_i out of the pair loop itself.)
  struct Owner {
    double x, y, vx, vy, w, r, inv_m, inv_i;
    double spin;               // omega_i r_i
    const ContactParams* row;  // table(mat[i], .)
  };
  [[gnu::always_inline]] Owner owner(std::size_t i) const {
    return {x[i], y[i], vx[i], vy[i], w[i], r[i], inv_m[i], inv_i[i], w[i] * r[i], &table.params[mat[i] * table.n]};
  }

  // Pair c's history in a slot of model M: null where M keeps none. A single model that keeps
  // one always has the list's array (a Mixed slot may have none), so it is not tested per pair.
  template <class M>
  [[gnu::always_inline]] static double* history(double* h, std::uint32_t c) {
    if constexpr (!M::history) return nullptr;
    else if constexpr (contact::is_mixed<M>) return h ? &h[c] : nullptr;
    else return &h[c];
  }

  // The state of pair c (i, j) now: false when the disks do not touch. dx, dy: the branch from i
  // to (the image of) j.
  [[gnu::always_inline]] bool touching_state(const Owner& o, std::uint32_t j, std::uint32_t c, contact::ContactState& s,
                                             double& dx, double& dy) const {
    dx = x[j] - o.x;
    dy = y[j] - o.y;
    if constexpr (kPeriodic) {
      dx += image_x[c] * length_x;
      dy += image_y[c] * length_y;
    }
    const double reach = o.r + r[j];
    const double d2 = dx * dx + dy * dy;
    if (d2 >= reach * reach) return false;
    const double d = std::sqrt(d2);
    double dvx = vx[j] - o.vx, dvy = vy[j] - o.vy;
    if constexpr (kPeriodic) {
      dvx += rate_x * dx;
      dvy += rate_y * dy;
    }
    s.k = contact::kinematics(dx, dy, d, dvx, dvy, o.w, w[j], o.r, r[j], o.spin);
    s.overlap = reach - d;
    s.dt = dt;
    if constexpr (L::needs_mass) s.m_eff = 1.0 / (o.inv_m + inv_m[j]);
    if constexpr (L::needs_inertia) s.inertia_eff = 1.0 / (o.inv_i + inv_i[j]);
    return true;
  }
  [[gnu::always_inline]] bool touching_state(std::size_t i, std::uint32_t j, std::uint32_t c, contact::ContactState& s,
                                             double& dx, double& dy) const {
    return touching_state(owner(i), j, c, s, dx, dy);
  }

  // Returns false (and clears the history) when i and j do not touch. `sums`: the block's cell
  // sums (kPeriodic only).
  bool operator()(const Owner& o, std::uint32_t j, std::uint32_t c, PairLoads& out, double* sums = nullptr) const {
    contact::ContactState s;
    double dx, dy;
    if (!touching_state(o, j, c, s, dx, dy)) {
      // (a Mixed slot may run where no pair keeps history: its pointer is then null)
      if constexpr (L::tangential_history) if (!contact::is_mixed<typename L::Tangential> || xi_hist) xi_hist[c] = 0;
      if constexpr (L::rolling_history) if (!contact::is_mixed<typename L::Rolling> || rot_hist) rot_hist[c] = 0;
      return false;
    }
    const ContactParams& params = o.row[mat[j]];
    const PairForce f = contact::touching_contact<L>(params, s, history<typename L::Tangential>(xi_hist, c),
                                                     history<typename L::Rolling>(rot_hist, c));
    // force on j = f_n n + f_t t, with t = (-n_y, n_x)
    if constexpr (L::tangential_force) {
      out.fx = f.f_n * s.k.nx - f.f_t * s.k.ny;
      out.fy = f.f_n * s.k.ny + f.f_t * s.k.nx;
    } else {
      out.fx = f.f_n * s.k.nx;
      out.fy = f.f_n * s.k.ny;
    }
    // Without a rolling model m_roll is +0, and adding it only turns a -0 into +0, which the
    // torque sums (starting at +0, so never -0) cannot tell apart: it is left out.
    if constexpr (L::torques && !L::rolling_moment) {
      out.t_i = -o.r * f.f_t;
      out.t_j = -r[j] * f.f_t;
    } else if constexpr (L::torques) {
      out.t_i = -o.r * f.f_t + f.m_roll;
      out.t_j = -r[j] * f.f_t - f.m_roll;
    }
    if constexpr (kPeriodic) add_cell_sums(params, s, dx, dy, out, sums);
    return true;
  }
  bool operator()(std::size_t i, std::uint32_t j, std::uint32_t c, PairLoads& out, double* sums = nullptr) const {
    return (*this)(owner(i), j, c, out, sums);
  }

  // Love-Weber numerators f (x) b, and (for a servo) the affine response of this contact's
  // normal spring and dashpot to a strain of each axis: a strain e_x shortens the contact by
  // e_x b_x n_x, so d sigma_xx = (1/V) k_n d^2 n_x^4 e_x (docs/physics.md, "Periodic cell").
  void add_cell_sums(const ContactParams& cp, const contact::ContactState& s, double dx, double dy,
                     const PairLoads& f, double* sums) const {
    sums[0] += f.fx * dx;
    sums[1] += f.fx * dy;
    sums[2] += f.fy * dx;
    sums[3] += f.fy * dy;
    if (!servo) return;
    contact::Tangent t;
    if constexpr (contact::is_mixed<typename L::Normal>)
      t = contact::visit<contact::NormalModels>(cp.runs[contact::kNormal], [&]<class M>() { return M::tangent(cp.get<M>(), s); });
    else
      t = L::Normal::tangent(cp.get<typename L::Normal>(), s);
    const double d2 = s.k.distance * s.k.distance;
    const double nx2 = s.k.nx * s.k.nx, ny2 = s.k.ny * s.k.ny;
    const double wx = d2 * nx2 * nx2, wy = d2 * ny2 * ny2;
    sums[4] += t.stiffness * wx;
    sums[5] += t.stiffness * wy;
    sums[6] += t.dashpot * wx;
    sums[7] += t.dashpot * wy;
  }
};

template <class L, bool kPeriodic = false>
PairKernel<L, kPeriodic> pair_kernel(const Particles& p, const PairTable& table, const ContactList& list, double* xi,
                                     double* rot, double dt) {
  PairKernel<L, kPeriodic> k{p.x.data(),      p.y.data(),        p.vx.data(),          p.vy.data(),
                             p.omega.data(),  p.radius.data(),   p.inv_mass.data(),    p.inv_inertia.data(),
                             p.material.data(), xi,              rot,                  table,
                             dt};
  if constexpr (kPeriodic) {
    k.image_x = list.image_x.data();
    k.image_y = list.image_y.data();
    k.length_x = list.cell.period[0];
    k.length_y = list.cell.period[1];
    k.rate_x = list.cell.strain_rate[0];
    k.rate_y = list.cell.strain_rate[1];
    k.servo = list.cell_servo;
  }
  return k;
}

// One block of the force pass: its particles' accumulators zeroed, then every pair of theirs.
template <class L, bool kPeriodic>
struct BlockPass {
  PairKernel<L, kPeriodic> pair;
  const std::uint32_t *off_, *split_, *slot_base_, *partner_;
  double *fjx_, *fjy_, *tj_, *fx_, *fy_, *torque_;
  double* cell_sums_;  // kPeriodic: kCellSums per block

  void operator()(std::size_t begin, std::size_t end, std::size_t block) const {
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
    double sums[kCellSums] = {};
    for (std::size_t i = begin; i < end; ++i) {
      double fxi = 0, fyi = 0, ti = 0;
      PairLoads l;
      const auto o = pair.owner(i);
      // local pairs: j is in this block, so this thread adds j's share now
      for (std::uint32_t c = off[i]; c < split[i]; ++c) {
        const std::uint32_t j = partner[c];
        if (!pair(o, j, c, l, sums)) continue;
        fx[j] += l.fx;
        fy[j] += l.fy;
        fxi -= l.fx;
        fyi -= l.fy;
        if constexpr (L::torques) {
          torque[j] += l.t_j;
          ti += l.t_i;
        }
      }
      // remote pairs: j's share waits in the pair's slot for the gather
      for (std::uint32_t c = split[i]; c < off[i + 1]; ++c) {
        const std::uint32_t s = slot_base[i] + (c - split[i]);
        // (where no pair turns a disk, tj keeps the zeros of the list's build)
        if (!pair(o, partner[c], c, l, sums)) {
          fjx[s] = fjy[s] = 0;
          if constexpr (L::torques) tj[s] = 0;
          continue;
        }
        fjx[s] = l.fx;
        fjy[s] = l.fy;
        fxi -= l.fx;
        fyi -= l.fy;
        if constexpr (L::torques) {
          tj[s] = l.t_j;
          ti += l.t_i;
        }
      }
      // i's local partner shares (from earlier particles of the block) are already in
      fx[i] += fxi;
      fy[i] += fyi;
      if constexpr (L::torques) torque[i] += ti;
    }
    if constexpr (kPeriodic) std::copy(sums, sums + kCellSums, cell_sums_ + kCellSums * block);
  }
};

// Where a slot switches models per pair (Mixed), GCC left a model's force function, then the
// pair operator, out of line, and the calls pushed each pair's state to memory (forces 15 %
// slower on a biaxial sample of EPSD soil on constant-rolling boundaries): such a block is
// flattened, everything inlined into its loop. The other kernels keep the compiler's own
// choices, which forcing inlining everywhere made 4 % slower (frictionless bed).
template <class L, bool kPeriodic>
[[gnu::flatten]] void flattened_block(const BlockPass<L, kPeriodic>& pass, std::size_t begin, std::size_t end,
                                      std::size_t block) {
  pass(begin, end, block);
}

// The other kernels' block, as a function of its own: inlined into the OpenMP loop's body (as
// GCC 12 chose), the full-physics block ran 1.2x slower (docs/performance.md, "One region per
// step, and the block as a function of its own").
template <class L, bool kPeriodic>
[[gnu::noinline]] void separate_block(const BlockPass<L, kPeriodic>& pass, std::size_t begin, std::size_t end,
                                      std::size_t block) {
  pass(begin, end, block);
}

template <class L, bool kPeriodic>
void contact_forces(Particles& p, const PairTable& table, ContactList& list, double dt, int threads) {
  const std::size_t n = p.size();
  const std::size_t block = std::size_t{1} << list.block_bits;
  const auto blocks = static_cast<std::int64_t>((n + block - 1) / block);
  if constexpr (kPeriodic) list.cell_sums.assign(kCellSums * static_cast<std::size_t>(blocks), 0.0);
  const BlockPass<L, kPeriodic> pass{
      pair_kernel<L, kPeriodic>(p, table, list, list.tangential.empty() ? nullptr : list.tangential.data(),
                                list.rolling.empty() ? nullptr : list.rolling.data(), dt),
      list.offset.data(), list.split.data(), list.slot_base.data(), list.partner.data(),
      list.fj_x.data(),   list.fj_y.data(),  list.tj.data(),        p.fx.data(),
      p.fy.data(),        p.torque.data(),   list.cell_sums.data()};
  const auto run_block = [&](std::size_t b) {
    const std::size_t begin = b * block;
    const std::size_t end = std::min(n, begin + block);
    if constexpr (contact::has_mixed_slot<L>) flattened_block(pass, begin, end, b);
    else separate_block(pass, begin, end, b);
  };
  if (!run_parallel(n, threads)) {
    for (std::int64_t b = 0; b < blocks; ++b) run_block(static_cast<std::size_t>(b));
    return;
  }
  // the update follows these shares (engine/integrate.hpp)
  list.shares.run(static_cast<std::size_t>(blocks), threads, /*follow=*/true, run_block);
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

template <bool kPeriodic, std::size_t... I>
constexpr std::array<ContactForceFn, kKernelCount> make_kernels(std::index_sequence<I...>) {
  return {&contact_forces<LawAt<I>, kPeriodic>...};
}

// The kernel table of one kind (open or periodic), indexed as above; defined in forces.cpp and
// forces_periodic.cpp.
const std::array<ContactForceFn, kKernelCount>& open_kernels();
const std::array<ContactForceFn, kKernelCount>& periodic_kernels();
ContactForceFn generic_kernel(bool periodic);

}  // namespace dssi::pair_pass

#include "engine/forces.hpp"

#include "engine/parallel.hpp"

#include <algorithm>
#include <cmath>
#include <type_traits>

namespace dssi {
namespace {

using contact::Kinematics;
using contact::PairForce;
using contact::RollingSet;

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
  const double* __restrict inv_i;
  const std::uint16_t* __restrict mat;
  double* __restrict xi_hist;
  double* __restrict rot_hist;
  const PairTable& table;
  double dt;

  // Returns false (and clears the history) when i and j do not touch.
  bool operator()(std::size_t i, std::uint32_t j, std::uint32_t c, PairLoads& out) const {
    const double dx = x[j] - x[i], dy = y[j] - y[i], reach = r[i] + r[j];
    const double d2 = dx * dx + dy * dy;
    if (d2 >= reach * reach) {
      if constexpr (L::tangential) xi_hist[c] = 0;
      if constexpr (L::rolling_history) rot_hist[c] = 0;
      return false;
    }
    const double d = std::sqrt(d2);
    const Kinematics k = contact::kinematics(dx, dy, d, vx[j] - vx[i], vy[j] - vy[i], w[i], w[j], r[i], r[j]);
    const ContactParams& cp = table(mat[i], mat[j]);
    double inertia_eff = 0;
    if constexpr (L::rolling_history) inertia_eff = 1.0 / (inv_i[i] + inv_i[j]);
    const PairForce f = contact::touching_contact<L>(cp, k, reach - d, inertia_eff, dt,
                                                     L::tangential ? &xi_hist[c] : nullptr,
                                                     L::rolling_history ? &rot_hist[c] : nullptr);
    // force on j = f_n n + f_t t, with t = (-n_y, n_x)
    out.fx = f.f_n * k.nx - f.f_t * k.ny;
    out.fy = f.f_n * k.ny + f.f_t * k.nx;
    out.t_i = -r[i] * f.f_t + f.m_roll;
    out.t_j = -r[j] * f.f_t - f.m_roll;
    return true;
  }
};

template <class L>
void contact_forces(Particles& p, const PairTable& table, ContactList& list, double dt) {
  const std::size_t n = p.size();
  const PairKernel<L> pair{p.x.data(),     p.y.data(),    p.vx.data(),    p.vy.data(),
                           p.omega.data(), p.radius.data(), p.inv_inertia.data(), p.material.data(),
                           L::tangential ? list.tangential.data() : nullptr,
                           L::rolling_history ? list.rolling.data() : nullptr, table, dt};
  const std::uint32_t* __restrict off = list.offset.data();
  const std::uint32_t* __restrict split = list.split.data();
  const std::uint32_t* __restrict slot_base = list.slot_base.data();
  const std::uint32_t* __restrict partner = list.partner.data();
  double* __restrict fjx = list.fj_x.data();
  double* __restrict fjy = list.fj_y.data();
  double* __restrict tj = list.tj.data();
  double* __restrict fx = p.fx.data();
  double* __restrict fy = p.fy.data();
  double* __restrict torque = p.torque.data();

  const std::size_t block = std::size_t{1} << list.block_bits;
  const auto blocks = static_cast<std::int64_t>((n + block - 1) / block);
#pragma omp parallel for schedule(static) if (worth_parallel(n))
  for (std::int64_t b = 0; b < blocks; ++b) {
    const std::size_t begin = static_cast<std::size_t>(b) * block;
    const std::size_t end = std::min(n, begin + block);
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
}

// Turns run-time feature flags into one instantiation of contact_forces.
template <class Fn>
ContactForceFn with_bool(bool b, Fn&& fn) {
  return b ? fn(std::true_type{}) : fn(std::false_type{});
}

template <bool T, bool D>
ContactForceFn with_rolling(RollingSet r) {
  switch (r) {
    case RollingSet::none: return &contact_forces<contact::Law<T, D, RollingSet::none>>;
    case RollingSet::constant: return &contact_forces<contact::Law<T, D, RollingSet::constant>>;
    case RollingSet::epsd: return &contact_forces<contact::Law<T, D, RollingSet::epsd>>;
    case RollingSet::mixed: return &contact_forces<contact::Law<T, D, RollingSet::mixed>>;
  }
  return nullptr;
}

}  // namespace

ContactForceFn select_contact_kernel(const contact::Features& f) {
  return with_bool(f.tangential, [&](auto t) {
    return with_bool(f.damping, [&](auto d) { return with_rolling<decltype(t)::value, decltype(d)::value>(f.rolling); });
  });
}

ContactForceFn generic_contact_kernel() {
  return &contact_forces<contact::Law<true, true, RollingSet::mixed>>;
}

std::vector<double> contact_force_magnitudes(const Particles& p, const PairTable& table,
                                             const ContactList& list, double dt) {
  using Generic = contact::Law<true, true, RollingSet::mixed>;
  // the kernel advances the history it is given: hand it copies (zeros where the scene keeps none)
  const std::size_t m = list.size();
  std::vector<double> xi = list.tangential.empty() ? std::vector<double>(m, 0.0) : list.tangential;
  std::vector<double> rot = list.rolling.empty() ? std::vector<double>(m, 0.0) : list.rolling;
  const PairKernel<Generic> pair{p.x.data(),     p.y.data(),      p.vx.data(),          p.vy.data(),
                                 p.omega.data(), p.radius.data(), p.inv_inertia.data(), p.material.data(),
                                 xi.data(),      rot.data(),      table,                dt};
  std::vector<double> out(m, 0.0);
  for (std::size_t i = 0; i + 1 < list.offset.size(); ++i)
    for (std::uint32_t c = list.offset[i]; c < list.offset[i + 1]; ++c) {
      PairLoads l;
      if (pair(i, list.partner[c], c, l)) out[c] = std::hypot(l.fx, l.fy);
    }
  return out;
}

void compute_bond_forces(const Particles& p, const PairTable& table, BondList& bonds, double dt) {
  const auto nb = static_cast<std::int64_t>(bonds.size());
#pragma omp parallel for schedule(static) if (worth_parallel(bonds.size()))
  for (std::int64_t bb = 0; bb < nb; ++bb) {
    const auto b = static_cast<std::size_t>(bb);
    const std::uint32_t i = bonds.i[b], j = bonds.j[b];
    const double dx = p.x[j] - p.x[i], dy = p.y[j] - p.y[i];
    const double d = std::sqrt(dx * dx + dy * dy);
    const double ri = p.radius[i], rj = p.radius[j];
    const Kinematics k = contact::kinematics(dx, dy, d, p.vx[j] - p.vx[i], p.vy[j] - p.vy[i],
                                             p.omega[i], p.omega[j], ri, rj);
    const ContactParams& cp = table(p.material[i], p.material[j]);
    // du: how much the surface gap has closed since the bond was made (negative in tension)
    const double du = bonds.rest_gap[b] - (d - ri - rj);
    const double f_n = contact::normal_force<true>(cp.k_n, cp.c_n, du, k.v_n);
    const double f_t =
        contact::bonded_tangential_force<true>(cp.k_t, cp.c_t, k.v_t, dt, bonds.tangential[b]);
    double m_roll = 0;
    if (cp.rolling == RollingModel::constant)
      m_roll = contact::rolling_moment_constant(cp.mu_r, k.r_eff, f_n, k.omega_rel);
    else if (cp.rolling == RollingModel::epsd)
      m_roll = contact::rolling_moment_epsd(cp.mu_r, cp.k_roll, cp.rolling_damping_ratio,
                                            1.0 / (p.inv_inertia[i] + p.inv_inertia[j]), k.r_eff,
                                            f_n, k.omega_rel, dt, bonds.rolling[b]);
    bonds.fj_x[b] = f_n * k.nx - f_t * k.ny;
    bonds.fj_y[b] = f_n * k.ny + f_t * k.nx;
    bonds.ti[b] = -ri * f_t + m_roll;
    bonds.tj[b] = -rj * f_t - m_roll;
    if (-f_n > cp.bond_tensile_strength || std::abs(f_t) > cp.bond_shear_strength)
      bonds.broken[b] = 1;
  }
}

}  // namespace dssi

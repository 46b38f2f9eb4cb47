#include "engine/forces.hpp"

#include "engine/parallel.hpp"

#include <cmath>
#include <type_traits>

namespace dssi {
namespace {

using contact::Kinematics;
using contact::PairForce;
using contact::RollingSet;

template <class L>
void contact_forces(Particles& p, const PairTable& table, ContactList& list, double dt) {
  const auto n = static_cast<std::int64_t>(p.size());
  const double* __restrict x = p.x.data();
  const double* __restrict y = p.y.data();
  const double* __restrict vx = p.vx.data();
  const double* __restrict vy = p.vy.data();
  const double* __restrict w = p.omega.data();
  const double* __restrict r = p.radius.data();
  const double* __restrict inv_i = p.inv_inertia.data();
  const auto* __restrict mat = p.material.data();
  const std::uint32_t* __restrict off = list.offset.data();
  const std::uint32_t* __restrict partner = list.partner.data();
  double* __restrict xi_hist = L::tangential ? list.tangential.data() : nullptr;
  double* __restrict rot_hist = L::rolling_history ? list.rolling.data() : nullptr;
  double* __restrict fjx = list.fj_x.data();
  double* __restrict fjy = list.fj_y.data();
  double* __restrict tj = list.tj.data();

#pragma omp parallel for schedule(static) if (worth_parallel(p.size()))
  for (std::int64_t ii = 0; ii < n; ++ii) {
    const auto i = static_cast<std::size_t>(ii);
    double fxi = 0, fyi = 0, ti = 0;
    const double xi = x[i], yi = y[i], ri = r[i];
    for (std::uint32_t c = off[i]; c < off[i + 1]; ++c) {
      const std::uint32_t j = partner[c];
      const double dx = x[j] - xi, dy = y[j] - yi, reach = ri + r[j];
      const double d2 = dx * dx + dy * dy;
      if (d2 >= reach * reach) {
        // not touching: no force, and the contact's history ends here
        if constexpr (L::tangential) xi_hist[c] = 0;
        if constexpr (L::rolling_history) rot_hist[c] = 0;
        fjx[c] = fjy[c] = tj[c] = 0;
        continue;
      }
      const double d = std::sqrt(d2);
      const Kinematics k =
          contact::kinematics(dx, dy, d, vx[j] - vx[i], vy[j] - vy[i], w[i], w[j], ri, r[j]);
      const ContactParams& cp = table(mat[i], mat[j]);
      double inertia_eff = 0;
      if constexpr (L::rolling_history) inertia_eff = 1.0 / (inv_i[i] + inv_i[j]);
      const PairForce f = contact::touching_contact<L>(
          cp, k, reach - d, inertia_eff, dt, L::tangential ? &xi_hist[c] : nullptr,
          L::rolling_history ? &rot_hist[c] : nullptr);
      // force on j = f_n n + f_t t, with t = (-n_y, n_x)
      const double fx = f.f_n * k.nx - f.f_t * k.ny;
      const double fy = f.f_n * k.ny + f.f_t * k.nx;
      fjx[c] = fx;
      fjy[c] = fy;
      tj[c] = -r[j] * f.f_t - f.m_roll;
      fxi -= fx;
      fyi -= fy;
      ti += -ri * f.f_t + f.m_roll;
    }
    p.fx[i] = fxi;
    p.fy[i] = fyi;
    p.torque[i] = ti;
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

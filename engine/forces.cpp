#include "engine/forces.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <utility>

#include "engine/pair_pass.hpp"
#include "engine/parallel.hpp"

namespace dssi {

using pair_pass::kKernelCount;
using pair_pass::kRollingCount;
using pair_pass::kTangentialCount;

namespace pair_pass {
const std::array<ContactForceFn, kKernelCount>& open_kernels() {
  static constexpr auto kernels = make_kernels<false>(std::make_index_sequence<kKernelCount>{});
  return kernels;
}
ContactForceFn generic_kernel(bool periodic) {
  return periodic ? &contact_forces<contact::GenericLaw, true> : &contact_forces<contact::GenericLaw, false>;
}
}  // namespace pair_pass

namespace {
// A slot's index in the table: its one model, or Mixed.
std::size_t slot_index(const contact::Features& f, contact::Slot s, std::size_t count) {
  return f.mixed(s) ? count - 1 : f.only(s);
}
}  // namespace

ContactForceFn select_contact_kernel(const contact::Features& f, bool periodic) {
  using contact::kNormal, contact::kTangential, contact::kRolling;
  if (f.mixed(kNormal)) return generic_contact_kernel(periodic);
  const std::size_t index = ((f.only(kNormal) * kTangentialCount + slot_index(f, kTangential, kTangentialCount)) * kRollingCount +
                             slot_index(f, kRolling, kRollingCount)) * 2 + (f.damping ? 1 : 0);
  return periodic ? pair_pass::periodic_kernels()[index] : pair_pass::open_kernels()[index];
}

ContactForceFn generic_contact_kernel(bool periodic) { return pair_pass::generic_kernel(periodic); }

std::vector<double> contact_force_magnitudes(const Particles& p, const PairTable& table,
                                             const ContactList& list, double dt) {
  // the kernel advances the history it is given: hand it copies (zeros where the scene keeps none)
  const std::size_t m = list.size();
  std::vector<double> xi = list.tangential.empty() ? std::vector<double>(m, 0.0) : list.tangential;
  std::vector<double> rot = list.rolling.empty() ? std::vector<double>(m, 0.0) : list.rolling;
  std::vector<double> out(m, 0.0);
  auto magnitudes = [&](const auto& pair) {
    double sums[kCellSums] = {};
    for_each_pair(list, [&](std::uint32_t i, std::uint32_t j, std::uint32_t c) {
      pair_pass::PairLoads l;
      if (pair(i, j, c, l, sums)) out[c] = std::hypot(l.fx, l.fy);
    });
  };
  if (list.periodic()) magnitudes(pair_pass::pair_kernel<contact::GenericLaw, true>(p, table, list, xi.data(), rot.data(), dt));
  else magnitudes(pair_pass::pair_kernel<contact::GenericLaw, false>(p, table, list, xi.data(), rot.data(), dt));
  return out;
}

namespace {
// The branch from i to the nearest image of j.
void nearest_branch(const Particles& p, std::uint32_t i, std::uint32_t j, const CellFrame* cell, double& dx, double& dy) {
  dx = p.x[j] - p.x[i];
  dy = p.y[j] - p.y[i];
  if (cell) {  // a bond may join disks wrapped to opposite sides
    const double* period = cell->period;
    if (period[0] > 0) dx -= period[0] * std::nearbyint(dx / period[0]);
    if (period[1] > 0) dy -= period[1] * std::nearbyint(dy / period[1]);
  }
}
}  // namespace

BondEvaluation evaluate_bond(const Particles& p, const PairTable& table, const BondList& bonds, std::size_t b, double dt,
                             const CellFrame* cell, double& xi, double& rotation) {
  using contact::LinearNormal, contact::LinearTangential;
  const std::uint32_t i = bonds.i[b], j = bonds.j[b];
  double dx, dy;
  nearest_branch(p, i, j, cell, dx, dy);
  const double d = std::sqrt(dx * dx + dy * dy);
  const double ri = p.radius[i], rj = p.radius[j];
  BondEvaluation e;
  contact::ContactState& s = e.s;
  double dvx = p.vx[j] - p.vx[i], dvy = p.vy[j] - p.vy[i];
  if (cell) {  // the streaming field's share (engine/periodic_cell.hpp)
    dvx += cell->strain_rate[0] * dx;
    dvy += cell->strain_rate[1] * dy;
  }
  s.k = contact::kinematics(dx, dy, d, dvx, dvy, p.omega[i], p.omega[j], ri, rj);
  s.dt = dt;
  const ContactParams& cp = table(p.material[i], p.material[j]);
  // du: how much the surface gap has closed since the bond was made (negative in tension)
  e.du = bonds.rest_gap[b] - (d - ri - rj);
  e.f.f_n = LinearNormal::elastic_force<true>(cp.get<LinearNormal>(), e.du, s.k.v_n);
  e.f.f_t = LinearTangential::bonded_force<true>(cp.get<LinearTangential>(), s.k.v_t, dt, xi);
  e.f.m_roll = contact::visit<contact::RollingModels>(cp.runs[contact::kRolling], [&]<class M>() {
    if constexpr (M::needs_inertia) s.inertia_eff = 1.0 / (p.inv_inertia[i] + p.inv_inertia[j]);
    return M::moment(cp.get<M>(), s, e.f.f_n, &rotation);
  });
  return e;
}

void add_bond_cell_sums(const Particles& p, const PairTable& table, const BondList& bonds, const CellFrame& cell,
                        double* sums) {
  for (std::size_t b = 0; b < bonds.size(); ++b) {
    double dx, dy;
    nearest_branch(p, bonds.i[b], bonds.j[b], &cell, dx, dy);
    sums[0] += bonds.fj_x[b] * dx;
    sums[1] += bonds.fj_x[b] * dy;
    sums[2] += bonds.fj_y[b] * dx;
    sums[3] += bonds.fj_y[b] * dy;
    const auto& normal = table(p.material[bonds.i[b]], p.material[bonds.j[b]]).get<contact::LinearNormal>();
    const double d2 = dx * dx + dy * dy;
    if (!(d2 > 0)) continue;
    const double wx = dx * dx * dx * dx / d2, wy = dy * dy * dy * dy / d2;  // d^2 n^4
    sums[4] += normal.k_n * wx;
    sums[5] += normal.k_n * wy;
    sums[6] += normal.c_n * wx;
    sums[7] += normal.c_n * wy;
  }
}

void compute_bond_forces(const Particles& p, const PairTable& table, BondList& bonds, double dt, int threads,
                         const CellFrame* cell) {
  using contact::LinearBond;
  parallel_for(bonds.size(), threads, [&](std::size_t b) {
    const std::uint32_t i = bonds.i[b], j = bonds.j[b];
    const BondEvaluation e = evaluate_bond(p, table, bonds, b, dt, cell, bonds.tangential[b], bonds.rolling[b]);
    const contact::PairForce& f = e.f;
    bonds.fj_x[b] = f.f_n * e.s.k.nx - f.f_t * e.s.k.ny;
    bonds.fj_y[b] = f.f_n * e.s.k.ny + f.f_t * e.s.k.nx;
    bonds.ti[b] = -p.radius[i] * f.f_t + f.m_roll;
    bonds.tj[b] = -p.radius[j] * f.f_t - f.m_roll;
    const auto& strength = table(p.material[i], p.material[j]).get<LinearBond>();
    if (-f.f_n > strength.tensile_strength || std::abs(f.f_t) > strength.shear_strength) bonds.broken[b] = 1;
  });
}

}  // namespace dssi

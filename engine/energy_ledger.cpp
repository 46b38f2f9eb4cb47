#include "engine/energy_ledger.hpp"

#include <algorithm>
#include <cmath>

#include "engine/forces.hpp"
#include "engine/pair_pass.hpp"
#include "engine/parallel.hpp"

namespace dssi {
namespace {

using contact::GenericLaw;

// The ledger's passes run over the force pass's blocks of particles (a function of the particle
// count alone, ContactList::block_bits): the blocks, not the threads, fix the order of every
// sum, so the ledger is the same bits for any thread count.
std::size_t block_count(std::size_t n, std::size_t block) { return (n + block - 1) / block; }

// A contact's split, from its law run on copies of its history: its record, the energy its
// springs store after the step's update, and their energy before it (at t_{n-1}).
struct Split {
  LedgerContact c;
  double energy = 0, u_t0 = 0, u_r0 = 0;
  double v_t = 0, omega_rel = 0;  // this step's (lagged) rates, t_{n-1} to t_n
};

struct Spring {
  double k;
  bool history;
};

Spring tangential_spring(const ContactParams& cp, const contact::ContactState& s) {
  return contact::visit<contact::TangentialModels>(
      cp.runs[contact::kTangential], [&]<class M>() { return Spring{M::stiffness(cp.get<M>(), s), M::history}; });
}
Spring rolling_spring(const ContactParams& cp, const contact::ContactState& s) {
  return contact::visit<contact::RollingModels>(
      cp.runs[contact::kRolling], [&]<class M>() { return Spring{M::angular_stiffness(cp.get<M>(), s), M::history}; });
}

// The parts of a record common to contacts and bonds, given the springs' stiffness and state.
void fill_split(Split& out, const contact::ContactState& s, const contact::PairForce& f, double f_n_spring, double normal_energy,
                Spring t, Spring r, double xi0, double xi, double rot0, double rot) {
  LedgerContact& c = out.c;
  c.nx = s.k.nx;
  c.ny = s.k.ny;
  c.f_n = f.f_n;
  c.f_n_spring = f_n_spring;
  c.f_t = f.f_t;
  c.m = f.m_roll;
  // the laws advance their springs by this very expression: any other value is the cap's
  const bool slip = t.history && xi != xi0 + s.k.v_t * s.dt;
  c.f_t_dashpot = slip ? 0.0 : f.f_t + t.k * xi;
  c.u_t = 0.5 * t.k * xi * xi;
  c.u_r = 0.5 * r.k * rot * rot;
  out.u_t0 = 0.5 * t.k * xi0 * xi0;
  out.u_r0 = 0.5 * r.k * rot0 * rot0;
  out.v_t = s.k.v_t;
  out.omega_rel = s.k.omega_rel;
  out.energy = normal_energy + c.u_t + c.u_r;
}

Split split_contact(const ContactParams& cp, const contact::ContactState& s, double xi0, double rot0) {
  double xi = xi0, rot = rot0;
  const contact::PairForce f = contact::touching_contact<GenericLaw>(cp, s, &xi, &rot);
  const contact::Elastic normal = contact::visit<contact::NormalModels>(
      cp.runs[contact::kNormal], [&]<class M>() { return M::elastic(cp.get<M>(), s); });
  Split out;
  fill_split(out, s, f, normal.force, normal.energy, tangential_spring(cp, s), rolling_spring(cp, s), xi0, xi, rot0, rot);
  return out;
}

Split split_bond(const Particles& p, const PairTable& table, const BondList& bonds, std::size_t b, double dt,
                 const CellFrame* cell) {
  double xi = bonds.tangential[b], rot = bonds.rolling[b];
  const double xi0 = xi, rot0 = rot;
  const BondEvaluation e = evaluate_bond(p, table, bonds, b, dt, cell, xi, rot);
  const ContactParams& cp = table(p.material[bonds.i[b]], p.material[bonds.j[b]]);
  const contact::Elastic normal = contact::LinearNormal::elastic(cp.get<contact::LinearNormal>(), e.du);
  // a bond's tangential spring never slips
  const Spring t{cp.get<contact::LinearTangential>().k_t, false};
  Split out;
  fill_split(out, e.s, e.f, normal.force, normal.energy, t, rolling_spring(cp, e.s), xi0, xi, rot0, rot);
  out.c.i = bonds.i[b];
  out.c.j = bonds.j[b];
  out.c.r_i = p.radius[out.c.i];
  out.c.r_j = p.radius[out.c.j];
  return out;
}

// Ordering of a block's records: by particle, its pairs by j, then its walls by index (a wall
// record's i is the wall, its j the particle).
std::uint32_t owner(const LedgerContact& c) { return c.wall ? c.j : c.i; }
bool ordered(const LedgerContact& a, const LedgerContact& b) {
  if (owner(a) != owner(b)) return owner(a) < owner(b);
  if (a.wall != b.wall) return !a.wall;
  return a.wall ? a.i < b.i : a.j < b.j;
}

// The tangential rate of contact c's frame at the velocities the particles hold now, v_{n-1/2}:
// what the last step's tangential force works on over t_{n-1}..t_n.
double tangential_rate(const Particles& p, const WallSet& walls, const LedgerContact& c) {
  double vix = 0, viy = 0, wi = 0;
  if (c.wall) {
    vix = walls.walls[c.i].vx;
    viy = walls.walls[c.i].vy;
  } else {
    vix = p.vx[c.i];
    viy = p.vy[c.i];
    wi = p.omega[c.i];
  }
  const double dvx = p.vx[c.j] - vix, dvy = p.vy[c.j] - viy;
  return -dvx * c.ny + dvy * c.nx - (wi * c.r_i + p.omega[c.j] * c.r_j);
}
double rolling_rate(const Particles& p, const LedgerContact& c) {
  return (c.wall ? 0.0 : p.omega[c.i]) - p.omega[c.j];
}

// One contact's tangential and rolling books over t_{n-1}..t_n, kept on the interval its springs
// see: the work of the mean of the last and this step's forces, less the springs' energy change.
// `last` is the contact's record of the last step (null if it was not touching), `now` this
// step's (null if it has ended). A sticking linear spring's work and energy change cancel exactly.
void add_contact_books(const Particles& p, const WallSet& walls, const LedgerContact* last, const Split* now, double dt,
                       double* flow) {
  double work_t = 0, dashpot = 0, work_r = 0, du_t = 0, du_r = 0;
  if (last) {
    const double v = tangential_rate(p, walls, *last), w = rolling_rate(p, *last);
    work_t += 0.5 * last->f_t * v * dt;
    dashpot += 0.5 * last->f_t_dashpot * v * dt;
    work_r += 0.5 * last->m * w * dt;
  }
  if (now) {
    work_t += 0.5 * now->c.f_t * now->v_t * dt;
    dashpot += 0.5 * now->c.f_t_dashpot * now->v_t * dt;
    work_r += 0.5 * now->c.m * now->omega_rel * dt;
    du_t = now->c.u_t - now->u_t0;
    du_r = now->c.u_r - now->u_r0;
  } else {
    // ended: its springs' energy is released with its history
    du_t = -last->u_t;
    du_r = -last->u_r;
  }
  flow[kContactTangentialDamping] -= dashpot;
  flow[kContactFriction] -= work_t - dashpot + du_t;
  flow[kContactRolling] -= work_r + du_r;
}

// This block's contacts at x_n, and their books against the last step's records, into `out_sums`
// (summed in locals: neighbouring blocks' sums share a cache line).
template <bool kPeriodic>
void split_block(EnergyLedger& ledger, const Particles& p, const PairTable& table, const ContactList& list,
                 const WallSet& walls, double dt, std::size_t b, double* out_sums) {
  double sums[1 + kContactFlowCount] = {};
  const auto kernel = pair_pass::pair_kernel<GenericLaw, kPeriodic>(p, table, list, nullptr, nullptr, dt);
  std::vector<LedgerContact>& out = ledger.blocks[b];
  const std::vector<LedgerContact>& last = ledger.last_blocks[b];
  out.clear();
  std::size_t k_last = 0;
  double* flow = sums + 1;
  auto record = [&](Split& split) {
    // the last step's contacts before this one have ended
    while (k_last < last.size() && ordered(last[k_last], split.c)) {
      add_contact_books(p, walls, &last[k_last], nullptr, dt, flow);
      ++k_last;
    }
    const bool same = k_last < last.size() && !ordered(split.c, last[k_last]);
    add_contact_books(p, walls, same ? &last[k_last] : nullptr, &split, dt, flow);
    if (same) ++k_last;
    out.push_back(split.c);
    sums[0] += split.energy;
  };
  const std::size_t n = p.size();
  const std::size_t size = ledger.block_size;
  for (std::size_t i = b * size; i < std::min(n, (b + 1) * size); ++i) {
    for (std::uint32_t c = list.offset[i]; c < list.offset[i + 1]; ++c) {
      const std::uint32_t j = list.partner[c];
      contact::ContactState s;
      double dx, dy;
      if (!kernel.touching_state(i, j, c, s, dx, dy)) continue;
      const double xi = list.tangential.empty() ? 0.0 : list.tangential[c];
      const double rot = list.rolling.empty() ? 0.0 : list.rolling[c];
      Split split = split_contact(table(p.material[i], p.material[j]), s, xi, rot);
      split.c.i = static_cast<std::uint32_t>(i);
      split.c.j = j;
      split.c.r_i = p.radius[i];
      split.c.r_j = p.radius[j];
      record(split);
    }
    if (p.fixed[i]) continue;
    for (std::size_t k = 0; k < walls.walls.size(); ++k) {
      const Wall& w = walls.walls[k];
      WallHit hit;
      if (!wall_touch(w, p.x[i], p.y[i], p.radius[i], hit)) continue;
      const contact::ContactState s = wall_contact_state(w, p, i, hit, dt);
      Split split = split_contact(table(w.material, p.material[i]), s, walls.tangential[k * n + i], walls.rolling[k * n + i]);
      split.c.wall = true;
      split.c.i = static_cast<std::uint32_t>(k);
      split.c.j = static_cast<std::uint32_t>(i);
      split.c.r_j = p.radius[i];
      record(split);
    }
  }
  for (; k_last < last.size(); ++k_last) add_contact_books(p, walls, &last[k_last], nullptr, dt, flow);
  std::copy(std::begin(sums), std::end(sums), out_sums);
}

// The whole-step velocity of particle q: the mean of its half steps'.
struct Velocity {
  double x, y, w;
};
Velocity whole_step(const EnergyLedger& l, const Particles& p, std::size_t q) {
  return {0.5 * (l.vx_old[q] + p.vx[q]), 0.5 * (l.vy_old[q] + p.vy[q]), 0.5 * (l.omega_old[q] + p.omega[q])};
}

// What one contact's normal dashpot and (for a wall) the wall's motion did over the step.
void add_contact_flows(const EnergyLedger& l, const Particles& p, const WallSet& walls, const LedgerContact& c, double dt,
                       double* flow) {
  Velocity vi{0, 0, 0};
  if (c.wall) {
    const Wall& w = walls.walls[c.i];
    vi.x = 0.5 * (l.wall_vx_old[c.i] + w.vx);
    vi.y = 0.5 * (l.wall_vy_old[c.i] + w.vy);
  } else {
    vi = whole_step(l, p, c.i);
  }
  const Velocity vj = whole_step(l, p, c.j);
  const double v_n = (vj.x - vi.x) * c.nx + (vj.y - vi.y) * c.ny;
  flow[kFlowNormalDamping] -= (c.f_n - c.f_n_spring) * v_n * dt;
  if (c.wall) {
    // the wall's push on the disk, over the wall's own motion
    const double fx = c.f_n * c.nx - c.f_t * c.ny, fy = c.f_n * c.ny + c.f_t * c.nx;
    flow[kFlowWalls] += (fx * vi.x + fy * vi.y) * dt;
  }
}

}  // namespace

void ledger_before_forces(EnergyLedger& ledger, const Particles& p, const PairTable& table, const ContactList& list,
                          const BondList& bonds, const WallSet& walls, const CellFrame* cell, double dt, int threads) {
  ledger.block_size = std::size_t{1} << list.block_bits;
  const std::size_t n = p.size(), blocks = block_count(n, ledger.block_size);
  std::swap(ledger.blocks, ledger.last_blocks);
  ledger.blocks.resize(blocks);
  ledger.last_blocks.resize(blocks);
  ledger.vx_old = p.vx;
  ledger.vy_old = p.vy;
  ledger.omega_old = p.omega;
  ledger.wall_vx_old.clear();
  ledger.wall_vy_old.clear();
  for (const Wall& w : walls.walls) {
    ledger.wall_vx_old.push_back(w.vx);
    ledger.wall_vy_old.push_back(w.vy);
  }
  // per block: the springs' energy, then the contact flows
  constexpr std::size_t kSums = 1 + kContactFlowCount;
  std::vector<double> sums(kSums * blocks, 0.0);
  const bool periodic = list.periodic();
  parallel_for(blocks, threads, [&](std::size_t b) {
    if (periodic) split_block<true>(ledger, p, table, list, walls, dt, b, &sums[kSums * b]);
    else split_block<false>(ledger, p, table, list, walls, dt, b, &sums[kSums * b]);
  }, n);
  std::swap(ledger.bond_contacts, ledger.last_bond_contacts);
  ledger.bond_contacts.resize(bonds.size());
  ledger.bond_energy.resize(bonds.size());
  std::vector<double> bond_flow(kContactFlowCount * bonds.size(), 0.0);
  const bool had_last = ledger.last_bond_contacts.size() == bonds.size();
  parallel_for(bonds.size(), threads, [&](std::size_t b) {
    const Split split = split_bond(p, table, bonds, b, dt, cell);
    add_contact_books(p, walls, had_last ? &ledger.last_bond_contacts[b] : nullptr, &split, dt, &bond_flow[kContactFlowCount * b]);
    ledger.bond_contacts[b] = split.c;
    ledger.bond_energy[b] = split.energy;
  });
  ledger.now.elastic_contacts = 0;
  std::array<double, kContactFlowCount> flow{};
  for (std::size_t b = 0; b < blocks; ++b) {
    ledger.now.elastic_contacts += sums[kSums * b];
    for (std::size_t f = 0; f < kContactFlowCount; ++f) flow[f] += sums[kSums * b + 1 + f];
  }
  ledger.now.elastic_bonds = 0;
  for (std::size_t b = 0; b < bonds.size(); ++b) {
    ledger.now.elastic_bonds += ledger.bond_energy[b];
    for (std::size_t f = 0; f < kContactFlowCount; ++f) flow[f] += bond_flow[kContactFlowCount * b + f];
  }
  // the first step's books are for t_{-1}..t_0, before they open
  if (ledger.started)
    for (std::size_t f = 0; f < kContactFlowCount; ++f) ledger.contact_sum[f] += flow[f];
}

void ledger_after_update(EnergyLedger& ledger, const Particles& p, const WallSet& walls, const StepLoads& loads,
                         const StepMotion& motion, bool any_motion, Gravity g, double dt, int threads) {
  const std::size_t n = p.size(), blocks = block_count(n, ledger.block_size);
  // per block: kinetic energy, then the flows' increments
  constexpr std::size_t kSums = 1 + kFlowCount;
  std::vector<double> sums(kSums * blocks, 0.0);
  parallel_for(blocks, threads, [&](std::size_t b) {
    double s[kSums] = {};  // in locals: neighbouring blocks' sums share a cache line
    double* flow = s + 1;
    for (const LedgerContact& c : ledger.blocks[b]) add_contact_flows(ledger, p, walls, c, dt, flow);
    for (std::size_t q = b * ledger.block_size; q < std::min(n, (b + 1) * ledger.block_size); ++q) {
      if (p.fixed[q]) continue;
      const Velocity v = whole_step(ledger, p, q);
      const double vx0 = ledger.vx_old[q], vy0 = ledger.vy_old[q], w0 = ledger.omega_old[q];
      s[0] += 0.25 * p.mass[q] * (vx0 * vx0 + vy0 * vy0 + p.vx[q] * p.vx[q] + p.vy[q] * p.vy[q]) +
              0.25 * p.inertia[q] * (w0 * w0 + p.omega[q] * p.omega[q]);
      flow[kFlowGravity] += p.mass[q] * (g.x * v.x + g.y * v.y) * dt;
      const auto grp = p.group[q];
      flow[kFlowLoads] += (loads.fx[grp] * v.x + loads.fy[grp] * v.y + loads.torque[grp] * v.w) * dt;
      if (!any_motion) continue;
      // a prescribed component's kinetic energy changes by what the constraint does beyond the
      // forces: the constraint's work
      const std::uint8_t mask = motion.mask[grp];
      if (mask & (kMoveVx | kMoveUx)) flow[kFlowMotion] += 0.5 * p.mass[q] * (p.vx[q] * p.vx[q] - vx0 * vx0) - p.fx[q] * v.x * dt;
      if (mask & (kMoveVy | kMoveUy)) flow[kFlowMotion] += 0.5 * p.mass[q] * (p.vy[q] * p.vy[q] - vy0 * vy0) - p.fy[q] * v.y * dt;
      if (mask & kMoveOmega) flow[kFlowMotion] += 0.5 * p.inertia[q] * (p.omega[q] * p.omega[q] - w0 * w0) - p.torque[q] * v.w * dt;
    }
    std::copy(s, s + kSums, &sums[kSums * b]);
  }, n);
  std::array<double, kFlowCount> step{};
  for (const LedgerContact& c : ledger.bond_contacts) add_contact_flows(ledger, p, walls, c, dt, step.data());
  double kinetic = 0;
  for (std::size_t b = 0; b < blocks; ++b) {
    kinetic += sums[kSums * b];
    for (std::size_t f = 0; f < kFlowCount; ++f) step[f] += sums[kSums * b + 1 + f];
  }
  if (!ledger.started) {
    ledger.flow_first = step;
    ledger.started = true;
  }
  std::array<double, kFlowCount> flow{};
  for (std::size_t f = 0; f < kFlowCount; ++f) {
    ledger.flow_sum[f] += step[f];
    ledger.flow_last[f] = step[f];
    // the trapezoid over t_0..t_n: every step's increment, the first and the last by half
    flow[f] = ledger.flow_sum[f] - 0.5 * (ledger.flow_first[f] + ledger.flow_last[f]);
  }
  EnergyBalance& now = ledger.now;
  now.kinetic = kinetic;
  now.normal_damping = flow[kFlowNormalDamping];
  now.tangential_damping = ledger.contact_sum[kContactTangentialDamping];
  now.friction = ledger.contact_sum[kContactFriction];
  now.rolling = ledger.contact_sum[kContactRolling];
  now.bond_breakage = ledger.jump_bond_breakage;
  now.gravity = flow[kFlowGravity];
  now.loads = flow[kFlowLoads];
  now.motion = flow[kFlowMotion] + ledger.jump_motion;
  now.walls = flow[kFlowWalls];
}

void ledger_bonds_broken(EnergyLedger& ledger, const BondList& bonds) {
  std::vector<LedgerContact> kept;
  for (std::size_t b = 0; b < bonds.size() && b < ledger.bond_energy.size(); ++b) {
    if (bonds.broken[b]) ledger.jump_bond_breakage += ledger.bond_energy[b];
    else kept.push_back(ledger.bond_contacts[b]);
  }
  // the intact bonds' records, in the order the bond list keeps them
  ledger.bond_contacts = std::move(kept);
}

void ledger_particle_frozen(EnergyLedger& ledger, const Particles& p, std::size_t i) {
  ledger.jump_motion -= kinetic_energy_of(p, i);
}

}  // namespace dssi

#include "engine/world.hpp"

#include "engine/spatial_order.hpp"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <sstream>
#include <string>
#include <tuple>
#include <utility>

namespace dssi {

std::vector<bool> materials_present(const Particles& p, std::size_t n_materials) {
  std::vector<bool> present(n_materials, false);
  for (auto m : p.material) present[m] = true;
  return present;
}

std::vector<bool> materials_in_contact(const Particles& p, const std::vector<Wall>& walls, std::size_t n_materials) {
  std::vector<bool> present = materials_present(p, n_materials);
  for (const auto& w : walls)
    if (w.material < n_materials) present[w.material] = true;
  return present;
}

std::vector<std::uint8_t> kinematic_particles(const Particles& p, const std::vector<GroupMotion>& motions) {
  std::vector<std::uint8_t> kinematic(p.size(), 0);
  for (const auto& m : motions)
    if (m.x != MotionKind::free && m.y != MotionKind::free && m.rotation != MotionKind::free)
      for (std::size_t i = 0; i < p.size(); ++i)
        if (p.group[i] == m.group) kinematic[i] = 1;
  return kinematic;
}

namespace {
// Whether a particle of this scene can ever turn: some pair runs a tangential or rolling model,
// or there are bonds or walls (whose contacts may), a torque load, a prescribed rotation or a
// spin to begin with. Where none can, the update leaves rotation out (integrate.hpp, kTurns):
// every torque is then +0 and adding it changes no omega or theta, unless one is -0 (which
// +0 would turn into +0) or an inverse inertia is not finite (0 x inf is NaN): those turn too.
bool can_turn(const contact::Features& f, bool bonds, bool walls, const std::vector<GroupLoad>& loads,
              const std::vector<GroupMotion>& motions, const Particles& p) {
  if (f.models[contact::kTangential] != 0 || f.models[contact::kRolling] != 0 || bonds || walls) return true;
  for (const auto& l : loads)
    if (!l.torque.empty()) return true;
  for (const auto& m : motions)
    if (m.rotation != MotionKind::free) return true;
  for (std::size_t i = 0; i < p.size(); ++i)
    if (p.omega[i] != 0 || std::signbit(p.omega[i]) || std::signbit(p.theta[i]) || !std::isfinite(p.inv_inertia[i]))
      return true;
  return false;
}
}  // namespace

std::vector<std::uint32_t> coordination_numbers(const World& w) {
  const Particles& p = w.particles();
  const std::size_t n = p.size();
  std::vector<std::uint32_t> z(n, 0);
  for_each_touching(p, w.contacts(), [&](std::uint32_t i, std::uint32_t j, std::uint32_t, double) {
    ++z[i];
    ++z[j];
  });
  const BondList& bonds = w.bonds();
  for (std::size_t k = 0; k < bonds.size(); ++k) {
    if (bonds.broken[k]) continue;
    ++z[bonds.i[k]];
    ++z[bonds.j[k]];
  }
  for (const Wall& wall : w.walls().walls)
    for (std::size_t i = 0; i < n; ++i)
      if (!p.fixed[i] && touches(wall, p.x[i], p.y[i], p.radius[i])) ++z[i];
  return z;
}

double rattler_kinetic_energy(const World& w) {
  const Particles& p = w.particles();
  const std::vector<std::uint32_t> z = coordination_numbers(w);
  double e = 0;
  for (std::size_t i = 0; i < p.size(); ++i)
    if (!p.fixed[i] && z[i] == 0) e += kinetic_energy_of(p, i);
  return e;
}

CriticalStep scene_critical_step(const Scene& scene) {
  const std::vector<bool> in_contact = materials_in_contact(scene.particles, scene.walls, scene.materials.size());
  const PairTable table = resolve_pairs(scene.materials, scene.pairs, in_contact);
  return critical_time_step(scene.particles, table, kinematic_particles(scene.particles, scene.motions), in_contact);
}

World::World(Scene scene, int threads) : scene_(std::move(scene)), threads_(threads) {
  p_ = std::move(scene_.particles);
  p_.shrink_to_fit();
  scene_.particles = Particles{};
  if (!(scene_.dt > 0)) throw SceneError("dt must be positive", "dt");
  const std::size_t n_groups = std::max<std::size_t>(scene_.groups.size(), 1);
  for (auto g : p_.group)
    if (g >= n_groups) throw SceneError("particle group id out of range", "particles");
  for (auto m : p_.material)
    if (m >= scene_.materials.size()) throw SceneError("particle material id out of range", "particles");

  const std::size_t nm = scene_.materials.size();
  const std::vector<bool> in_contact = materials_in_contact(p_, scene_.walls, nm);
  table_ = resolve_pairs(scene_.materials, scene_.pairs, in_contact);
  // the pair kernel serves the particles' materials only; the walls run their own pass
  features_ = contact::features_of(table_, materials_present(p_, nm));
  critical_ = critical_time_step(p_, table_, kinematic_particles(p_, scene_.motions), in_contact);
  walls_ = make_walls(std::move(scene_.walls), p_.size(), nm);
  scene_.walls.clear();
  for (const auto& h : scene_.wall_history) {
    if (h.i >= p_.size()) throw SceneError("saved wall contact with an invalid particle", "particles");
    const auto& ws = walls_.walls;
    const auto it = std::find_if(ws.begin(), ws.end(), [&](const Wall& w) { return w.name == h.wall; });
    if (it == ws.end()) continue;  // this scene has no such wall: its history has ended
    const auto k = static_cast<std::size_t>(it - ws.begin());
    walls_.tangential[k * p_.size() + h.i] = h.tangential;
    walls_.rolling[k * p_.size() + h.i] = h.rolling;
  }
  scene_.wall_history.clear();
  if (scene_.dt > critical_.dt && !scene_.allow_unstable_dt) {
    const auto& a = scene_.materials[critical_.material_a].name;
    const auto& b = scene_.materials[critical_.material_b].name;
    std::ostringstream msg;
    msg.precision(4);
    msg << "dt = " << scene_.dt << " s is above the critical time step " << critical_.dt
        << " s (limited by " << a << "-" << b << " contacts of the lightest " << a
        << " particle: omega = " << critical_.omega << " rad/s, zeta = " << critical_.zeta
        << "). Lower dt, or set allow_unstable_dt: true to run anyway.";
    throw SceneError(msg.str(), "dt");
  }

  cell_ = make_cell_state(scene_.periodic, p_.size());
  if (scene_.saved_cell) {
    // where the saved run left the cell, exactly (not through the scene's bounds, which round)
    const CellState& saved = *scene_.saved_cell;
    for (int a = 0; a < 2; ++a) {
      if (saved.periodic[a] != cell_.periodic[a]) throw SceneError("the saved periodic cell has other axes than this scene's", "periodic");
      if (!saved.periodic[a]) continue;
      cell_.centre[a] = saved.centre[a];
      cell_.length[a] = cell_.length0[a] = cell_.length_built[a] = saved.length[a];
      cell_.strain_rate[a] = saved.strain_rate[a];
      cell_.servo_response[a] = saved.servo_response[a];
    }
    scene_.saved_cell.reset();
  }
  if (scene_.energy && scene_.periodic.deforms())
    throw SceneError("the energy bookkeeping covers open scenes and fixed periodic cells; it does not count the work of a deforming cell", "periodic");
  if (scene_.periodic.deforms())
    for (const auto& m : scene_.motions)
      if (m.x == MotionKind::displacement || m.y == MotionKind::displacement)
        throw SceneError("a deforming periodic cell moves every particle with it; a prescribed displacement cannot follow (prescribe a velocity, relative to the cell)", "motion");
  max_diameter_ = max_diameter(p_);
  GridWrap wrap;
  if (cell_.any()) wrap = wrap_particles(cell_, p_, max_diameter_ + scene_.skin, threads_);
  // which particles came from a saved state (their bonds are the saved ones), in the engine's order
  std::vector<std::uint8_t> restored(p_.size(), 0);
  std::fill_n(restored.begin(), std::min(scene_.restored_particles, p_.size()), std::uint8_t{1});
  if (scene_.resume && !scene_.resume->order.empty()) order_particles(scene_.resume->order, restored);
  else if (scene_.spatial_order) {
    order_particles(spatial_order(p_, max_diameter_ + scene_.skin, order_tile()), restored);
  }
  else order_particles({}, restored);
  if (features_.bonds) bonds_ = make_bonds(p_, table_, scene_.bond_tolerance, grid_, threads_, restored, wrap);
  for (const auto& b : scene_.saved_bonds) {
    if (b.i >= b.j || b.j >= scene_.restored_particles) throw SceneError("saved bond between invalid particles", "particles");
    const std::uint32_t a = index_[b.i], c = index_[b.j];
    bonds_.add(a, c, b.rest_gap);
    bonds_.tangential.back() = b.tangential;
    // the rolling history is omega_i - omega_j integrated: it changes sign with the pair's ends
    bonds_.rolling.back() = a < c ? b.rolling : -b.rolling;
  }
  // by pair, so that the saved bonds' order in the file does not decide the sums' order
  if (scene_.spatial_order && !scene_.saved_bonds.empty()) bonds_.sort_by_pair();
  if (!scene_.saved_bonds.empty()) bonds_.index(p_.size());
  list_options_.skin = scene_.skin;
  list_options_.threads = threads_;
  list_options_.tangential_history = features_.tangential_history;
  list_options_.rolling_history = features_.rolling_history;
  contact_kernel_ = select_contact_kernel(features_, cell_.any());
  list_.cell_servo = scene_.periodic.control[0].kind == CellAxisControl::Kind::stress ||
                     scene_.periodic.control[1].kind == CellAxisControl::Kind::stress;
  groups_ = index_groups(p_, n_groups);
  group_sizes_ = group_sizes(groups_);
  for (const auto& l : scene_.loads)
    if (l.group >= n_groups) throw SceneError("load group id out of range", "loads");
  for (const auto& m : scene_.motions)
    if (m.group >= n_groups) throw SceneError("motion group id out of range", "motion");
  turns_ = can_turn(features_, !bonds_.empty(), !walls_.empty(), scene_.loads, scene_.motions, p_);
  rebuild_contacts();
  restore_contact_history(scene_.contact_history);
  scene_.contact_history.clear();
  scene_.saved_bonds.clear();
  if (scene_.resume) resume_at(*scene_.resume);
  scene_.resume.reset();
}

void World::order_particles(std::vector<std::uint32_t> order, std::vector<std::uint8_t>& restored) {
  const std::size_t n = p_.size();
  if (order.empty()) {
    ids_.resize(n);
    std::iota(ids_.begin(), ids_.end(), 0u);
    index_ = ids_;
    return;
  }
  std::vector<std::uint8_t> seen(n, 0);
  bool valid = order.size() == n;
  for (std::size_t k = 0; valid && k < n; ++k) valid = order[k] < n && !seen[order[k]]++;
  if (!valid) throw SceneError("the particle order is not a permutation of the particles", "resume");
  permute_particles(p_, order);
  permute(restored, order);
  permute(cell_.image_x, order);
  permute(cell_.image_y, order);
  permute_wall_histories(order);
  index_ = inverse_order(order);
  ids_ = std::move(order);
}

void World::permute_wall_histories(const std::vector<std::uint32_t>& order) {
  // one row of particles per wall
  const std::size_t n = p_.size();
  for (auto* h : {&walls_.tangential, &walls_.rolling})
    for (std::size_t k = 0; k < walls_.walls.size(); ++k) {
      std::vector<double> row(h->begin() + static_cast<std::ptrdiff_t>(k * n), h->begin() + static_cast<std::ptrdiff_t>((k + 1) * n));
      for (std::size_t i = 0; i < n; ++i) (*h)[k * n + i] = row[order[i]];
    }
}

std::uint32_t World::order_tile() const {
  // a tile of about one force-pass block (a disk a cell): 2^(bits / 2) cells a side
  return 1u << ((pair_block_bits(p_.size()) + 1) / 2);
}

// A check at fixed steps, not at the list's builds: a run resumed from a checkpoint builds its
// list at other steps, and must sort at the same ones to keep the straight run's bits. Left
// out: a periodic cell (its images per particle and per bond would have to follow) and the
// energy ledger (it pairs this step's contacts with the last step's by particle).
bool World::reorder_due() const {
  return scene_.spatial_order && scene_.reorder_every > 0 && step_ > 0 && step_ % scene_.reorder_every == 0 &&
         !cell_.any() && !scene_.energy;
}

void World::reorder_particles() {
  if (cell_.any() || scene_.energy)
    throw std::logic_error("sorting mid-run covers open scenes without the energy ledger (World::reorder_due)");
  const std::size_t n = p_.size();
  const std::vector<std::uint32_t> order = spatial_order(p_, max_diameter_ + scene_.skin, order_tile());
  // the pairs' histories by the scene's ids, put back on the list built in the new order; the
  // old list goes before that one is built, so that the two are never held at once
  const std::vector<SavedContact> contacts = saved_contacts();
  const std::uint64_t builds = list_.builds;
  list_ = ContactList{};  // (an open scene's list: no cell servo to keep)
  list_.builds = builds;
  permute_particles(p_, order);
  permute_wall_histories(order);
  const std::vector<std::uint32_t> place = inverse_order(order);
  for (std::size_t b = 0; b < bonds_.size(); ++b) {
    std::uint32_t a = place[bonds_.i[b]], c = place[bonds_.j[b]];
    // the rolling history (omega_i - omega_j integrated) changes sign with the pair's ends
    if (a > c) std::swap(a, c), bonds_.rolling[b] = -bonds_.rolling[b];
    bonds_.i[b] = a, bonds_.j[b] = c;
  }
  if (!bonds_.empty()) {
    bonds_.sort_by_pair();  // the bonds' sums follow their order, as a fresh world's do
    bonds_.index(n);
  }
  std::vector<std::uint32_t> ids(n);
  for (std::size_t k = 0; k < n; ++k) ids[k] = ids_[order[k]];
  index_ = inverse_order(ids);
  ids_ = std::move(ids);
  groups_ = index_groups(p_, groups_.offset.size() - 1);
  rebuild_contacts();
  restore_contact_history(contacts);
  ++reorders_;
}

void World::resume_at(const ResumePoint& r) {
  const std::size_t n = p_.size();
  if (r.x0.size() != n || r.y0.size() != n) throw SceneError("the checkpoint's reference positions do not match its particles", "resume");
  step_ = r.step;
  escaped_ = r.escaped;
  // the checkpoint lists particles by id, as the scene does
  for (std::size_t k = 0; k < n; ++k) {
    p_.x0[k] = r.x0[ids_[k]];
    p_.y0[k] = r.y0[ids_[k]];
  }
  if (cell_.any()) {
    if (r.image_x.size() != n || r.image_y.size() != n) throw SceneError("the checkpoint's cell images do not match its particles", "resume");
    for (std::size_t k = 0; k < n; ++k) {
      cell_.image_x[k] = r.image_x[ids_[k]];
      cell_.image_y[k] = r.image_y[ids_[k]];
    }
    for (int a = 0; a < 2; ++a)
      if (cell_.periodic[a]) cell_.length0[a] = r.cell_length0[a];
  }
  for (std::size_t k = 0; k < walls_.walls.size(); ++k) {
    Wall& w = walls_.walls[k];
    const auto it = std::find_if(r.walls.begin(), r.walls.end(), [&](const SavedWallMotion& m) { return m.wall == w.name; });
    if (it == r.walls.end()) throw SceneError("the checkpoint has no wall named '" + w.name + "'", "resume");
    w.ax = it->ax, w.ay = it->ay, w.bx = it->bx, w.by = it->by, w.vx = it->vx, w.vy = it->vy;
    walls_.ux[k] = it->ux;
    walls_.uy[k] = it->uy;
    walls_.servo_stiffness[k] = it->servo_stiffness;
  }
}

void World::restore_contact_history(const std::vector<SavedContact>& saved) {
  for (const auto& s : saved) {
    if (s.i >= s.j || s.j >= p_.size()) throw SceneError("saved contact between invalid particles", "particles");
    // by id in the file; the list's pair runs from the lower engine index, and the rolling
    // history (omega_i - omega_j integrated) changes sign with the pair's ends
    const std::uint32_t a = std::min(index_[s.i], index_[s.j]), b = std::max(index_[s.i], index_[s.j]);
    const auto first = list_.partner.begin() + list_.offset[a];
    const auto last = list_.partner.begin() + list_.offset[a + 1];
    const auto it = std::lower_bound(first, last, b);
    if (it == last || *it != b) continue;  // no longer neighbours: its history has ended
    const auto c = static_cast<std::size_t>(it - list_.partner.begin());
    if (!list_.tangential.empty()) list_.tangential[c] = s.tangential;
    if (!list_.rolling.empty()) list_.rolling[c] = index_[s.i] < index_[s.j] ? s.rolling : -s.rolling;
  }
}

std::vector<SavedContact> World::saved_contacts() const {
  std::vector<SavedContact> out;
  for_each_pair(list_, [&](std::uint32_t i, std::uint32_t j, std::uint32_t c) {
    const double t = list_.tangential.empty() ? 0.0 : list_.tangential[c];
    const double r = list_.rolling.empty() ? 0.0 : list_.rolling[c];
    if (t == 0.0 && r == 0.0) return;
    if (ids_[i] < ids_[j]) out.push_back({ids_[i], ids_[j], t, r});
    else out.push_back({ids_[j], ids_[i], t, -r});
  });
  std::sort(out.begin(), out.end(), [](const SavedContact& a, const SavedContact& b) { return std::tie(a.i, a.j) < std::tie(b.i, b.j); });
  return out;
}

std::vector<SavedBond> World::saved_bonds() const {
  std::vector<SavedBond> out;
  for (std::size_t b = 0; b < bonds_.size(); ++b) {
    const std::uint32_t i = ids_[bonds_.i[b]], j = ids_[bonds_.j[b]];
    if (i < j) out.push_back({i, j, bonds_.rest_gap[b], bonds_.tangential[b], bonds_.rolling[b]});
    else out.push_back({j, i, bonds_.rest_gap[b], bonds_.tangential[b], -bonds_.rolling[b]});
  }
  // in the list's order, which a run resumed from them must keep (the bonds' sums follow it)
  return out;
}

std::vector<SavedWallContact> World::saved_wall_contacts() const {
  std::vector<SavedWallContact> out;
  const std::size_t n = p_.size();
  for (std::size_t k = 0; k < walls_.walls.size(); ++k)
    for (std::size_t id = 0; id < n; ++id) {
      const std::size_t i = index_[id];
      const double t = walls_.tangential[k * n + i], r = walls_.rolling[k * n + i];
      if (t != 0.0 || r != 0.0) out.push_back({walls_.walls[k].name, static_cast<std::uint32_t>(id), t, r});
    }
  return out;
}

void World::use_pair_lanes(PairLanes lanes) {
  const ContactForceFn lane_kernel = select_lane_kernel(features_, cell_.any(), lanes);
  contact_kernel_ = lane_kernel ? lane_kernel : select_contact_kernel(features_, cell_.any());
  lanes_ = lane_kernel ? lanes : PairLanes::scalar;
  lane_kernel_ = nullptr;
  lanes_eligible_ = false;
  in_lanes_ = lane_kernel != nullptr;
}

void World::use_pair_lanes_where_they_pay(PairLanes lanes) {
  lane_kernel_ = select_lane_kernel(features_, cell_.any(), lanes);
  lanes_ = lane_kernel_ ? lanes : PairLanes::scalar;
  scalar_kernel_ = select_contact_kernel(features_, cell_.any());
  lane_trials_.clear();
  choose_lanes();
}

// At each list's build: whether the lanes may pay on it; step() then runs the kernel the trial
// says. The trial goes on where it was when a list falls below the share and the next rises
// above it again: a bed hovering at the share would otherwise start one at every other build.
// Either kernel is the same function of the state, so the choice can change mid-run without
// changing a bit.
void World::choose_lanes() {
  if (!lane_kernel_) return;
  list_touching_share_ = touching_share(p_, list_, threads_);
  lanes_eligible_ = lanes_may_pay(list_touching_share_);
}

LaneTrial& World::lane_trial_here() {
  // a runner's thread tuner moves between counts (runner/thread_tuner.hpp): each keeps its own
  // choice, so a window at the other count times the kernel that count runs, not a trial
  const auto t = static_cast<std::size_t>(thread_count(threads_));
  if (lane_trials_.size() <= t) lane_trials_.resize(t + 1);
  return lane_trials_[t];
}

const LaneTrial& World::lane_trial() const {
  static const LaneTrial kNotYet;
  const auto t = static_cast<std::size_t>(thread_count(threads_));
  return t < lane_trials_.size() ? lane_trials_[t] : kNotYet;
}

void World::use_generic_kernel() {
  contact_kernel_ = generic_contact_kernel(cell_.any());
  lanes_ = PairLanes::scalar;
  lane_kernel_ = nullptr;
  lanes_eligible_ = false;
  in_lanes_ = false;
  list_options_.tangential_history = list_options_.rolling_history = true;
  rebuild_contacts();
}

void World::freeze_escaped() {
  const double* lo = scene_.domain_lower;
  const double* hi = scene_.domain_upper;
  for (std::size_t i = 0; i < p_.size(); ++i) {
    if (p_.fixed[i]) continue;
    const bool inside = p_.x[i] >= lo[0] && p_.x[i] <= hi[0] && p_.y[i] >= lo[1] && p_.y[i] <= hi[1];
    if (inside) continue;
    if (scene_.energy) ledger_particle_frozen(ledger_, p_, i);
    p_.fix(i);
    ++escaped_;
  }
}

void World::rebuild_contacts() {
  // a particle can only have left the domain if it moved far enough to trigger this rebuild
  if (scene_.has_domain) freeze_escaped();
  if (cell_.any()) {
    list_options_.wrap = wrap_particles(cell_, p_, max_diameter_ + scene_.skin, threads_);
    for (int a = 0; a < 2; ++a) cell_.length_built[a] = cell_.length[a];
  }
  rebuild_contact_list(p_, list_options_, bonds_.empty() ? nullptr : &bonds_, grid_, list_);
  sync_list_cell();
  choose_lanes();
  rebuild_ = false;
}

void World::sync_list_cell() {
  // the images' lengths and the streaming field (the last step's: lagged as the velocities are),
  // for the kernel, the bonds and readers of the list
  for (int a = 0; a < 2; ++a) {
    list_.cell.period[a] = cell_.periodic[a] ? cell_.length[a] : 0.0;
    list_.cell.strain_rate[a] = cell_.strain_rate[a];
  }
}

void World::step() {
  const double dt = scene_.dt;
  const double t = time();
  double t0 = omp_get_wtime();
  if (reorder_due() && spatial_disorder(p_, max_diameter_ + scene_.skin, order_tile()) > kReorderDisorder)
    reorder_particles();
  else if (rebuild_)
    rebuild_contacts();
  double t1 = omp_get_wtime();
  const bool periodic = cell_.any();
  if (scene_.energy) ledger_before_forces(ledger_, p_, table_, list_, bonds_, walls_, periodic ? &list_.cell : nullptr, dt, threads_);
  // where the lanes may run, the trial says which kernel does, and times it
  LaneTrial* const trial = lane_kernel_ && lanes_eligible_ ? &lane_trial_here() : nullptr;
  if (lane_kernel_) {
    in_lanes_ = trial && trial->lanes_next();
    contact_kernel_ = in_lanes_ ? lane_kernel_ : scalar_kernel_;
  }
  const double k0 = trial ? omp_get_wtime() : 0.0;
  contact_kernel_(p_, table_, list_, dt, threads_);
  if (trial) trial->timed(omp_get_wtime() - k0, list_.size(), list_touching_share_);
  lane_steps_ += in_lanes_ ? 1 : 0;
  if (!bonds_.empty()) compute_bond_forces(p_, table_, bonds_, dt, threads_, periodic ? &list_.cell : nullptr);
  // the bonds' share of the cell's stress, on the branches their forces were computed on
  double bond_sums[kCellSums] = {};
  if (periodic && !bonds_.empty()) add_bond_cell_sums(p_, table_, bonds_, list_.cell, bond_sums);
  if (!walls_.empty()) wall_contact_forces(p_, table_, walls_, dt, threads_);
  double t2 = omp_get_wtime();

  evaluate_loads(scene_.loads, group_sizes_, t, loads_);
  const bool motion = !scene_.motions.empty();
  if (motion) evaluate_motion(scene_.motions, group_sizes_.size(), t, dt, motion_);
  const bool bonds = !bonds_.empty();
  // the update specialised on whether bonds and prescribed motion exist, whether every group's
  // loads are the same, and whether anything can turn: [turns][bonds][motion][uniform loads]
  // (bonds turn their disks, so can_turn is true wherever there are bonds, and bonds only ever
  // break: the entries without turning but with bonds are never chosen)
  using Update = decltype(&integrate_leapfrog<false, false, false, true>);
  static constexpr Update kUpdate[2][2][2][2] = {
      {{{&integrate_leapfrog<false, false, false, false>, &integrate_leapfrog<false, false, true, false>},
        {&integrate_leapfrog<false, true, false, false>, &integrate_leapfrog<false, true, true, false>}},
       {{nullptr, nullptr}, {nullptr, nullptr}}},
      {{{&integrate_leapfrog<false, false, false, true>, &integrate_leapfrog<false, false, true, true>},
        {&integrate_leapfrog<false, true, false, true>, &integrate_leapfrog<false, true, true, true>}},
       {{&integrate_leapfrog<true, false, false, true>, &integrate_leapfrog<true, false, true, true>},
        {&integrate_leapfrog<true, true, false, true>, &integrate_leapfrog<true, true, true, true>}}}};
  const double max_d2 =
      kUpdate[turns_][bonds][motion][loads_.uniform](p_, list_, bonds_, loads_, motion_, scene_.gravity, dt, threads_);
  if (!walls_.empty()) advance_walls(walls_, t, dt, scene_.thickness);
  if (scene_.energy) ledger_after_update(ledger_, p_, walls_, loads_, motion_, motion, scene_.gravity, dt, threads_);
  if (periodic) {
    measure_cell(cell_, list_, bond_sums, scene_.thickness, dt);
    control_cell(scene_.periodic, cell_, t, dt);
    deform_cell(cell_, p_, list_, dt, threads_);
    wrap_crossings(cell_, p_, list_, threads_);
    sync_list_cell();
  }
  ++step_;

  // The list holds every pair within r_i + r_j + skin at build time; it stays complete while no
  // particle has moved more than half the skin (less the cell's strain since, in a periodic cell).
  const double half_skin = periodic ? cell_skin_margin(cell_, scene_.skin, max_diameter_) : 0.5 * scene_.skin;
  if (scene_.skin <= 0 || half_skin <= 0 || max_d2 > half_skin * half_skin) rebuild_ = true;
  if (bonds) {
    bool any_broken = false;
    for (auto b : bonds_.broken) any_broken |= (b != 0);
    if (any_broken) {
      if (scene_.energy) ledger_bonds_broken(ledger_, bonds_);
      bonds_.remove_broken(p_.size());
      rebuild_ = true;
    }
  }
  double t3 = omp_get_wtime();
  times_.search += t1 - t0;
  times_.forces += t2 - t1;
  times_.update += t3 - t2;
}

void World::run(std::uint64_t steps) {
  for (std::uint64_t s = 0; s < steps; ++s) step();
}

}  // namespace dssi

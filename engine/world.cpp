#include "engine/world.hpp"

#include <omp.h>

#include <cmath>
#include <string>
#include <utility>

namespace dssi {

World::World(Scene scene) : scene_(std::move(scene)) {
  p_ = std::move(scene_.particles);
  scene_.particles = Particles{};
  if (!(scene_.dt > 0)) throw SceneError("dt must be positive");
  const std::size_t n_groups = std::max<std::size_t>(scene_.groups.size(), 1);
  for (auto g : p_.group)
    if (g >= n_groups) throw SceneError("particle group id out of range");
  for (auto m : p_.material)
    if (m >= scene_.materials.size()) throw SceneError("particle material id out of range");

  table_ = resolve_pairs(scene_.materials, scene_.pairs);
  std::vector<bool> present(scene_.materials.size(), false);
  for (auto m : p_.material) present[m] = true;
  features_ = contact::features_of(table_, present);

  critical_ = critical_time_step(p_, table_);
  if (scene_.dt > critical_.dt && !scene_.allow_unstable_dt) {
    const auto& a = scene_.materials[critical_.material_a].name;
    const auto& b = scene_.materials[critical_.material_b].name;
    throw SceneError("dt = " + std::to_string(scene_.dt) + " s is above the critical time step " +
                     std::to_string(critical_.dt) + " s (limited by " + a + "-" + b +
                     " contacts of the lightest " + a + " particle: omega = " +
                     std::to_string(critical_.omega) + " rad/s, zeta = " +
                     std::to_string(critical_.zeta) +
                     "). Lower dt, or set allow_unstable_dt: true to run anyway.");
  }

  if (features_.bonds) bonds_ = make_bonds(p_, table_, scene_.bond_tolerance, grid_);
  list_options_.skin = scene_.skin;
  list_options_.tangential_history = features_.tangential;
  list_options_.rolling_history = features_.rolling == contact::RollingSet::epsd ||
                                  features_.rolling == contact::RollingSet::mixed;
  contact_kernel_ = select_contact_kernel(features_);
  group_sizes_ = group_sizes(p_, n_groups);
  for (const auto& l : scene_.loads)
    if (l.group >= n_groups) throw SceneError("load group id out of range");
  for (const auto& m : scene_.motions)
    if (m.group >= n_groups) throw SceneError("motion group id out of range");
  rebuild_contacts();
}

void World::use_generic_kernel() {
  contact_kernel_ = generic_contact_kernel();
  list_options_.tangential_history = list_options_.rolling_history = true;
  rebuild_contacts();
}

void World::rebuild_contacts() {
  rebuild_contact_list(p_, list_options_, bonds_.empty() ? nullptr : &bonds_, grid_, list_);
  rebuild_ = false;
}

void World::step() {
  const double dt = scene_.dt;
  const double t = time();
  double t0 = omp_get_wtime();
  if (rebuild_) rebuild_contacts();
  double t1 = omp_get_wtime();
  contact_kernel_(p_, table_, list_, dt);
  if (!bonds_.empty()) compute_bond_forces(p_, table_, bonds_, dt);
  double t2 = omp_get_wtime();

  evaluate_loads(scene_.loads, group_sizes_, t, loads_);
  const bool motion = !scene_.motions.empty();
  if (motion) evaluate_motion(scene_.motions, group_sizes_.size(), t, dt, motion_);
  const bool bonds = !bonds_.empty();
  double max_d2 = 0;
  if (bonds && motion)
    max_d2 = integrate_leapfrog<true, true>(p_, list_, bonds_, loads_, motion_, scene_.gravity, dt);
  else if (bonds)
    max_d2 = integrate_leapfrog<true, false>(p_, list_, bonds_, loads_, motion_, scene_.gravity, dt);
  else if (motion)
    max_d2 = integrate_leapfrog<false, true>(p_, list_, bonds_, loads_, motion_, scene_.gravity, dt);
  else
    max_d2 = integrate_leapfrog<false, false>(p_, list_, bonds_, loads_, motion_, scene_.gravity, dt);
  ++step_;

  // The list holds every pair within r_i + r_j + skin at build time; it stays complete while no
  // particle has moved more than half the skin.
  const double half_skin = 0.5 * scene_.skin;
  if (scene_.skin <= 0 || max_d2 > half_skin * half_skin) rebuild_ = true;
  if (bonds) {
    bool any_broken = false;
    for (auto b : bonds_.broken) any_broken |= (b != 0);
    if (any_broken) {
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

#pragma once
// The simulation state and its time step, a pipeline over the particle arrays:
//   [search]  rebuild the contact list when some particle moved more than skin / 2
//   [forces]  contact pass (parallel over particles' own pairs) + bond pass
//   [update]  gather + gravity + loads + leapfrog kick/drift + prescribed motion
//   [cell]    a periodic cell's stress, its control, and its homogeneous strain
//   [bonds]   drop bonds that broke in this step (rare; forces a new search)
#include <cstdint>
#include <stdexcept>
#include <string>

#include "engine/bond_list.hpp"
#include "engine/cell_grid.hpp"
#include "engine/contact/law.hpp"
#include "engine/contact_list.hpp"
#include "engine/energy_ledger.hpp"
#include "engine/forces.hpp"
#include "engine/lane_trial.hpp"
#include "engine/pair_lanes.hpp"
#include "engine/parallel.hpp"
#include "engine/scene.hpp"
#include "engine/scene_error.hpp"
#include "engine/stability.hpp"

namespace dssi {

struct PhaseTimes {
  double search = 0, forces = 0, update = 0;  // seconds of wall time
  // The wall time inside World::step: the denominator of every particle-steps-per-second figure
  // (summary.json, the logs, tools/bench.py, tools/ab.sh), so none counts reading or writing.
  [[nodiscard]] double stepping() const { return search + forces + update; }
};

// Which materials some particle has, by id.
std::vector<bool> materials_present(const Particles& p, std::size_t n_materials);
// Which materials meet in contacts: some particle's or some flat wall's.
std::vector<bool> materials_in_contact(const Particles& p, const std::vector<Wall>& walls, std::size_t n_materials);
// Particles whose every motion component is prescribed: driven, not integrated (the critical
// step leaves them out).
std::vector<std::uint8_t> kinematic_particles(const Particles& p, const std::vector<GroupMotion>& motions);
// The critical step of a scene as World would find it, without building one (no bonds, no
// contact list): for `accuracy:` presets. Throws SceneError for pairs that cannot meet.
CriticalStep scene_critical_step(const Scene& scene);

// The share of consecutive particles out of spatial order (spatial_disorder) past which a
// scene's reorder_every check sorts them again: docs/performance.md, "Sorting again mid-run".
inline constexpr double kReorderDisorder = 0.05;

class World;
// Per particle: its touching contacts (by geometry, to the image across a periodic seam), intact
// bonds and flat-wall contacts.
std::vector<std::uint32_t> coordination_numbers(const World& w);
// The kinetic energy of the free particles that touch nothing (z = 0): rattlers, whose motion no
// contact damps (a grain caged in a packing without gravity spins on for ever).
double rattler_kinetic_energy(const World& w);

class World {
 public:
  // Validates the scene (critical dt), makes the bonds and the first contact list. `threads`:
  // the engine's threads (0: OpenMP's default); results do not depend on it.
  explicit World(Scene scene, int threads = 0);

  void step();
  void run(std::uint64_t steps);

  [[nodiscard]] const Particles& particles() const { return p_; }
  [[nodiscard]] const Scene& scene() const { return scene_; }
  [[nodiscard]] const PairTable& pairs() const { return table_; }
  [[nodiscard]] const ContactList& contacts() const { return list_; }
  [[nodiscard]] const GroupIndex& groups() const { return groups_; }
  [[nodiscard]] const BondList& bonds() const { return bonds_; }
  [[nodiscard]] const WallSet& walls() const { return walls_; }
  [[nodiscard]] const CellState& cell() const { return cell_; }
  [[nodiscard]] const contact::Features& features() const { return features_; }
  [[nodiscard]] const CriticalStep& critical_step() const { return critical_; }
  // The energy ledger (Scene::energy) at the last step's force evaluation, time() - dt; all
  // zero before the first step or without the ledger.
  [[nodiscard]] const EnergyBalance& energy() const { return ledger_.now; }
  [[nodiscard]] bool energy_started() const { return ledger_.started; }
  [[nodiscard]] const PhaseTimes& phase_times() const { return times_; }
  [[nodiscard]] std::uint64_t step_count() const { return step_; }
  [[nodiscard]] double time() const { return static_cast<double>(step_) * scene_.dt; }
  [[nodiscard]] double dt() const { return scene_.dt; }
  [[nodiscard]] int threads() const { return thread_count(threads_); }
  // The engine's order against the scene's: particles()[k] is the scene's particle ids()[k],
  // and the scene's particle id is particles()[index_of(id)]. Identity without spatial order.
  // Everything the world hands out by particle (saved contacts, bonds, wall contacts) is by id.
  [[nodiscard]] const std::vector<std::uint32_t>& ids() const { return ids_; }
  [[nodiscard]] std::uint32_t id_of(std::size_t k) const { return ids_[k]; }
  [[nodiscard]] std::uint32_t index_of(std::size_t id) const { return index_[id]; }
  // Sorts the particles into spatial order now, every history carried over (what
  // Scene::reorder_every does when a flow has mixed the order); the state afterwards is the
  // state a fresh world in spatial order would make of this one's, bit for bit. Open scenes
  // without the energy ledger only (reorder_due).
  void reorder_particles();
  // Times the particles were sorted again mid-run (Scene::reorder_every).
  [[nodiscard]] std::uint64_t reorders() const { return reorders_; }
  // Particles frozen after leaving the scene's domain.
  [[nodiscard]] std::uint64_t escaped() const { return escaped_; }

  // The state a later scene needs to resume exactly: every pair with history, every bond.
  [[nodiscard]] std::vector<SavedContact> saved_contacts() const;
  [[nodiscard]] std::vector<SavedBond> saved_bonds() const;
  [[nodiscard]] std::vector<SavedWallContact> saved_wall_contacts() const;

  // For benchmarks and tests: run the kernel with every slot compiled in (same physics), with
  // the history storage it needs.
  void use_generic_kernel();
  // Runs the contact kernel in these SIMD lanes at every step where they cover the scene's
  // physics, else the scalar kernel (engine/pair_lanes.hpp): the same bits either way. A world
  // starts scalar.
  void use_pair_lanes(PairLanes lanes);
  // The same, but only where they pay: on the contact lists where they may (lanes_may_pay,
  // decided at each list's build from the share of its pairs that touch), and there only while
  // they time faster than the scalar kernel (engine/lane_trial.hpp); the scalar kernel elsewhere.
  void use_pair_lanes_where_they_pay(PairLanes lanes);
  // The lanes the kernel runs in (where they pay, if so asked): scalar where none cover the
  // physics (or the generic kernel).
  [[nodiscard]] PairLanes pair_lanes() const { return lanes_; }
  // Steps whose contact kernel ran in lanes.
  [[nodiscard]] std::uint64_t lane_steps() const { return lane_steps_; }
  // Where the lanes run where they pay: the timing trials between them and the scalar kernel at
  // the present thread count (each count has its own: the faster kernel may differ).
  [[nodiscard]] const LaneTrial& lane_trial() const;
  // Whether some particle can turn; where none can, the update leaves rotation out (the same
  // bits: tests/test_turning.cpp).
  [[nodiscard]] bool turns() const { return turns_; }
  // Threads for the steps to come: any count gives the same bits, so this may change mid-run.
  void set_threads(int threads) {
    threads_ = threads;
    list_options_.threads = threads;
  }
  // Forces a contact-list rebuild at the next step (after the state was edited from outside).
  void invalidate_contacts() { rebuild_ = true; }

 private:
  void rebuild_contacts();
  void choose_lanes();
  LaneTrial& lane_trial_here();
  void sync_list_cell();
  void freeze_escaped();
  void restore_contact_history(const std::vector<SavedContact>& saved);
  void resume_at(const ResumePoint& r);
  void order_particles(std::vector<std::uint32_t> order, std::vector<std::uint8_t>& restored);
  void permute_wall_histories(const std::vector<std::uint32_t>& order);
  [[nodiscard]] std::uint32_t order_tile() const;
  [[nodiscard]] bool reorder_due() const;

  Scene scene_;
  int threads_ = 0;
  Particles p_;
  std::vector<std::uint32_t> ids_, index_;  // engine order -> scene id, and back
  PairTable table_;
  contact::Features features_;
  CriticalStep critical_;
  ContactListOptions list_options_;
  CellGrid grid_;
  ContactList list_;
  BondList bonds_;
  WallSet walls_;
  CellState cell_;
  EnergyLedger ledger_;
  double max_diameter_ = 0;
  ContactForceFn contact_kernel_ = nullptr;
  PairLanes lanes_ = PairLanes::scalar;
  ContactForceFn lane_kernel_ = nullptr;  // where use_pair_lanes_where_they_pay found one
  ContactForceFn scalar_kernel_ = nullptr;  // and the kernel it runs where they do not pay
  bool lanes_eligible_ = false;           // lanes_may_pay says the lanes may pay on this list
  std::vector<LaneTrial> lane_trials_;    // and these say whether they do, by thread count
  double list_touching_share_ = 0;        // of this list's pairs, at its build (the trial hears it)
  bool in_lanes_ = false;                 // contact_kernel_ is a lane kernel
  std::uint64_t lane_steps_ = 0;
  GroupIndex groups_;
  std::vector<std::uint32_t> group_sizes_;
  StepLoads loads_;
  StepMotion motion_;
  std::uint64_t step_ = 0;
  bool rebuild_ = true;
  bool turns_ = true;  // some particle can turn (can_turn in world.cpp), fixed at construction
  std::uint64_t escaped_ = 0;
  std::uint64_t reorders_ = 0;
  PhaseTimes times_;
};

}  // namespace dssi

#pragma once
// The contact law composed from its slots, specialised at compile time on the models a scene
// uses. A scene whose pairs all run one model per slot gets a kernel with only that code (no
// friction, rolling or dashpot code where the scene has none); a scene that mixes models runs
// the generic law, which switches on each pair's models at run time. Both are made from the
// registry's lists, so a new model needs no line here.
#include <cstdint>
#include <vector>

#include "engine/contact/registry.hpp"
#include "engine/materials.hpp"

namespace dssi::contact {

// Which models the kernel runs at the pairs of materials present in a scene.
struct Features {
  // per slot, a bit per model that some pair runs (`none` left out for tangential and rolling)
  std::array<std::uint32_t, kSlotCount> models{};
  bool damping = false;  // some pair's models have a dashpot
  bool bonds = false;    // some pair of bonded materials is present
  bool tangential_history = false, rolling_history = false;
  // at most one model per contact slot (normal, tangential, rolling): a specialised kernel
  [[nodiscard]] bool uniform() const;
  // the one model of a slot (0, `none`, when no pair runs one)
  [[nodiscard]] std::uint8_t only(Slot s) const;
};

Features features_of(const PairTable& table, const std::vector<bool>& material_present);

// A specialised law: one model per slot, the dashpots compiled in or out. Every pair runs the
// slot's model, those for which it is inactive with parameters that make it transmit nothing.
template <class N, class T, class R, bool kDamping>
struct Law {
  using Normal = N;
  using Tangential = T;
  using Rolling = R;
  static constexpr bool generic = false;
  static constexpr bool damping = kDamping;
  static constexpr bool tangential_history = T::history;
  static constexpr bool rolling_history = R::history;
  static constexpr bool needs_mass = N::needs_mass || T::needs_mass;
  static constexpr bool needs_inertia = R::needs_inertia;
};

// Every model of every slot, chosen per pair at run time.
struct GenericLaw {
  static constexpr bool generic = true;
  static constexpr bool damping = true;
  static constexpr bool tangential_history = true;
  static constexpr bool rolling_history = true;
  static constexpr bool needs_mass = true;
  static constexpr bool needs_inertia = true;
};

// What one contact transmits: force on j along n and t, and the rolling moment on i
// (i gets -f, j gets +f; the tangential force also turns each disk by -r f_t).
struct PairForce {
  double f_n = 0, f_t = 0, m_roll = 0;
};

// A compression-only contact with overlap > 0. `xi` and `rotation` are this pair's history
// (null where the law keeps none).
template <class L>
inline PairForce touching_contact(const ContactParams& p, const ContactState& s, double* xi,
                                  double* rotation) {
  PairForce out;
  if constexpr (L::generic) {
    out.f_n = visit<NormalModels>(p.runs[kNormal], [&]<class M>() { return M::template force<true>(p.get<M>(), s); });
    out.f_t = visit<TangentialModels>(p.runs[kTangential], [&]<class M>() {
      return M::template force<true>(p.get<M>(), s, out.f_n, xi);
    });
    out.m_roll = visit<RollingModels>(p.runs[kRolling], [&]<class M>() { return M::moment(p.get<M>(), s, out.f_n, rotation); });
  } else {
    out.f_n = L::Normal::template force<L::damping>(p.get<typename L::Normal>(), s);
    out.f_t = L::Tangential::template force<L::damping>(p.get<typename L::Tangential>(), s, out.f_n, xi);
    out.m_roll = L::Rolling::moment(p.get<typename L::Rolling>(), s, out.f_n, rotation);
  }
  return out;
}

}  // namespace dssi::contact

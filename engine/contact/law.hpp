#pragma once
// The contact law composed from its slots, specialised at compile time on the models a scene
// uses. A slot whose pairs all run one model gets only that model's code (no friction, rolling
// or dashpot code where the scene has none); a tangential or rolling slot whose pairs run
// several switches on each pair's model at run time (Mixed), and a scene that mixes normal
// models runs the generic law, every slot switched. All are made from the registry's lists, so
// a new model needs no line here.
#include <cstdint>
#include <type_traits>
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
  // several models in slot s: its kernel switches per pair (Mixed)
  [[nodiscard]] bool mixed(Slot s) const;
  // the one model of a slot (0, `none`, when no pair runs one)
  [[nodiscard]] std::uint8_t only(Slot s) const;
};

Features features_of(const PairTable& table, const std::vector<bool>& material_present);

// A slot whose pairs run different models: each pair's model is chosen at run time.
template <class List>
struct Mixed;
template <class... Ms>
struct Mixed<ModelList<Ms...>> {
  using List = ModelList<Ms...>;
  static constexpr bool history = (Ms::history || ...);
  static constexpr bool needs_mass = (Ms::needs_mass || ...);
  static constexpr bool needs_inertia = (Ms::needs_inertia || ...);
};
template <class M>
inline constexpr bool is_mixed = false;
template <class List>
inline constexpr bool is_mixed<Mixed<List>> = true;

// A law: a model, or Mixed, per slot, the dashpots compiled in or out. Every pair runs the
// slot's model, those for which it is inactive with parameters that make it transmit nothing.
template <class N, class T, class R, bool kDamping>
struct Law {
  using Normal = N;
  using Tangential = T;
  using Rolling = R;
  static constexpr bool damping = kDamping;
  static constexpr bool tangential_history = T::history;
  static constexpr bool rolling_history = R::history;
  static constexpr bool needs_mass = N::needs_mass || T::needs_mass;
  static constexpr bool needs_inertia = R::needs_inertia;
  // Whether any pair can have a tangential force or a rolling moment, and whether any can turn a
  // disk. Where none can, the kernel leaves out f_t's terms, m_roll, or every torque: they would
  // add only zeros, which change no sum (an accumulator starts at +0 and is never -0).
  static constexpr bool tangential_force = !std::is_same_v<T, NoTangential>;
  static constexpr bool rolling_moment = !std::is_same_v<R, NoRolling>;
  static constexpr bool torques = tangential_force || rolling_moment;
};

template <class L>
inline constexpr bool has_mixed_slot =
    is_mixed<typename L::Normal> || is_mixed<typename L::Tangential> || is_mixed<typename L::Rolling>;

// Every model of every slot, chosen per pair at run time.
using GenericLaw = Law<Mixed<NormalModels>, Mixed<TangentialModels>, Mixed<RollingModels>, true>;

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
  using N = typename L::Normal;
  using T = typename L::Tangential;
  using R = typename L::Rolling;
  constexpr bool d = L::damping;
  PairForce out;
  if constexpr (is_mixed<N>)
    out.f_n = visit<NormalModels>(p.runs[kNormal], [&]<class M>() {
      return M::template force<d>(p.get<M>(), s);
    });
  else
    out.f_n = N::template force<d>(p.get<N>(), s);
  if constexpr (is_mixed<T>)
    out.f_t = visit<TangentialModels>(p.runs[kTangential], [&]<class M>() {
      return M::template force<d>(p.get<M>(), s, out.f_n, xi);
    });
  else
    out.f_t = T::template force<d>(p.get<T>(), s, out.f_n, xi);
  if constexpr (is_mixed<R>)
    out.m_roll = visit<RollingModels>(p.runs[kRolling], [&]<class M>() {
      return M::moment(p.get<M>(), s, out.f_n, rotation);
    });
  else
    out.m_roll = R::moment(p.get<R>(), s, out.f_n, rotation);
  return out;
}

}  // namespace dssi::contact

#include "engine/contact/law.hpp"

#include <bit>

namespace dssi::contact {

bool Features::mixed(Slot s) const { return std::popcount(models[s]) > 1; }

std::uint8_t Features::only(Slot s) const {
  return models[s] == 0 ? 0 : static_cast<std::uint8_t>(std::countr_zero(models[s]));
}

namespace {

template <class List>
bool slot_damped(const ContactParams& p, Slot slot) {
  return visit<List>(p.model[slot], [&]<class M>() {
    if constexpr (requires { M::damped(p.get<M>()); }) return M::damped(p.get<M>());
    else return false;
  });
}

template <class List>
bool slot_history(std::uint8_t model) {
  return visit<List>(model, []<class M>() { return M::history; });
}

}  // namespace

Features features_of(const PairTable& table, const std::vector<bool>& material_present) {
  Features f;
  for (std::size_t a = 0; a < table.n; ++a) {
    if (!material_present[a]) continue;
    for (std::size_t b = 0; b < table.n; ++b) {
      if (!material_present[b]) continue;
      const ContactParams& p = table(a, b);
      f.models[kNormal] |= 1u << p.runs[kNormal];
      // `none` is what a specialised kernel on the slot's other model also computes for a pair
      // that model would not move (mu_t = 0: a zero force), so it does not split the kernel
      for (Slot s : {kTangential, kRolling})
        if (p.runs[s] != 0) f.models[s] |= 1u << p.runs[s];
      if (slot_damped<NormalModels>(p, kNormal) || slot_damped<TangentialModels>(p, kTangential)) f.damping = true;
      f.tangential_history |= slot_history<TangentialModels>(p.runs[kTangential]);
      f.rolling_history |= slot_history<RollingModels>(p.runs[kRolling]);
      if (p.bonded()) f.bonds = true;
    }
  }
  return f;
}

}  // namespace dssi::contact

#include "engine/contact/law.hpp"

namespace dssi::contact {

Features features_of(const PairTable& table, const std::vector<bool>& material_present) {
  Features f;
  bool constant = false, epsd = false;
  for (std::size_t a = 0; a < table.n; ++a) {
    if (!material_present[a]) continue;
    for (std::size_t b = 0; b < table.n; ++b) {
      if (!material_present[b]) continue;
      const ContactParams& p = table(a, b);
      if ((p.k_t > 0 || p.c_t > 0) && p.mu_t > 0) f.tangential = true;
      if (p.c_n > 0 || p.c_t > 0) f.damping = true;
      if (p.mu_r > 0 && p.rolling == RollingModel::constant) constant = true;
      if (p.mu_r > 0 && p.rolling == RollingModel::epsd) epsd = true;
      if (p.bonded) f.bonds = true;
    }
  }
  f.rolling = constant && epsd ? RollingSet::mixed
              : constant       ? RollingSet::constant
              : epsd           ? RollingSet::epsd
                               : RollingSet::none;
  return f;
}

}  // namespace dssi::contact

#include "runner/analysis/uplift.hpp"

#include <algorithm>

namespace dssi::analysis {

UpliftEvents detect_uplift(const std::vector<double>& t, const std::vector<double>& contacts,
                           double t_ref) {
  UpliftEvents e;
  double ref = 0;
  for (std::size_t i = 0; i < t.size(); ++i)
    if (t[i] <= t_ref) ref = contacts[i];
  bool airborne = false;
  double since = 0;
  for (std::size_t i = 0; i < t.size(); ++i) {
    if (t[i] < t_ref) continue;
    if (ref > 0) e.min_contact_fraction = std::min(e.min_contact_fraction, contacts[i] / ref);
    if (!airborne && contacts[i] == 0) {
      airborne = true;
      since = t[i];
      e.lift_off.push_back(t[i]);
    } else if (airborne && contacts[i] > 0) {
      airborne = false;
      e.re_contact.push_back(t[i]);
      e.time_airborne += t[i] - since;
    }
  }
  if (airborne && !t.empty()) e.time_airborne += t.back() - since;
  return e;
}

}  // namespace dssi::analysis

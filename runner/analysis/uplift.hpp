#pragma once
// Uplift of a foundation: from the number of closed foundation-soil contacts over time, the
// times at which the foundation loses all contact (lift-off) and regains some (re-contact).
#include <vector>

namespace dssi::analysis {

struct UpliftEvents {
  std::vector<double> lift_off, re_contact;  // times
  double time_airborne = 0;                  // total time with no contact
  double min_contact_fraction = 1;           // min of contacts / contacts at the reference time
};

// `contacts` sampled at `t`; the reference count is the one at t_ref (before the excitation).
UpliftEvents detect_uplift(const std::vector<double>& t, const std::vector<double>& contacts,
                           double t_ref);

}  // namespace dssi::analysis

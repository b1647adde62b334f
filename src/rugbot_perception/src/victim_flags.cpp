// SPDX-License-Identifier: BSD-3-Clause
#include "rugbot_perception/victim_flags.h"

#include <stdexcept>

namespace rugbot_perception {

void VictimFlagParams::validate() const {
  if (!(recent > 0.0) || !(wait_timeout > 0.0)) throw std::invalid_argument("victims: recent and wait_timeout must be > 0");
}

VictimFlags victimFlags(const std::vector<VictimSummary>& victims, double now, const VictimFlagParams& p) {
  VictimFlags f;
  for (const VictimSummary& v : victims) {
    // Past the wait a pending victim raises nothing, or Victim Found would hold the robot for good:
    // it stays pending in the tracker for the operator to answer later.
    if (!v.pending || now - v.first_seen > p.wait_timeout) continue;
    const bool recent = now - v.last_seen <= p.recent;
    f.ir |= recent && v.thermal_evidence > 0.0;
    f.motion |= recent && v.motion_evidence > 0.0;
    f.waiting |= now - v.first_seen <= p.wait_timeout;
  }
  return f;
}

}  // namespace rugbot_perception

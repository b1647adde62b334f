// SPDX-License-Identifier: BSD-3-Clause
#include "rugbot_perception/stall_monitor.h"

#include <cmath>
#include <stdexcept>

namespace rugbot_perception {

void StallParams::validate() const {
  if (!(min_stall_time >= 0.0 && std::isfinite(min_stall_time)))
    throw std::invalid_argument("motors min_stall_time must be >= 0 [s]");
}

StallMonitor::StallMonitor(const StallParams& params) : p_(params) { p_.validate(); }

void StallMonitor::Motor::update(double t, bool stalled) {
  if (!stalled) since = std::numeric_limits<double>::quiet_NaN();
  else if (std::isnan(since)) since = t;
}

void StallMonitor::add(double t, bool left, bool right, bool flipper) {
  if (t < now_) reset();  // time went backwards (bag loop, sim reset)
  now_ = t;
  left_.update(t, left);
  right_.update(t, right);
  flipper_.update(t, flipper);
}

void StallMonitor::reset() {
  now_ = std::numeric_limits<double>::quiet_NaN();
  left_ = right_ = flipper_ = Motor{};
}

}  // namespace rugbot_perception

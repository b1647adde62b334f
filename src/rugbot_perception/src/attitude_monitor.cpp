// SPDX-License-Identifier: BSD-3-Clause
#include "rugbot_perception/attitude_monitor.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace rugbot_perception {

void AttitudeParams::validate() const {
  if (!(roll_warn >= 0.0 && roll_warn < roll_max && pitch_warn >= 0.0 && pitch_warn < pitch_max))
    throw std::invalid_argument("attitude limits need 0 <= warn < max for roll and pitch");
}

AttitudeMonitor::AttitudeMonitor(const AttitudeParams& params) : p_(params) { p_.validate(); }

namespace {
double ramp(double v, double lo, double hi) { return std::clamp((v - lo) / (hi - lo), 0.0, 1.0); }
}  // namespace

AttitudeSeverity AttitudeMonitor::evaluate(double roll, double pitch) const {
  AttitudeSeverity s;
  if (!std::isfinite(roll) || !std::isfinite(pitch)) {
    s.set = true;  // no attitude: assume the worst
    s.severity = s.front = s.back = s.left = s.right = 1.0;
    return s;
  }
  const double r = ramp(std::abs(roll), p_.roll_warn, p_.roll_max);
  const double p = ramp(std::abs(pitch), p_.pitch_warn, p_.pitch_max);
  // Leaning towards the lower side: roll > 0 lifts the left side, so the danger is to the right.
  (roll > 0.0 ? s.right : s.left) = r;
  (pitch > 0.0 ? s.front : s.back) = p;
  s.severity = std::max(r, p);
  s.set = s.severity > 0.0;
  return s;
}

}  // namespace rugbot_perception

// SPDX-License-Identifier: BSD-3-Clause
#include "rugbot_perception/stuck_detector.h"

#include <cmath>
#include <stdexcept>

namespace rugbot_perception {

void StuckParams::validate() const {
  if (!(sample_period > 0.0)) throw std::invalid_argument("stuck sample_period must be > 0");
  if (window < 2) throw std::invalid_argument("stuck window must hold at least 2 samples");
  if (!(min_translation >= 0.0 && min_rotation >= 0.0))
    throw std::invalid_argument("stuck thresholds must be >= 0");
}

StuckDetector::StuckDetector(const StuckParams& params) : p_(params) { p_.validate(); }

void StuckDetector::addOdometry(double t, double x, double y, double yaw) {
  if (!samples_.empty()) {
    if (t < samples_.back().t) samples_.clear();  // time went backwards (bag loop, sim reset)
    else if (t - samples_.back().t < p_.sample_period - 1e-9) return;
  }
  samples_.push_back({t, x, y, yaw});
  while (samples_.size() > p_.window) samples_.pop_front();
}

bool StuckDetector::stuck() const {
  if (samples_.size() < p_.window) return false;
  const Sample& a = samples_.front();
  const Sample& b = samples_.back();
  const double radial = std::hypot(b.x - a.x, b.y - a.y);
  const double angular = std::abs(std::remainder(b.yaw - a.yaw, 2.0 * M_PI));
  return radial < p_.min_translation && angular < p_.min_rotation;
}

}  // namespace rugbot_perception

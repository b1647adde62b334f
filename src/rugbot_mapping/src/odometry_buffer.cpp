// SPDX-License-Identifier: BSD-3-Clause
#include "rugbot_mapping/odometry_buffer.h"

#include <algorithm>
#include <cmath>

namespace rugbot_mapping {

void OdometryBuffer::add(double time, const Pose2D& pose) {
  if (!samples_.empty() && time < samples_.back().time) return;
  samples_.push_back({time, pose});
  // One sample older than max_age stays: a scan in a long gap of the log still lies between two.
  while (samples_.size() > 2 && samples_[1].time < time - max_age_) samples_.pop_front();
}

bool OdometryBuffer::at(double time, Pose2D* pose, double tolerance) const {
  if (samples_.empty()) return false;
  auto after = std::lower_bound(samples_.begin(), samples_.end(), time, [](const Sample& s, double t) { return s.time < t; });
  if (after == samples_.end()) {
    if (time - samples_.back().time > tolerance) return false;
    *pose = samples_.back().pose;
    return true;
  }
  if (after->time == time || after == samples_.begin()) {
    if (after->time - time > tolerance) return false;
    *pose = after->pose;
    return true;
  }
  const Sample& a = *std::prev(after);
  const Sample& b = *after;
  // Along the motion between the two, in a's frame: the heading turns evenly, the position too.
  const double f = (time - a.time) / (b.time - a.time);
  const Pose2D d = a.pose.between(b.pose);
  *pose = a.pose * Pose2D{f * d.x, f * d.y, f * d.theta};
  return true;
}

}  // namespace rugbot_mapping

// SPDX-License-Identifier: BSD-3-Clause
#include "rugbot_driver/track_odometry.h"

#include <cmath>

namespace rugbot_driver {

void TrackOdometry::update(double left, double right, double yaw, double pitch, double dt) {
  if (!started_) {
    started_ = true;
    yaw0_ = yaw;
  }
  const double heading = std::remainder(yaw - yaw0_, 2.0 * M_PI);
  linear_ = 0.5 * (left + right);
  angular_ = dt > 0.0 ? std::remainder(heading - yaw_, 2.0 * M_PI) / dt : 0.0;
  // Midpoint heading: the track moved while the heading changed from yaw_ to heading.
  const double mid = yaw_ + 0.5 * std::remainder(heading - yaw_, 2.0 * M_PI);
  const double planar = linear_ * std::cos(pitch) * dt;
  x_ += planar * std::cos(mid);
  y_ += planar * std::sin(mid);
  yaw_ = heading;
}

}  // namespace rugbot_driver

// SPDX-License-Identifier: BSD-3-Clause
#include "rugbot_driver/track_odometry.h"

#include <cmath>
#include <stdexcept>

namespace rugbot_driver {

void TrackOdometryParams::validate() const {
  if (!(standstill_speed >= 0.0)) throw std::invalid_argument("odometry: standstill_speed must be >= 0");
  if (!(settle >= 0.0)) throw std::invalid_argument("odometry: settle must be >= 0");
  if (!(bias_window > 0.0)) throw std::invalid_argument("odometry: bias_window must be > 0");
}

TrackOdometry::TrackOdometry(const TrackOdometryParams& params) : params_(params) { params_.validate(); }

void TrackOdometry::update(double left, double right, double yaw, double pitch, double dt) {
  if (!started_) {
    started_ = true;
    gyro_yaw_ = yaw;  // odom's yaw 0 is the gyro's heading at the start
  }
  const double turned = std::remainder(yaw - gyro_yaw_, 2.0 * M_PI);
  gyro_yaw_ = yaw;
  linear_ = 0.5 * (left + right);

  const bool still = std::abs(left) < params_.standstill_speed && std::abs(right) < params_.standstill_speed;
  stood_ = still ? stood_ + dt : 0.0;
  double step = turned - bias_ * dt;
  if (stood_ > params_.settle) {
    // Standing: whatever the gyro turns is its bias.
    held_ += dt;
    drift_ += turned;
    if (held_ >= params_.bias_window) bias_ = drift_ / held_;
    step = 0.0;
  } else {
    held_ = drift_ = 0.0;
  }
  angular_ = dt > 0.0 ? step / dt : 0.0;
  // Midpoint heading: the track moved while the heading changed by step.
  const double mid = yaw_ + 0.5 * step;
  const double planar = linear_ * std::cos(pitch) * dt;
  x_ += planar * std::cos(mid);
  y_ += planar * std::sin(mid);
  yaw_ = std::remainder(yaw_ + step, 2.0 * M_PI);
}

}  // namespace rugbot_driver

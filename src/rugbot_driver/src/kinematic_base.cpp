// SPDX-License-Identifier: BSD-3-Clause
#include "rugbot_driver/kinematic_base.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace rugbot_driver {

void KinematicBaseParams::validate() const {
  drive.validate();
  if (!(std::isfinite(max_track_accel) && max_track_accel > 0.0))
    throw std::invalid_argument("max_track_accel must be a positive number");
  if (!(std::isfinite(flipper_speed) && flipper_speed > 0.0))
    throw std::invalid_argument("flipper_speed must be a positive number");
}

KinematicBase::KinematicBase(const KinematicBaseParams& params)
    : params_((params.validate(), params)), drive_(params.drive) {}

bool KinematicBase::command(const TrackSpeeds& target) {
  target_ = target;
  return drive_.clamp(&target_, speeds_.flipper);
}

namespace {
double approach(double value, double target, double max_step) {
  return value + std::min(std::max(target - value, -max_step), max_step);
}
}  // namespace

void KinematicBase::step(double dt) {
  if (!(dt > 0.0)) return;
  const TrackSpeeds before = speeds_;
  speeds_.left = approach(speeds_.left, target_.left, params_.max_track_accel * dt);
  speeds_.right = approach(speeds_.right, target_.right, params_.max_track_accel * dt);
  speeds_.flipper = approach(speeds_.flipper, target_.flipper, params_.flipper_speed * dt);

  // Integrate with the mean of the speeds at both ends of the step (exact for a linear ramp)
  // along the arc, so a constant command gives an exact circle.
  TrackSpeeds mean;
  mean.left = 0.5 * (before.left + speeds_.left);
  mean.right = 0.5 * (before.right + speeds_.right);
  const BodyTwist t = drive_.toTwist(mean);
  const double dyaw = t.angular * dt;
  if (std::abs(dyaw) < 1e-9) {
    pose_.x += t.linear * dt * std::cos(pose_.yaw);
    pose_.y += t.linear * dt * std::sin(pose_.yaw);
  } else {
    const double r = t.linear / t.angular;
    pose_.x += r * (std::sin(pose_.yaw + dyaw) - std::sin(pose_.yaw));
    pose_.y -= r * (std::cos(pose_.yaw + dyaw) - std::cos(pose_.yaw));
  }
  pose_.yaw = std::remainder(pose_.yaw + dyaw, 2.0 * M_PI);
}

}  // namespace rugbot_driver

// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include "rugbot_driver/track_drive.h"

namespace rugbot_driver {

/** @brief Planar pose [m, m, rad] in the odometry frame. */
struct Pose2D {
  double x = 0.0;
  double y = 0.0;
  double yaw = 0.0;
};

/** @brief Dynamics limits of the kinematic base. */
struct KinematicBaseParams {
  TrackDriveParams drive;
  double max_track_accel = 3.0;   ///< [m/s^2] per track
  double flipper_speed = 1.0;     ///< [rad/s]

  void validate() const;
};

/**
 * Ideal tracked base without physics: track speeds follow the (clamped) command under an
 * acceleration limit and integrate exactly into a pose. It stands in for a robot in tests and
 * fast runs where terrain does not matter, the way ros_controllers' diffbot does.
 */
class KinematicBase {
 public:
  explicit KinematicBase(const KinematicBaseParams& params);

  /** @brief Sets the target; returns true if it had to be clamped. */
  bool command(const TrackSpeeds& target);
  /** @brief Advances by dt [s] (dt <= 0 does nothing). */
  void step(double dt);

  const Pose2D& pose() const { return pose_; }
  const TrackSpeeds& speeds() const { return speeds_; }
  BodyTwist twist() const { return drive_.toTwist(speeds_); }
  const TrackDrive& drive() const { return drive_; }

 private:
  KinematicBaseParams params_;
  TrackDrive drive_;
  TrackSpeeds target_;
  TrackSpeeds speeds_;
  Pose2D pose_;
};

}  // namespace rugbot_driver

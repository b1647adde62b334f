// SPDX-License-Identifier: BSD-3-Clause
#pragma once

namespace rugbot_driver {

/**
 * Dead reckoning as the paper's Rugbot does it: distance from the track encoders, heading from
 * the gyro (the tracks' own yaw estimate slips badly when skid-steering). The pose is planar in
 * the odom frame, which starts at the robot's start pose; travel on a slope is projected with the
 * gyro's pitch. Shared by the simulator and the CubeSystem driver.
 */
class TrackOdometry {
 public:
  /** @param left, right belt speeds [m/s]; yaw, pitch from the gyro [rad]; dt [s]. */
  void update(double left, double right, double yaw, double pitch, double dt);

  double x() const { return x_; }
  double y() const { return y_; }
  double yaw() const { return yaw_; }
  double linear() const { return linear_; }    ///< [m/s] along the track
  double angular() const { return angular_; }  ///< [rad/s] from the gyro heading

 private:
  bool started_ = false;
  double yaw0_ = 0.0;  // gyro heading at the start: odom's yaw 0
  double x_ = 0.0, y_ = 0.0, yaw_ = 0.0, linear_ = 0.0, angular_ = 0.0;
};

}  // namespace rugbot_driver

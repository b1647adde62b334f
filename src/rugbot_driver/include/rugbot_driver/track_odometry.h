// SPDX-License-Identifier: BSD-3-Clause
#pragma once

namespace rugbot_driver {

/**
 * @brief When odometry takes the robot to stand: the gyro's heading change is then its bias.
 * Defaults: encoder speeds below 5 mm/s, after the body has settled for 0.3 s.
 */
struct TrackOdometryParams {
  double standstill_speed = 0.005;  ///< both belts slower than this [m/s]: standing
  double settle = 0.3;              ///< standing this long [s] before the heading is held
  double bias_window = 1.0;         ///< held this long [s] before the drift rate is trusted as the bias

  /** @brief Throws std::invalid_argument naming the first bad value. */
  void validate() const;
};

/**
 * Dead reckoning as the paper's Rugbot does it: distance from the track encoders, heading from
 * the gyro (the tracks' own yaw estimate slips badly when skid-steering). The pose is planar in
 * the odom frame, which starts at the robot's start pose; travel on a slope is projected with the
 * gyro's pitch. Shared by the simulator and the CubeSystem driver.
 *
 * A zero-velocity update holds the heading while both belts stand: a gyro's heading drifts with
 * its bias (0.5 deg/s seen in a mission), and a standing robot's remembered walls would smear
 * round it. The drift rate measured while standing is the bias, taken off the heading while the
 * robot moves until the next stop measures it again.
 */
class TrackOdometry {
 public:
  explicit TrackOdometry(const TrackOdometryParams& params = TrackOdometryParams());

  /** @param left, right belt speeds [m/s]; yaw, pitch from the gyro [rad]; dt [s]. */
  void update(double left, double right, double yaw, double pitch, double dt);

  double x() const { return x_; }
  double y() const { return y_; }
  double yaw() const { return yaw_; }
  double linear() const { return linear_; }    ///< [m/s] along the track
  double angular() const { return angular_; }  ///< [rad/s] from the gyro heading, less its bias
  double gyroBias() const { return bias_; }    ///< [rad/s], as last measured standing
  bool standing() const { return held_ > 0.0; }

 private:
  TrackOdometryParams params_;
  bool started_ = false;
  double gyro_yaw_ = 0.0;  // the gyro's last heading
  double x_ = 0.0, y_ = 0.0, yaw_ = 0.0, linear_ = 0.0, angular_ = 0.0;
  double bias_ = 0.0;
  double stood_ = 0.0;  // [s] both belts have stood
  double held_ = 0.0;   // [s] of that the heading has been held, and
  double drift_ = 0.0;  // [rad] the gyro drifted meanwhile
};

}  // namespace rugbot_driver

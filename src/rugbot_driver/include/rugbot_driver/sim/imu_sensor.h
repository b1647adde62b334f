// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <cstdint>
#include <random>

#include <Eigen/Geometry>

namespace rugbot_driver {
namespace sim {

/** @brief An XSens-like gyro: roll and pitch from gravity stay true, yaw drifts with the bias. */
struct ImuParams {
  double rate = 100.0;              ///< [Hz]
  double gyro_noise = 0.002;        ///< rate noise sigma [rad/s]
  double gyro_bias_walk = 2e-4;     ///< bias random walk [rad/s per sqrt(s)]
  double accel_noise = 0.02;        ///< [m/s^2]
  double orientation_noise = 0.001; ///< roll and pitch sigma [rad]
  void validate() const;
};

struct ImuSample {
  Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();  ///< of the sensor in a yaw-drifting world
  Eigen::Vector3d angular_velocity = Eigen::Vector3d::Zero();       ///< sensor frame [rad/s]
  Eigen::Vector3d linear_acceleration = Eigen::Vector3d::Zero();    ///< sensor frame, with gravity [m/s^2]
};

class ImuSensor {
 public:
  ImuSensor(const ImuParams& params, uint32_t seed);
  /**
   * @param orientation the sensor's true orientation in the world
   * @param angular_velocity_world, acceleration_world of the sensor (acceleration without gravity)
   * @param dt since the last sample [s], for the bias walk
   */
  ImuSample sample(const Eigen::Quaterniond& orientation, const Eigen::Vector3d& angular_velocity_world,
                   const Eigen::Vector3d& acceleration_world, double dt);
  double yawDrift() const { return yaw_drift_; }

 private:
  ImuParams params_;
  std::mt19937 rng_;
  std::normal_distribution<double> unit_{0.0, 1.0};
  Eigen::Vector3d bias_ = Eigen::Vector3d::Zero();
  double yaw_drift_ = 0.0;
};

}  // namespace sim
}  // namespace rugbot_driver

// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "rugbot_driver/sim/co2_sensor.h"
#include "rugbot_driver/sim/depth_camera.h"
#include "rugbot_driver/sim/events.h"
#include "rugbot_driver/sim/image_camera.h"
#include "rugbot_driver/sim/imu_sensor.h"
#include "rugbot_driver/sim/laser_sensor.h"
#include "rugbot_driver/sim/physics.h"
#include "rugbot_driver/sim/sensor_mounts.h"
#include "rugbot_driver/sim/world.h"
#include "rugbot_driver/track_drive.h"

namespace rugbot_driver {
namespace sim {

/** @brief The stereo camera's defaults (STOC, decimated to 160 x 120). */
DepthCameraParams stereoDefaults();
/** @brief The thermal camera's defaults (FLIR, 160 x 120, 0.1 deg C noise). */
ImageCameraParams thermalDefaults();

struct SimulatorParams {
  double physics_rate = 200.0;  ///< [Hz]; every sensor period is a whole number of steps
  uint32_t seed = 1;            ///< every noise source derives from it
  RobotParams robot;
  SensorMounts mounts;          ///< from the URDF (mountsFromUrdf)
  LaserParams front_laser;
  LaserParams down_laser;
  ImuParams imu;
  double odom_rate = 50.0;   ///< [Hz] odometry, tf and ground truth
  double motor_rate = 20.0;  ///< [Hz] motor_status
  DepthCameraParams swissranger;
  DepthCameraParams stereo = stereoDefaults();
  ImageCameraParams webcam;
  ImageCameraParams thermal = thermalDefaults();
  Co2Params co2;
  bool cameras = true;       ///< false: lasers, gyro, odometry, motors and CO2 only
  double cmd_timeout = 0.5;  ///< [s] of sim time without a command: the tracks stop

  /** @brief Throws std::invalid_argument naming the first bad value. */
  void validate() const;
};

/** @brief Track odometry as the driver reports it (odom frame, planar). */
struct OdometrySample {
  double x = 0.0, y = 0.0, yaw = 0.0;
  double linear = 0.0, angular = 0.0;
};

/** @brief Motor controller report. */
struct MotorSample {
  TrackState left, right;
  double flipper = 0.0, flipper_current = 0.0;
  double battery_voltage = 0.0;
};

/** @brief What one step produced; a flag says which sensors delivered a new reading. */
struct SimOutput {
  double time = 0.0;  ///< [s] sim time after the step; every reading of this step is stamped so
  bool front_scan = false, down_scan = false, imu = false, odom = false, motor = false, swissranger = false,
       stereo = false, webcam = false, thermal = false, co2 = false;
  std::vector<float> front_ranges, down_ranges;
  ImuSample imu_sample;
  OdometrySample odometry;
  MotorSample motors;
  DepthFrame swissranger_frame, stereo_frame;
  ImageFrame webcam_frame, thermal_frame;
  double co2_ppm = 0.0;
  std::vector<SimEvent> events;             ///< since the previous step
  RobotState robot;                         ///< ground truth, every step
  std::vector<Eigen::Vector3d> victims;     ///< true victim positions now (moving ones move)
};

/**
 * The Rugbot simulator: Bullet physics of the robots in a static SDF world, and every sensor of
 * the paper's robot ray-cast at its own rate, all on one fixed-step clock. Deterministic: the
 * same world, parameters, seed and command sequence give the same outputs, bit for bit.
 * Several robots share the world: they collide, and each one's sensors see the others (as boxes
 * of the base's size). The calls without a robot index mean robot 0.
 */
class Simulator {
 public:
  /** @brief One robot, at the world's start pose. */
  Simulator(World world, const SimulatorParams& params);
  /** @brief One robot per start pose (base_link in the world); throws if `starts` is empty. */
  Simulator(World world, const SimulatorParams& params, const std::vector<Eigen::Isometry3d>& starts);
  ~Simulator();

  /**
   * @brief Sets the track command. NaN, infinite and out-of-limit values are clamped to safe
   * ones (see TrackDrive::clamp). @return true if the command was changed by clamping.
   */
  bool command(size_t robot, const TrackSpeeds& speeds);
  bool command(const TrackSpeeds& speeds) { return command(0, speeds); }
  /** @brief Advances one physics step and takes the readings that fall due; returns robot 0's. */
  const SimOutput& step();
  /** @brief Steps until `seconds` of sim time have passed. */
  void run(double seconds);

  double time() const { return static_cast<double>(tick_) / params_.physics_rate; }
  size_t robots() const;
  const SimOutput& output(size_t robot = 0) const { return outs_.at(robot); }
  const World& world() const { return world_; }
  const SimulatorParams& params() const { return params_; }
  /** @brief The robot's kinematics and limits (twist <-> track speeds). */
  const TrackDrive& drive() const;
  /** @brief Effective rates (physics_rate over a whole number of steps) of each stream [Hz]. */
  double effectiveRate(double rate) const;

 private:
  /** Takes robot `robot`'s readings that fall due at this step. */
  void sense(size_t robot, double t, double dt);

  struct Impl;
  World world_;
  SimulatorParams params_;
  std::unique_ptr<Impl> impl_;
  uint64_t tick_ = 0;
  std::vector<SimOutput> outs_;
};

}  // namespace sim
}  // namespace rugbot_driver

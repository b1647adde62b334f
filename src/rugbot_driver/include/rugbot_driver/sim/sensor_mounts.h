// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <string>

#include <Eigen/Geometry>

namespace rugbot_driver {
namespace sim {

/** @brief Where each sensor sits on the robot: base_link -> sensor frame. */
struct SensorMounts {
  Eigen::Isometry3d laser_front = Eigen::Isometry3d::Identity();
  Eigen::Isometry3d laser_down = Eigen::Isometry3d::Identity();
  Eigen::Isometry3d imu = Eigen::Isometry3d::Identity();
  Eigen::Isometry3d camera = Eigen::Isometry3d::Identity();
  Eigen::Isometry3d thermal = Eigen::Isometry3d::Identity();
  Eigen::Isometry3d swissranger = Eigen::Isometry3d::Identity();
  Eigen::Isometry3d stereo = Eigen::Isometry3d::Identity();
  Eigen::Isometry3d co2 = Eigen::Isometry3d::Identity();
};

/**
 * Reads the mounts from the robot's URDF (the one source of every mount pose, shared with the
 * perception through tf): the chain of joints from `base_frame` to each sensor frame. Frame
 * names are the design's (laser_front, laser_down, imu_link, camera_link, ...).
 * @throws std::runtime_error when the URDF does not parse or lacks a sensor frame.
 */
SensorMounts mountsFromUrdf(const std::string& urdf_xml, const std::string& base_frame = "base_link");
/** @brief The same, from a URDF file; throws std::runtime_error naming an unreadable file. */
SensorMounts mountsFromUrdfFile(const std::string& path, const std::string& base_frame = "base_link");

}  // namespace sim
}  // namespace rugbot_driver

// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// The ROS side of the mapping core: messages to its planar types and back, shared by the nodelet,
// the offline runner and the benchmark.

#include <algorithm>
#include <cmath>

#include <geometry_msgs/Quaternion.h>
#include <geometry_msgs/Transform.h>
#include <nav_msgs/Odometry.h>
#include <sensor_msgs/LaserScan.h>

#include "rugbot_mapping/pose2d.h"
#include "rugbot_mapping/scan_slam.h"

namespace rugbot_mapping {

inline double yawOf(const geometry_msgs::Quaternion& q) {
  return std::atan2(2.0 * (q.w * q.z + q.x * q.y), 1.0 - 2.0 * (q.y * q.y + q.z * q.z));
}

inline Pose2D planar(const nav_msgs::Odometry& o) {
  return {o.pose.pose.position.x, o.pose.pose.position.y, yawOf(o.pose.pose.orientation)};
}

inline Pose2D planar(const geometry_msgs::Transform& t) { return {t.translation.x, t.translation.y, yawOf(t.rotation)}; }

/** @brief The larger of roll and pitch [rad]: how far off level the robot is. */
inline double tiltOf(const geometry_msgs::Quaternion& q) {
  const double roll = std::atan2(2.0 * (q.w * q.x + q.y * q.z), 1.0 - 2.0 * (q.x * q.x + q.y * q.y));
  const double pitch = std::asin(std::clamp(2.0 * (q.w * q.y - q.z * q.x), -1.0, 1.0));
  return std::max(std::abs(roll), std::abs(pitch));
}

inline PlanarScan planarScan(const sensor_msgs::LaserScan& s) {
  PlanarScan p;
  p.ranges = s.ranges;
  p.angle_min = s.angle_min;
  p.angle_increment = s.angle_increment;
  p.range_min = s.range_min;
  p.range_max = s.range_max;
  return p;
}

inline geometry_msgs::Quaternion yawQuaternion(double yaw) {
  geometry_msgs::Quaternion q;
  q.z = std::sin(0.5 * yaw);
  q.w = std::cos(0.5 * yaw);
  return q;
}

}  // namespace rugbot_mapping

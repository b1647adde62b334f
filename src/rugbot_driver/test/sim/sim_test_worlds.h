// SPDX-License-Identifier: BSD-3-Clause
// Worlds built in code for the simulator's tests: each one feature at a known place.
#pragma once

#include <string>

#include "rugbot_driver/sim/sensor_mounts.h"
#include "rugbot_driver/sim/simulator.h"
#include "rugbot_driver/sim/world.h"

namespace rugbot_driver {
namespace sim {
namespace testing {

inline Body box(const std::string& name, const Eigen::Vector3d& centre, const Eigen::Vector3d& size,
                const Eigen::Matrix3d& rotation = Eigen::Matrix3d::Identity()) {
  Body b;
  b.name = name;
  b.shape.type = Shape::Type::Box;
  b.shape.size = size;
  b.pose.linear() = rotation;
  b.pose.translation() = centre;
  return b;
}

inline World flatWorld() {
  World w;
  w.name = "flat";
  Body ground;
  ground.name = "ground";
  ground.shape.type = Shape::Type::Plane;
  w.bodies.push_back(ground);
  return w;
}

/** A platform of height h whose front edge is at x = edge, reaching far ahead. */
inline World stepWorld(double h, double edge = 0.6) {
  World w = flatWorld();
  w.bodies.push_back(box("step", Eigen::Vector3d(edge + 2.0, 0, h / 2), Eigen::Vector3d(4.0, 3.0, h)));
  return w;
}

/** The robot starts on a platform of height h whose edge is at x = edge. */
inline World ledgeWorld(double h, double edge = 0.6) {
  World w = flatWorld();
  w.bodies.push_back(box("ledge", Eigen::Vector3d(edge - 2.0, 0, h / 2), Eigen::Vector3d(4.0, 3.0, h)));
  w.robot_start.translation() = Eigen::Vector3d(0, 0, h);
  return w;
}

/** A 6 m slab inclined by `angle` (rising along +x); the robot starts on it, 1 m up the slope. */
inline World rampWorld(double angle) {
  World w = flatWorld();
  const Eigen::Matrix3d r = Eigen::AngleAxisd(-angle, Eigen::Vector3d::UnitY()).toRotationMatrix();
  w.bodies.push_back(box("ramp", r * Eigen::Vector3d(0, 0, -0.05), Eigen::Vector3d(6.0, 3.0, 0.1), r));
  w.robot_start.linear() = r;
  w.robot_start.translation() = r * Eigen::Vector3d(1.0, 0, 0.005);
  return w;
}

/** A slope tilted by `angle` about x; the robot starts on it, facing along it (side slope). */
inline World sideSlopeWorld(double angle) {
  World w = flatWorld();
  const Eigen::Matrix3d r = Eigen::AngleAxisd(angle, Eigen::Vector3d::UnitX()).toRotationMatrix();
  Body slope = box("slope", Eigen::Vector3d(0, 0, 0) + r * Eigen::Vector3d(0, 0, -0.05), Eigen::Vector3d(6, 6, 0.1), r);
  slope.surface.friction = 3.0;  // grippy: the robot tips before it slides
  w.bodies.push_back(slope);
  w.robot_start.linear() = r;
  w.robot_start.translation() = r * Eigen::Vector3d(0, 0, 0.005);
  return w;
}

inline SimulatorParams quietParams(bool cameras = false) {
  SimulatorParams p;
  p.mounts = mountsFromUrdfFile(RUGBOT_URDF);
  p.cameras = cameras;
  return p;
}

}  // namespace testing
}  // namespace sim
}  // namespace rugbot_driver

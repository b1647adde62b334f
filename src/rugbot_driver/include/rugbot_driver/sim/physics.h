// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <memory>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "rugbot_driver/sim/robot_params.h"
#include "rugbot_driver/sim/world.h"

namespace rugbot_driver {
namespace sim {

/** @brief One track's drive as its motor controller sees it. */
struct TrackState {
  double target = 0.0;      ///< commanded belt speed [m/s]
  double belt_speed = 0.0;  ///< what the encoder measures [m/s]
  double force = 0.0;       ///< tractive force on the robot along the track [N]
  double current = 0.0;     ///< [A]
  bool stalled = false;     ///< force at the motor's limit while the belt barely turns
};

struct RobotState {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();  ///< base_link in the world
  Eigen::Vector3d linear_velocity = Eigen::Vector3d::Zero();   ///< of base_link, world frame
  Eigen::Vector3d angular_velocity = Eigen::Vector3d::Zero();  ///< world frame
  double flipper = 0.0;          ///< [rad]
  double flipper_current = 0.0;  ///< [A]
  TrackState left, right;
  bool in_contact = false;  ///< anything of the robot touches the world
  std::vector<std::string> collisions;  ///< bodies touched by the chassis or side-on (not stood on)
};

/**
 * Bullet rigid-body dynamics of tracked Rugbots in a static world. A robot is one rigid body
 * (chassis, two tracks with round end wheels, two front flippers whose pose follows the flipper
 * angle). The tracks drive through Bullet's contact friction: every contact on a track or
 * flipper gets a friction direction along the belt and a target relative speed (the belt speed),
 * so traction, slip, climbing and skid-steer turning come out of the contact solver. A motor's
 * force limit caps the friction of its contacts, which is how a track pushing a wall stalls.
 * Several robots share one world and collide with each other; robot i is named "robot <i+1>" in
 * the others' collision lists. The calls without a robot index mean robot 0.
 */
class Physics {
 public:
  Physics(const World& world, const RobotParams& params, const Eigen::Isometry3d& start);
  /** @brief One robot per start pose (base_link in the world); throws if `starts` is empty. */
  Physics(const World& world, const RobotParams& params, const std::vector<Eigen::Isometry3d>& starts);
  ~Physics();
  Physics(const Physics&) = delete;
  Physics& operator=(const Physics&) = delete;

  size_t robots() const;
  /** @brief Belt speeds [m/s] and flipper angle [rad], already clamped to the limits. */
  void command(size_t robot, double left, double right, double flipper);
  void command(double left, double right, double flipper) { command(0, left, right, flipper); }
  /** @brief Advances the world by dt [s] (the simulator calls it at a fixed rate). */
  void step(double dt);
  /** @brief Places a robot at rest at `pose` (base_link in the world). */
  void reset(size_t robot, const Eigen::Isometry3d& pose);
  void reset(const Eigen::Isometry3d& pose) { reset(0, pose); }

  const RobotState& state(size_t robot) const;
  const RobotState& state() const { return state(0); }
  const RobotParams& params() const { return params_; }

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  RobotParams params_;
};

}  // namespace sim
}  // namespace rugbot_driver

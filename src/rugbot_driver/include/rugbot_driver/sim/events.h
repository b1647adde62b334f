// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <string>
#include <vector>

#include "rugbot_driver/sim/physics.h"

namespace rugbot_driver {
namespace sim {

/** @brief Something tests and the mission scorecard count. */
struct SimEvent {
  enum class Type { Collision, Fall, TipOver };
  Type type = Type::Collision;
  double time = 0.0;   ///< sim time [s]
  std::string what;    ///< the body hit, or a description
  double height = 0.0; ///< of a fall [m]
};

const char* eventName(SimEvent::Type type);

/**
 * Turns the robot's state into events: a collision when it starts touching a body other than by
 * standing on it, a fall (with its height) when it lands after losing all contact, a tip-over
 * when it stays tilted past max_tilt for tip_time.
 */
class EventDetector {
 public:
  double min_fall = 0.03;    ///< smaller drops are not falls [m]
  double max_tilt = 1.05;    ///< [rad] 60 deg
  double tip_time = 0.5;     ///< [s]

  void update(double time, const RobotState& state, std::vector<SimEvent>* events);

 private:
  std::vector<std::string> touching_;
  bool airborne_ = false;
  double fall_start_z_ = 0.0;
  double last_vz_ = 0.0, last_time_ = -1.0;
  double tilted_since_ = -1.0;
  bool tipped_ = false;
};

}  // namespace sim
}  // namespace rugbot_driver

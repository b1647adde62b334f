// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <vector>

#include "rugbot_autonomy/pose2d.h"

namespace rugbot_autonomy {

/** @brief The motion planner thread's latest result, in the odometry frame. */
struct Plan {
  bool valid = false;
  Pose2D goal;                ///< the frontier's goal cell (yaw unused)
  std::vector<Pose2D> path;   ///< from the robot to the goal, about one point per cell
  double stamp = 0.0;         ///< [s] when it was planned
};

/** @brief How the Motion Planner behaviour tells the planner that a goal did not work out. */
class PlanFeedback {
 public:
  virtual ~PlanFeedback() = default;
  /** @brief The robot could not get to this goal: never choose it again. */
  virtual void goalFailed(const Pose2D& goal) = 0;
};

}  // namespace rugbot_autonomy

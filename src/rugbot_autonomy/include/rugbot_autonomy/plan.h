// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <optional>
#include <vector>

#include "rugbot_autonomy/pose2d.h"

namespace rugbot_autonomy {

/** @brief The motion planner thread's latest result, in the odometry frame. */
struct Plan {
  bool valid = false;
  Pose2D goal;                ///< the frontier's goal cell (yaw unused)
  std::vector<Pose2D> path;   ///< from the robot to the goal, about one point per cell
  std::optional<double> face; ///< [rad] at the goal, turn to this heading (a view into a pocket)
  double stamp = 0.0;         ///< [s] when it was planned
};

/** @brief How the Motion Planner behaviour tells the planner that a goal did not work out. */
class PlanFeedback {
 public:
  virtual ~PlanFeedback() = default;
  /** @brief The robot could not get to this goal: never choose it again. */
  virtual void goalFailed(const Pose2D& goal) = 0;
  /** @brief At this view goal the robot turned to face its pocket (or could not turn there): it
   *  has looked into it, and the pocket is no goal any more until the search starts over. */
  virtual void goalViewed(const Pose2D& /*goal*/) {}
};

}  // namespace rugbot_autonomy

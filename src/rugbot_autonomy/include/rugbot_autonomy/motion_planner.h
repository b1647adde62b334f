// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <optional>

#include "rugbot_autonomy/behaviour.h"
#include "rugbot_autonomy/track_drive.h"

namespace rugbot_autonomy {

/**
 * Motion Planner (paper Sec. III-E.5): runs when the PlannerTimer flag is set, on the motion
 * planner thread's latest plan to a frontier. It turns the robot onto the planned path, as the
 * paper does, and then follows it for up to `follow_distance` [m] at `speed` [m/s] slowed by the
 * front obstacle severity, steered away from the sides by `avoid_rate` [m/s] times their
 * severities (Eq. 2-3's turning term). It yields at once when a critical flag is set (Ditch,
 * RollPitch, Stuck, MotorsStalling, a victim flag), an obstacle severity in front or at a side
 * reaches `yield_severity` (while it follows the path only, with `yield_while_turning` 0: a
 * turn in place moves towards nothing), or a turn in place would swing a corner into something.
 * A goal the robot does not get `min_progress` [m] closer to in `max_failures` runs in a row is
 * reported failed, so the planner leaves it for a while. A run that yields within `min_run_time`
 * [s] was not given a chance (a flag, a near wall) and is not counted. Where no turn in place
 * fits (the scan's sweep), a wall is closer ahead than `dead_end_range` [m] and the path leads
 * behind the robot, it backs along the path at `reverse_speed` [m/s] for up to
 * `reverse_distance` [m] (0: off, it yields) until one does. A plan that says which way to face
 * at its goal (a view into a pocket the robot cannot enter) ends with the turn to that heading,
 * where a turn in place fits. Interruptible.
 */
class MotionPlanner : public Behaviour {
 public:
  MotionPlanner() = default;
  enum class Phase { kIdle, kTurning, kFollowing, kFacing };
  Phase phase() const { return phase_; }

 protected:
  double defaultPriority() const override { return 1.0; }
  double defaultFlagPriority(rugbot_perception::Flag f) const override {
    return f == rugbot_perception::Flag::kPlannerTimer ? 1.0 : 0.0;
  }
  void onInitialize(const ParameterSource& params) override;
  Status onStart(const BehaviourInput& in, TrackCommand* cmd) override;
  Status onRunning(const BehaviourInput& in, TrackCommand* cmd) override;
  void onHalted() override { finishRun(nullptr); }

 private:
  Status finish(const BehaviourInput& in, TrackCommand* cmd);
  /** @brief Books a run's progress towards its goal; reports the goal after repeated failures. */
  void finishRun(const BehaviourInput* in);
  /** @brief Backs along a path that leads behind, no turn fitting here; false: it cannot. */
  bool reverseToTurn(const BehaviourInput& in, double bearing, TrackCommand* cmd);

  double speed_ = 0.35, follow_distance_ = 1.5, lookahead_ = 0.4, max_turn_rate_ = 0.8;
  double turn_tolerance_ = 0.25, goal_tolerance_ = 0.3, max_plan_age_ = 3.0, timeout_ = 12.0;
  double yield_severity_ = 0.6, min_progress_ = 0.15, avoid_rate_ = 0.3, min_run_time_ = 2.0;
  double reverse_distance_ = 0.0, reverse_speed_ = 0.25, dead_end_range_ = 1.5;
  bool yield_while_turning_ = true;  ///< false: the turn onto the path ignores the severities
  int max_failures_ = 2;
  TrackGeometry geometry_;

  Phase phase_ = Phase::kIdle;
  PathFollower follower_;
  Pose2D goal_, start_pose_;
  std::optional<double> face_;          ///< [rad] the heading to turn to at the goal
  std::optional<Pose2D> reverse_from_;  ///< where this run began backing to find room to turn
  double reverse_limit_ = 0.0;           ///< [m] and how far it may back: no farther than it came
  double started_ = 0.0, start_goal_distance_ = 0.0, last_time_ = 0.0;
  double last_goal_distance_ = 0.0;
  Pose2D failing_goal_;
  int failures_ = 0;
};

}  // namespace rugbot_autonomy

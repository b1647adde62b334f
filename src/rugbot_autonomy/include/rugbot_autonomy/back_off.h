// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <deque>

#include "rugbot_autonomy/escape_planner.h"
#include "rugbot_autonomy/largest_opening.h"

namespace rugbot_autonomy {

/**
 * Back Off (paper Sec. III-E.3): handles Stuck, Ditch, RollPitch and MotorsStalling. It reverses
 * `distance` [m] along the trail, into space it has just driven through, matching the heading it
 * had at each point so that the body sweeps the same ground (straight back where the guard refuses
 * the trail's odometry poses), then runs Largest Opening with the direction of the trouble left out.
 * It never reverses beyond the trail's start: behind it lies ground no laser has seen; with no trail,
 * or one that lies ahead (the robot came here backing), it only turns. Bounded: reversing ends after `distance` or `max_time` [s], the turn after its own timeout; a turn that would swing a
 * corner into something reverses another `distance`, up to `max_distance` in all; and the
 * start after 1 + retries starts that ran within `retry_window` [s] stands still and asks the operator for
 * help. A start that ends in its first cycle (no way back, no turn: Stuck brings it back the next
 * cycle, and the default behaviour's cycles between may free the robot) is tried again every time,
 * and asks the operator once such starts have come for `retry_window` with none that ran.
 * Where the guard lets no way back through and the scan's circle or the guard no turn, it turns by
 * the guard alone (OpeningTurn::byGuard), the long way round if the short one is not free; where
 * the guard stops that too, it plans a few slow arcs out to where a turn on the spot is clear
 * (EscapePlanner, `escape/` parameters), drives them, and turns by the guard from there; where
 * odometry took the body off a plan and the guard stops its next arc, it plans again (8 plans or
 * turns a run at most). Where no plan is found, or the guard stops the last try too, the run ends
 * at once, boxed in, and
 * Back Off declines to start again near there (within `retry_window`): forward is the way out.
 * Boxed in there again once the window is over, it asks the operator for help.
 * Interruptible at every cycle.
 * Parameters: distance, max_distance, speed [m/s], max_time, lookahead [m of trail beyond distance],
 * max_turn_rate [rad/s], retries, retry_window, exclude_half [rad], track_width, opening/<LargestOpeningParams>,
 * escape/<EscapeParams>.
 */
class BackOff : public Behaviour {
 public:
  BackOff() = default;
  enum class Phase { kIdle, kReversing, kTurning, kEscaping };
  Phase phase() const { return phase_; }

 protected:
  double defaultPriority() const override { return 0.8; }
  double defaultFlagPriority(rugbot_perception::Flag f) const override;
  void onInitialize(const ParameterSource& params) override;
  Status onStart(const BehaviourInput& in, TrackCommand* cmd) override;
  Status onRunning(const BehaviourInput& in, TrackCommand* cmd) override;
  void onHalted() override { phase_ = Phase::kIdle; }

 private:
  /** @brief Bearing [rad] of the worst handled trouble (front for undirected flags). */
  static double troubleBearing(const rugbot_perception::Situation& s);
  Status startTurn(const BehaviourInput& in, TrackCommand* cmd);
  Status startReversing(const BehaviourInput& in, TrackCommand* cmd);
  /**
   * @brief Out of a corner (escapes_ permitting): turns by the guard where a turn on the spot is
   * clear, else plans arcs to where one is and drives them; boxed in where neither.
   */
  Status escape(const BehaviourInput& in, TrackCommand* cmd);
  /**
   * @brief A start that ended in its first cycle (`s`): not counted as a start, which would ask the
   * operator every few cycles while Stuck brings it back; asks once such starts have come for
   * retry_window with no start between that ran.
   */
  Status nothingToDo(const BehaviourInput& in, Status s, TrackCommand* cmd);
  /** @brief Ends the run boxed in (or, boxed in here before, asks the operator). */
  Status boxedIn(const BehaviourInput& in, TrackCommand* cmd);

  double max_distance_ = 2.4;  ///< [m] reversed in all, when turns keep being blocked
  double reversed_ = 0.0;      ///< [m] asked for so far in this run
  double target_ = 0.0;        ///< [m] this reversing's length: distance, or the shorter trail
  double distance_ = 0.4, speed_ = 0.25, max_time_ = 6.0, lookahead_ = 0.25, max_turn_rate_ = 1.0;
  int retries_ = 3;
  double retry_window_ = 30.0, exclude_half_ = 0.6;
  LargestOpeningParams opening_params_;
  EscapePlanner planner_;

  Phase phase_ = Phase::kIdle;
  Pose2D start_pose_;
  double phase_start_ = 0.0, trouble_bearing_ = 0.0;
  PathFollower follower_;
  OpeningTurn turn_;
  std::deque<double> starts_;  ///< times of the starts that ran, within retry_window
  double futile_since_ = -1.0;  ///< [s] the first of the starts with nothing to do since one ran; < 0: none
  double last_futile_ = 0.0;    ///< [s] the latest of them
  bool refused_ = false;       ///< the guard let no way back through in this reversing
  bool boxed_ = false;         ///< the last run ended boxed in, at boxed_pose_ and boxed_time_
  bool boxed_again_ = false;   ///< this run started where the last one ended boxed in
  bool by_guard_ = false;      ///< this run has tried its turn by the guard alone
  int escapes_ = 0;            ///< ways out of a corner planned this run
  std::vector<EscapePlanner::Arc> escape_;
  std::size_t escape_arc_ = 0;     ///< the arc being driven
  double escape_arc_start_ = 0.0;  ///< [s] when it began
  Pose2D boxed_pose_;
  double boxed_time_ = 0.0;
};

}  // namespace rugbot_autonomy

// SPDX-License-Identifier: BSD-3-Clause
#include "rugbot_autonomy/motion_planner.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace rugbot_autonomy {

using rugbot_perception::Direction;
using rugbot_perception::Flag;

namespace {
constexpr double kMinReverse = 0.1;  ///< [m] less trail than this is no way back

bool critical(const rugbot_perception::Situation& s) {
  for (Flag f : {Flag::kDitch, Flag::kRollPitch, Flag::kStuck, Flag::kMotorsStalling, Flag::kIrDetectedVictim,
                 Flag::kMotionDetectorDetectedVictim, Flag::kDetectedVictimWaitingForUser})
    if (s[f].set) return true;
  return false;
}
}  // namespace

void MotionPlanner::onInitialize(const ParameterSource& params) {
  speed_ = params.get("speed", speed_);
  follow_distance_ = params.get("follow_distance", follow_distance_);
  lookahead_ = params.get("lookahead", lookahead_);
  max_turn_rate_ = params.get("max_turn_rate", max_turn_rate_);
  turn_tolerance_ = params.get("turn_tolerance", turn_tolerance_);
  goal_tolerance_ = params.get("goal_tolerance", goal_tolerance_);
  max_plan_age_ = params.get("max_plan_age", max_plan_age_);
  timeout_ = params.get("timeout", timeout_);
  yield_severity_ = params.get("yield_severity", yield_severity_);
  min_progress_ = params.get("min_progress", min_progress_);
  max_failures_ = static_cast<int>(params.get("max_failures", max_failures_));
  geometry_.track_width = params.get("track_width", geometry_.track_width);
  geometry_.sweep_radius = params.get("sweep_radius", geometry_.sweep_radius);
  avoid_rate_ = params.get("avoid_rate", avoid_rate_);
  min_run_time_ = params.get("min_run_time", min_run_time_);
  reverse_distance_ = params.get("reverse_distance", reverse_distance_);
  reverse_speed_ = params.get("reverse_speed", reverse_speed_);
  dead_end_range_ = params.get("dead_end_range", dead_end_range_);
  yield_while_turning_ = params.get("yield_while_turning", yield_while_turning_ ? 1.0 : 0.0) != 0.0;
  if (!(speed_ > 0.0 && follow_distance_ >= 0.0 && lookahead_ > 0.0 && max_turn_rate_ > 0.0 &&
        turn_tolerance_ > 0.0 && goal_tolerance_ > 0.0 && max_plan_age_ > 0.0 && timeout_ > 0.0 &&
        yield_severity_ > 0.0 && yield_severity_ <= 1.0 && min_progress_ >= 0.0 && max_failures_ >= 1 &&
        avoid_rate_ >= 0.0 && min_run_time_ >= 0.0 && geometry_.sweep_radius > 0.0 &&
        geometry_.track_width > 0.0 && reverse_distance_ >= 0.0 && reverse_speed_ > 0.0 && dead_end_range_ > 0.0))
    throw std::invalid_argument(name() + ": speeds, distances, times must be > 0, yield_severity in (0, 1], "
                                         "max_failures >= 1, min_run_time >= 0, reverse_distance >= 0");
}

Status MotionPlanner::onStart(const BehaviourInput& in, TrackCommand* cmd) {
  *cmd = TrackCommand{};
  phase_ = Phase::kIdle;
  // A view goal may be the robot's own cell (a path of one): only the turn to face is left.
  if (!in.pose || !in.plan || !in.plan->valid || in.plan->path.size() < (in.plan->face ? 1u : 2u) ||
      in.time - in.plan->stamp > max_plan_age_ || critical(*in.situation))
    return Status::kDeclined;  // nothing to go by: Obstacle Avoidance drives on
  follower_.setPath(in.plan->path);
  goal_ = in.plan->goal;
  face_ = in.plan->face;
  start_pose_ = *in.pose;
  started_ = last_time_ = in.time;
  start_goal_distance_ = last_goal_distance_ = std::hypot(goal_.x - in.pose->x, goal_.y - in.pose->y);
  phase_ = in.plan->path.size() < 2 ? Phase::kFacing : Phase::kTurning;
  reverse_from_.reset();
  return onRunning(in, cmd);
}

Status MotionPlanner::finish(const BehaviourInput& in, TrackCommand* cmd) {
  *cmd = TrackCommand{};
  finishRun(&in);
  return Status::kDeclined;
}

void MotionPlanner::finishRun(const BehaviourInput* in) {
  if (phase_ == Phase::kIdle) return;
  phase_ = Phase::kIdle;
  const bool progressed = start_goal_distance_ - last_goal_distance_ >= min_progress_ ||
                          last_goal_distance_ <= goal_tolerance_;
  const bool same_goal = failures_ > 0 && std::hypot(goal_.x - failing_goal_.x, goal_.y - failing_goal_.y) < 0.3;
  if (last_time_ - started_ < min_run_time_ && !progressed) return;  // cut short: not a try
  if (progressed) {
    failures_ = 0;
    return;
  }
  failures_ = same_goal ? failures_ + 1 : 1;
  failing_goal_ = goal_;
  if (failures_ >= max_failures_ && in && in->planner) {
    in->planner->goalFailed(goal_);
    failures_ = 0;
  }
}

Status MotionPlanner::onRunning(const BehaviourInput& in, TrackCommand* cmd) {
  if (phase_ == Phase::kIdle || !in.pose) return finish(in, cmd);
  last_time_ = in.time;
  const auto& obstacle = (*in.situation)[Flag::kObstacle];
  const double front = obstacle.set ? obstacle[Direction::kFront] : 0.0;
  const double left = obstacle.set ? obstacle[Direction::kLeft] : 0.0;
  const double right = obstacle.set ? obstacle[Direction::kRight] : 0.0;
  last_goal_distance_ = std::hypot(goal_.x - in.pose->x, goal_.y - in.pose->y);
  if (critical(*in.situation) || in.time - started_ > timeout_) return finish(in, cmd);
  if (phase_ != Phase::kFacing && follower_.reached(*in.pose, goal_tolerance_)) {
    if (!face_) return finish(in, cmd);
    phase_ = Phase::kFacing;
  }
  // Driving close to something on any side, the reactive Obstacle Avoidance knows better. With
  // yield_while_turning off, a turn in place does not yield: it moves towards nothing, and its
  // sweep (below) and the guard check it. Cut short by the wall it turns away from, it had left
  // Obstacle Avoidance facing half-way, which drove the robot on that way (in the yellow arena,
  // into the north dead end, the goal behind it). On (the default), it yields like following.
  if ((phase_ == Phase::kFollowing || yield_while_turning_) && std::max({front, left, right}) >= yield_severity_)
    return finish(in, cmd);
  const bool can_turn = !in.front_scan || turnInPlaceClear(*in.front_scan, in.laser_mount, geometry_.sweep_radius);

  if (phase_ == Phase::kFacing) {
    // At a view goal: the cameras (45 deg) look into the pocket only when the robot faces it.
    if (!can_turn || turnTowards(geometry_, *in.pose, *face_, max_turn_rate_, 0.3, turn_tolerance_, cmd)) {
      // Looked into, or no room to turn here (a second visit would find none either). Told
      // nothing, the planner sent the robot back whenever it was far again: in a team mission
      // both robots drove between a pocket and a frontier 4 m off for their last 2 minutes.
      if (in.planner) in.planner->goalViewed(goal_);
      return finish(in, cmd);
    }
    return Status::kRunning;
  }
  double lx = 0.0, ly = 0.0;
  follower_.carrot(*in.pose, lookahead_, &lx, &ly);
  if (phase_ == Phase::kTurning) {
    const double bearing = std::atan2(ly, lx);
    if (turnTowards(geometry_, *in.pose, in.pose->yaw + bearing, max_turn_rate_, 0.3, turn_tolerance_, cmd)) {
      phase_ = Phase::kFollowing;
      if (follow_distance_ <= 0.0) return finish(in, cmd);  // the paper's behaviour: turn only
    } else if (can_turn) {
      return Status::kRunning;
    } else {
      return reverseToTurn(in, bearing, cmd) ? Status::kRunning : finish(in, cmd);
    }
  }
  const double travelled = std::hypot(in.pose->x - start_pose_.x, in.pose->y - start_pose_.y);
  if (travelled >= follow_distance_) return finish(in, cmd);
  *cmd = follower_.command(geometry_, *in.pose, lookahead_, speed_ * (1.0 - front), max_turn_rate_);
  if (std::abs(cmd->left + cmd->right) < 1e-9 && !can_turn) return finish(in, cmd);  // an in-place turn
  // Eq. (2)-(3)'s turning term on top of the path: away from the nearer side.
  cmd->left -= avoid_rate_ * right;
  cmd->right -= avoid_rate_ * left;
  return Status::kRunning;
}

bool MotionPlanner::reverseToTurn(const BehaviourInput& in, double bearing, TrackCommand* cmd) {
  // Where the path leads back the way the robot came (out of a dead end narrower than a turn),
  // backing along it is the way out: Obstacle Avoidance would drive on, deeper in.
  if (reverse_distance_ <= 0.0 || std::abs(bearing) < M_PI / 2) return false;
  if (!reverse_from_) {
    // Only where a wall ahead leaves no room to turn either: in the open, Obstacle Avoidance
    // drives on into room (backing in the yellow arena's start corner had gone deeper into it).
    if (in.front_scan && clearAhead(*in.front_scan, in.laser_mount, in.body_half_width) >= dead_end_range_) return false;
    // No farther back than the trail reaches, as Back Off: the lasers look forward, and what lies
    // behind the way the robot came nothing has seen. At the start (no trail yet) it had backed
    // blind from a team robot's start corner into the wall behind it.
    reverse_limit_ = in.trail ? std::min(reverse_distance_, in.trail->length()) : reverse_distance_;
    if (reverse_limit_ < kMinReverse) return false;
    reverse_from_ = *in.pose;
  }
  if (std::hypot(in.pose->x - reverse_from_->x, in.pose->y - reverse_from_->y) >= reverse_limit_) return false;
  *cmd = follower_.command(geometry_, *in.pose, lookahead_, -reverse_speed_, max_turn_rate_);
  return !in.safe || in.safe(*cmd);
}

}  // namespace rugbot_autonomy

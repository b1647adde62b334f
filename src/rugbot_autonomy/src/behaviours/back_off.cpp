// SPDX-License-Identifier: BSD-3-Clause
#include "rugbot_autonomy/back_off.h"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <stdexcept>
#include <string>
#include <vector>

namespace rugbot_autonomy {

using rugbot_perception::Direction;
using rugbot_perception::Flag;

namespace {
constexpr Flag kHandled[] = {Flag::kStuck, Flag::kDitch, Flag::kRollPitch, Flag::kMotorsStalling};
// Centres of the Situation's directions in the laser's frame (front, left, right, back).
constexpr double kDirectionBearing[] = {0.0, 1.3, -1.3, M_PI};
// [m] Less trail than this is no way back: turn on the spot instead.
constexpr double kMinReverse = 0.05;
// [m, rad] A run that ended boxed in is not tried again this near its end pose and heading.
constexpr double kBoxedRadius = 0.3, kBoxedYaw = 0.35;
// Ways out of a corner planned, or turns to the opening from where one is clear, in one run at
// most: a plan scrapes past the walls, and where odometry took the body off it, it plans again.
constexpr int kMaxEscapes = 8;
// [rad] The turn to the opening is checked from poses this far apart (the guard looks further).
constexpr double kTurnStep = 0.2;
// [m] How far ahead of base_link the trail's end may lie and still count as beside the robot.
constexpr double kBesideTrail = 0.05;

// Whether the trail's point `target` [m] along `path` (newest first) lies behind the robot, not in
// front. Come here backing, the trail is ahead and the backing goes on into ground no laser has
// seen: in the yellow arena's start corner it put the tail into the west wall, 0.15 m beyond
// every pose the body had had. Beside the robot (a turn on the spot at the trail's end) it leads
// behind: retracing turns back first.
bool leadsBehind(const Pose2D& pose, const std::vector<Pose2D>& path, double target) {
  double length = 0.0;
  const Pose2D* end = path.empty() ? nullptr : &path.front();
  for (std::size_t k = 1; k < path.size() && length < target; ++k) {
    length += std::hypot(path[k].x - path[k - 1].x, path[k].y - path[k - 1].y);
    end = &path[k];
  }
  if (!end) return false;
  double ahead = 0.0, side = 0.0;
  toLocal(pose, end->x, end->y, &ahead, &side);
  return ahead <= kBesideTrail;
}
}  // namespace

double BackOff::defaultFlagPriority(Flag f) const {
  for (Flag h : kHandled)
    if (f == h) return 1.0;
  return 0.0;
}

void BackOff::onInitialize(const ParameterSource& params) {
  distance_ = params.get("distance", distance_);
  max_distance_ = params.get("max_distance", max_distance_);
  speed_ = params.get("speed", speed_);
  max_time_ = params.get("max_time", max_time_);
  lookahead_ = params.get("lookahead", lookahead_);
  max_turn_rate_ = params.get("max_turn_rate", max_turn_rate_);
  retries_ = static_cast<int>(params.get("retries", retries_));
  retry_window_ = params.get("retry_window", retry_window_);
  exclude_half_ = params.get("exclude_half", exclude_half_);
  if (!(distance_ > 0.0 && max_distance_ >= distance_ && speed_ > 0.0 && max_time_ > 0.0 && lookahead_ > 0.0 && max_turn_rate_ > 0.0 &&
        retries_ >= 0 && retry_window_ > 0.0 && exclude_half_ >= 0.0 && exclude_half_ < M_PI))
    throw std::invalid_argument(name() + ": max_distance >= distance, and distance, speed, max_time, lookahead, max_turn_rate, retry_window "
                                         "must be > 0, retries >= 0, exclude_half in [0, pi)");
  opening_params_.read(params, "opening/", name());
  EscapeParams e;
  e.speed = params.get("escape/speed", e.speed);
  e.turn_rate = params.get("escape/turn_rate", e.turn_rate);
  e.duration = params.get("escape/duration", e.duration);
  e.reach = params.get("escape/reach", e.reach);
  e.max_poses = static_cast<int>(params.get("escape/max_poses", e.max_poses));
  try {
    planner_ = EscapePlanner(e, opening_params_.geometry);
  } catch (const std::invalid_argument& err) {
    throw std::invalid_argument(name() + ": " + err.what());
  }
}

double BackOff::troubleBearing(const rugbot_perception::Situation& s) {
  double worst = 0.0, bearing = 0.0;
  for (Flag f : kHandled) {
    if (!s[f].set) continue;
    for (std::size_t d = 0; d < rugbot_perception::kNumDirections; ++d)
      if (s[f].directional[d] > worst) worst = s[f].directional[d], bearing = kDirectionBearing[d];
  }
  return bearing;
}

Status BackOff::onStart(const BehaviourInput& in, TrackCommand* cmd) {
  *cmd = TrackCommand{};
  // Boxed in here a moment ago: the same run would only be held again (the Stuck flag it raised
  // brings it back every cycle), so forward, the default behaviour's way, is the way out. Not
  // counted as a start: it asks the operator only for runs that moved.
  const bool where_boxed = boxed_ && in.pose &&
                           std::hypot(in.pose->x - boxed_pose_.x, in.pose->y - boxed_pose_.y) < kBoxedRadius &&
                           std::abs(normalizeAngle(in.pose->yaw - boxed_pose_.yaw)) < kBoxedYaw;
  if (where_boxed && in.time - boxed_time_ <= retry_window_) {
    phase_ = Phase::kIdle;
    return Status::kDeclined;
  }
  // Still where it was boxed in when the window is over: forward did not get it out either.
  boxed_again_ = where_boxed;
  boxed_ = false;
  trouble_bearing_ = troubleBearing(*in.situation);
  reversed_ = 0.0;
  by_guard_ = false;
  escapes_ = 0;
  const Status s = startReversing(in, cmd);
  if (s != Status::kRunning) return helpRequest().empty() ? nothingToDo(in, s, cmd) : s;
  futile_since_ = -1.0;
  while (!starts_.empty() && in.time - starts_.front() > retry_window_) starts_.pop_front();
  starts_.push_back(in.time);
  if (static_cast<int>(starts_.size()) > retries_ + 1) {
    requestHelp("Back Off started " + std::to_string(starts_.size()) + " times within " +
                std::to_string(static_cast<int>(retry_window_)) + " s: the robot needs the operator");
    starts_.clear();  // a restart by the operator begins afresh
    *cmd = TrackCommand{};
    phase_ = Phase::kIdle;
    return Status::kFinished;
  }
  return s;
}

Status BackOff::nothingToDo(const BehaviourInput& in, Status s, TrackCommand* cmd) {
  // Tries further apart than the rate the start count asks at are separate troubles.
  const double gap = retry_window_ / (retries_ + 1);
  if (futile_since_ < 0.0 || in.time - last_futile_ > gap) futile_since_ = in.time;
  last_futile_ = in.time;
  if (in.time - futile_since_ < retry_window_) return s;
  requestHelp("Back Off found neither a way back nor a turn for " + std::to_string(static_cast<int>(retry_window_)) +
              " s: the robot needs the operator");
  futile_since_ = -1.0;  // a restart by the operator begins afresh
  *cmd = TrackCommand{};
  phase_ = Phase::kIdle;
  return Status::kFinished;
}

Status BackOff::startReversing(const BehaviourInput& in, TrackCommand* cmd) {
  reversed_ += distance_;  // first: a blocked turn without odometry must not come back here for ever
  refused_ = false;
  if (!in.pose) return startTurn(in, cmd);  // no odometry: nothing to measure the distance by
  start_pose_ = *in.pose;
  phase_start_ = in.time;
  phase_ = Phase::kReversing;
  // Reverse along the trail, newest point first, a little beyond `distance` for the carrot.
  std::vector<Pose2D> path;
  double length = 0.0;
  if (in.trail) {
    const auto& pts = in.trail->points();
    for (auto it = pts.rbegin(); it != pts.rend() && length < distance_ + lookahead_; ++it) {
      if (!path.empty()) length += std::hypot(it->x - path.back().x, it->y - path.back().y);
      path.push_back(*it);
    }
  }
  if (!in.trail) {  // a caller that keeps no trail: straight back, the caller's guard its only check
    for (double s = 0.0; s <= distance_ + lookahead_; s += 0.05)
      path.push_back(Pose2D{in.pose->x - s * std::cos(in.pose->yaw), in.pose->y - s * std::sin(in.pose->yaw), in.pose->yaw});
    target_ = distance_;
  } else {
    // The trail is the only ground behind known to be free (the lasers look forward): reversing
    // ends at its start. Beyond it, a wall the laser never saw had stopped the robot.
    target_ = std::min(distance_, length);
    if (target_ < kMinReverse || !leadsBehind(*in.pose, path, target_)) return startTurn(in, cmd);
  }
  follower_.setPath(std::move(path));
  return onRunning(in, cmd);
}

Status BackOff::startTurn(const BehaviourInput& in, TrackCommand* cmd) {
  phase_ = Phase::kTurning;
  turn_.begin(in, opening_params_, trouble_bearing_, exclude_half_);
  return onRunning(in, cmd);
}

Status BackOff::escape(const BehaviourInput& in, TrackCommand* cmd) {
  if (escapes_ >= kMaxEscapes || !in.pose || !in.safe_from || !in.clearance || !turn_.hasTarget())
    return boxedIn(in, cmd);
  ++escapes_;
  // Out is where the guard lets the whole turn to the opening through, one way round or the other:
  // checked from every kTurnStep of it, each check its horizon ahead at the full rate.
  const TrackGeometry& g = opening_params_.geometry;
  const double rate = opening_params_.turn_rate, target = turn_.targetYaw();
  auto clear_way = [&](const Pose2D& p) {  // +1, -1: that way round is clear; 0: neither
    for (int d : {1, -1}) {
      double left = std::remainder(d * (target - p.yaw), 2.0 * M_PI);
      if (left < 0.0) left += 2.0 * M_PI;
      Pose2D at = p;
      bool clear = true;
      for (double done = 0.0; clear && done < left; done += kTurnStep, at.yaw += d * kTurnStep)
        clear = in.safe_from(g.command(0.0, d * rate), at);
      if (clear) return d;
    }
    return 0;
  };
  if (const int d = clear_way(*in.pose)) {  // out already: turn to the opening that way, by the guard
    phase_ = Phase::kTurning;
    return turn_.byGuard(in, opening_params_, d) ? turn_.step(in, opening_params_, cmd) : boxedIn(in, cmd);
  }
  escape_ = planner_.plan(*in.pose, in.safe_from, in.clearance, [&](const Pose2D& p) { return clear_way(p) != 0; });
  if (escape_.empty()) return boxedIn(in, cmd);
  phase_ = Phase::kEscaping;
  escape_arc_ = 0;
  escape_arc_start_ = in.time;
  return onRunning(in, cmd);
}

Status BackOff::boxedIn(const BehaviourInput& in, TrackCommand* cmd) {
  *cmd = TrackCommand{};
  phase_ = Phase::kIdle;
  if (boxed_again_) {
    requestHelp("boxed in for " + std::to_string(static_cast<int>(retry_window_)) +
                " s, neither a way back nor a turn is free: the robot needs the operator");
    boxed_again_ = false;
    return Status::kFinished;
  }
  boxed_ = true;
  boxed_pose_ = *in.pose;
  boxed_time_ = in.time;
  return Status::kDeclined;
}

Status BackOff::onRunning(const BehaviourInput& in, TrackCommand* cmd) {
  *cmd = TrackCommand{};
  if (phase_ == Phase::kReversing) {
    const bool far_enough =
        !in.pose || std::hypot(in.pose->x - start_pose_.x, in.pose->y - start_pose_.y) >= target_;
    if (far_enough || in.time - phase_start_ > max_time_) return startTurn(in, cmd);
    *cmd = follower_.retrace(opening_params_.geometry, *in.pose, speed_, max_turn_rate_);
    if (in.safe && !in.safe(*cmd)) {
      // The trail's poses are odometry's; where slip shifted them into a wall, straight back may
      // still be free.
      const TrackGeometry& g = opening_params_.geometry;
      const TrackCommand straight = g.command(-speed_, 0.0);
      if (in.safe(straight)) {
        *cmd = straight;
      } else {
        // The guard's own alternatives that still reverse: less turn, then less speed.
        const double v = g.speed(*cmd), w = g.turnRate(*cmd);
        const TrackCommand ways[] = {g.command(v, 0.5 * w), g.command(0.5 * v, 0.5 * w), g.command(-0.5 * speed_, 0.0)};
        if (std::none_of(std::begin(ways), std::end(ways), in.safe)) {
          // The guard lets no way back through (a wall behind that the map keeps): it would hold
          // the robot here for max_time. Turn instead.
          refused_ = true;
          return startTurn(in, cmd);
        }
      }
    }
    return Status::kRunning;
  }
  if (phase_ == Phase::kTurning) {
    const Status s = turn_.step(in, opening_params_, cmd);
    if (s == Status::kDeclined && turn_.blocked()) {
      if (reversed_ + distance_ <= max_distance_ + 1e-9) return startReversing(in, cmd);  // further back along the trail
      if (refused_ && in.pose) {  // no way back, and no turn the scan's circle and the guard agree on
        if (!by_guard_) {
          by_guard_ = true;  // once a run: where the guard stops this turn too, it plans a way out
          if (turn_.byGuard(in, opening_params_)) return turn_.step(in, opening_params_, cmd);
        }
        return escape(in, cmd);
      }
    }
    if (s != Status::kRunning) phase_ = Phase::kIdle;
    return s;
  }
  if (phase_ == Phase::kEscaping) {
    while (escape_arc_ < escape_.size() && in.time - escape_arc_start_ >= escape_[escape_arc_].duration - 1e-6)
      escape_arc_start_ += escape_[escape_arc_++].duration;
    // At the plan's end a turn on the spot is clear: escape() turns to the opening. Where odometry
    // took the body off the plan and the guard stops the next arc, it plans again from here.
    if (escape_arc_ == escape_.size()) return escape(in, cmd);
    *cmd = escape_[escape_arc_].cmd;
    if (in.safe && !in.safe(*cmd)) return escape(in, cmd);
    return Status::kRunning;
  }
  return Status::kDeclined;
}

}  // namespace rugbot_autonomy

// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <string>
#include <vector>

#include "rugbot_autonomy/behaviour.h"
#include "rugbot_autonomy/behaviour_selector.h"
#include "rugbot_autonomy/collision_guard.h"
#include "rugbot_autonomy/supervisor.h"

namespace rugbot_autonomy {

struct ExecutiveParams {
  /// [s] without a Situation, a front scan or odometry this long, a running autonomy stands still
  double stale_timeout = 0.5;
  double planner_period = 3.0;  ///< [s] the PlannerTimer flag is raised this long after the planner last ran
  double stuck_after = 2.0;     ///< [s] held by the collision guard this long raises Stuck
  double body_half_width = 0.32;  ///< [m] for the behaviours: the guard's box, flippers included
  void validate() const;
};

/** @brief What a cycle sees besides the Situation. Pointers stay valid for the call only. */
struct ExecutiveInput {
  const rugbot_perception::LaserScan* front_scan = nullptr;  ///< may be null
  const Pose2D* pose = nullptr;     ///< odometry pose; may be null (then nothing is guarded)
  Pose2D laser_mount;               ///< the front laser in base_link
  const Trail* trail = nullptr;     ///< may be null
  const Plan* plan = nullptr;       ///< the planner's latest; may be null
  PlanFeedback* planner = nullptr;  ///< where failed goals go; may be null
};

/** @brief One cycle's decision: the command and what autonomy/state and autonomy/trace say. */
struct ExecutiveStep {
  Supervisor::Mode mode = Supervisor::Mode::kStopped;  ///< kStopped when the winner asked for help
  bool drive = false;  ///< send `command`: running, or zero speed on stale data
  TrackCommand command;
  const Behaviour* winner = nullptr;  ///< null unless running
  std::vector<double> suitability;    ///< per behaviour, the selector's order
  bool unfinished = false;  ///< the winner's sequence goes on
  bool guarded = false;     ///< the guard changed the winner's command
  bool blocked = false;     ///< the guard let nothing move
  std::vector<std::string> flags_set;  ///< the Situation's, with PlannerTimer and a raised Stuck
  std::string help;                    ///< the standing help request ("" for none)
  std::vector<std::string> warnings;   ///< what this cycle did that the log should say
};

/**
 * The paper's autonomy thread without ROS: who drives (Supervisor), the PlannerTimer flag, the
 * selection (BehaviourSelector) through the collision guard, and what a hold means. A guard that
 * holds the robot raises Stuck after `stuck_after`; held three times as long, the guard forgets
 * its memory of the blind side (it may be the world shifted by slip); held after a forget, the
 * robot creeps forward to relearn unless forward is the trouble (a ditch, a tilt); a behaviour's
 * help request stops the autonomy. Not thread-safe: one caller at a time (the nodelet's queue).
 * The selector and guard are not owned; the guard is fed by the caller (scans, depth, walls).
 */
class Executive {
 public:
  Executive(const ExecutiveParams& params, BehaviourSelector* selector, CollisionGuard* guard);

  /** @brief The operator's start: the help request is cleared, the planner due a period on. */
  void start(double now);
  /** @brief The operator's stop (the caller sends zero speed at once). */
  void stop();
  /** @brief Teleop took over; true when it did just now (it was not in teleop). */
  bool teleop();
  /** @brief A fresh Situation at `now` [s]: the next cycles see it. */
  void situation(const rugbot_perception::Situation& s, double now);
  /** @brief A fresh front scan at `now` [s]: once one came, a stale scan stales the autonomy too. */
  void scanArrived(double now);
  /** @brief Fresh odometry at `now` [s]: once it came, stale odometry stales the autonomy too. */
  void odometryArrived(double now);

  /** @brief One cycle at `now` [s]. */
  ExecutiveStep step(const ExecutiveInput& in, double now);

  Supervisor::Mode mode() const { return supervisor_.mode(); }
  const std::string& help() const { return help_; }
  /** @brief The names of the flags set in the Situation the cycles see. */
  std::vector<std::string> flagsSet() const;
  const rugbot_perception::Situation& currentSituation() const { return situation_; }

 private:
  /** Keeps when the robot was first held; held long by the guard, it forgets the blind side. */
  void trackHold(bool guard_held, bool held, double now, ExecutiveStep* out);

  ExecutiveParams params_;
  BehaviourSelector* selector_;
  CollisionGuard* guard_;
  Supervisor supervisor_;
  rugbot_perception::Situation situation_;
  double last_situation_ = -1e300, last_scan_ = -1e300, last_odometry_ = -1e300;
  bool have_scan_ = false, have_odometry_ = false;
  double planner_due_ = 0.0;     ///< when the PlannerTimer flag is next raised [s]
  double blocked_since_ = -1.0;  ///< when the robot was first held; < 0: it is not
  std::string help_;
};

}  // namespace rugbot_autonomy

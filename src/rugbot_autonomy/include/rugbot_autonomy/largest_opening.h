// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <string>

#include "rugbot_autonomy/behaviour.h"
#include "rugbot_autonomy/track_drive.h"

namespace rugbot_autonomy {

/** @brief Parameters of the Largest Opening search and turn (keys as below, under a prefix). */
struct LargestOpeningParams {
  double open_range = 1.2;     ///< [m] a beam reaching this far (or +Inf) looks through an opening
  double min_width = 0.7;      ///< [m] chord at open_range the robot needs to fit through
  double turn_rate = 0.8;      ///< [rad/s] in-place turn
  double min_turn_rate = 0.3;  ///< [rad/s] below this the belts stall on rough ground
  double tolerance = 0.1;      ///< [rad] facing the opening this closely is done
  double timeout = 8.0;        ///< [s] a turn that takes longer ends anyway
  TrackGeometry geometry;
  /** @brief Reads `<prefix>open_range` ... and `track_width`; throws std::invalid_argument. */
  void read(const ParameterSource& params, const std::string& prefix, const std::string& owner);
};

/** @brief An opening amongst the obstacles of the front scan. */
struct Opening {
  bool found = false;
  double bearing = 0.0;  ///< [rad] of its centre in the laser's frame (counter-clockwise +)
  double width = 0.0;    ///< [m] chord at open_range
};

/**
 * @brief The widest run of beams that see beyond open_range, trimmed of the beams whose bearing
 * is within `exclude_half` [rad] of `exclude_centre` (Back Off leaves out the way it came from).
 * Runs narrower than min_width do not count; on a tie the one nearest straight ahead wins.
 * Error beams (NaN) close a run; +Inf is open (REP 117).
 */
Opening findLargestOpening(const rugbot_perception::LaserScan& scan, const LargestOpeningParams& p,
                           double exclude_centre = 0.0, double exclude_half = 0.0);

/**
 * The Largest Opening motion on its own, for the behaviour and for Back Off, which aggregates it:
 * pick the opening once, then turn in place by odometry until facing it. Without an opening it
 * turns half a circle, away from the way it faces.
 */
class OpeningTurn {
 public:
  void begin(const BehaviourInput& in, const LargestOpeningParams& p, double exclude_centre = 0.0,
             double exclude_half = 0.0);
  Status step(const BehaviourInput& in, const LargestOpeningParams& p, TrackCommand* cmd);
  /**
   * @brief From now on, turns as the collision guard alone lets it (`in.safe`): the scan's circle
   * of `sweep_radius` stands in for the body's sweep, and in a corner, walls beside the tail and
   * before the flippers, it leaves no turn where the body itself has room one way round. The short
   * way to the target if the guard lets it through, else the long way (`only` +1, -1: that way
   * alone); at `turn_rate`, or slower where only the guard's shorter check of a slower turn is
   * clear (down to half `min_turn_rate`), the faster either way first; false where none.
   */
  bool byGuard(const BehaviourInput& in, const LargestOpeningParams& p, int only = 0);
  const Opening& opening() const { return opening_; }
  /** @brief [rad] The heading (odometry) the turn ends at; valid where hasTarget(). */
  double targetYaw() const { return target_yaw_; }
  bool hasTarget() const { return have_target_; }
  /** @brief Whether the last step declined because a corner would swing into something (the scan or the guard says so). */
  bool blocked() const { return blocked_; }

 private:
  Opening opening_;
  double target_yaw_ = 0.0;
  double started_ = 0.0;
  bool have_target_ = false;
  bool blocked_ = false;
  int direction_ = 0;  ///< +1, -1: turning by the guard alone, that way round; 0: the short way, scan and guard
};

/**
 * Largest Opening (paper Sec. III-E.2): turns the robot to the widest gap in the front scan.
 * It handles no flag by default (Back Off aggregates it); interruptible.
 */
class LargestOpening : public Behaviour {
 public:
  LargestOpening() = default;

 protected:
  double defaultPriority() const override { return 0.3; }
  void onInitialize(const ParameterSource& params) override { params_.read(params, "", name()); }
  Status onStart(const BehaviourInput& in, TrackCommand* cmd) override;
  Status onRunning(const BehaviourInput& in, TrackCommand* cmd) override;

 private:
  LargestOpeningParams params_;
  OpeningTurn turn_;
};

}  // namespace rugbot_autonomy

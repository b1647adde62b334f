// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include "rugbot_perception/laser_scan.h"

namespace rugbot_perception {

/** @brief Where a planar laser sits on base_link, from tf: ahead of it and above its ground plane. */
struct PlanarLaserMount {
  double x = 0.20;       ///< [m] ahead of base_link
  double height = 0.40;  ///< [m] above base_link's ground plane
};

/** @brief When a planar laser's return is the ground, not an obstacle. */
struct GroundReturnParams {
  /// [m] A return this far below the ground the robot stands on, or further, is ground lower
  /// down (the floor at a ramp's foot seen from the ramp); the laser's 1 cm noise and a degree of
  /// attitude error at 5 m stay within it. 0: off.
  double margin = 0.1;
  void validate() const;
};

/**
 * A planar laser tilts with the body. Pitched down a ramp (or rolled on a side slope), its beams
 * descend and meet the floor beyond the ramp's foot: a wall 1.5 m ahead for the Situation's
 * severities, the collision guard and the Motion Planner's dead-end test, where there is none.
 * Which returns are the ground follows from the attitude alone (the IMU's roll and pitch, REP
 * 103: positive pitch is nose down): a return whose end lies `margin` or more below base_link's
 * ground plane in the level frame is lower than anything the robot stands on. Level, a beam stays
 * at the laser's height for its whole range and no return is ever the ground.
 */
class GroundReturns {
 public:
  GroundReturns(const GroundReturnParams& params, const PlanarLaserMount& mount);

  /** @brief [m] How far beam `bearing` [rad] of the laser reaches before the ground plane
   * `margin` below base_link, at attitude (roll, pitch); +Inf where it never does. */
  double reach(double bearing, double roll, double pitch) const;
  /**
   * @brief Replaces every return at or beyond its reach with +Inf (REP 117: nothing within range
   * in the laser's plane, the reading of a beam that went over the edge of a slope) and returns
   * how many it replaced. Error beams and -Inf stay as they are.
   */
  int clear(LaserScan* scan, double roll, double pitch) const;

 private:
  GroundReturnParams params_;
  PlanarLaserMount mount_;
};

}  // namespace rugbot_perception

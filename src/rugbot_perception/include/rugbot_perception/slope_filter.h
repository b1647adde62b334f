// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include "rugbot_perception/inclined_laser_hazards.h"

namespace rugbot_perception {

/** @brief When a height the inclined laser sees is ground sloping, not a step or a drop. */
struct SlopeParams {
  /// [m a metre travelled] A height that grew no faster than this while the robot drove is a
  /// slope: tan 20 deg, beyond the 15 deg ramps the Rugbot drives. 0: off.
  double max_slope = 0.364;
  double flat = 0.02;  ///< [m] heights within this of the ground are flat ground (the laser's noise)
  void validate() const;
};

/**
 * Tells a ramp's crest and foot from a drop and a step. Seen from a robot still level on a
 * plateau, the ramp down beyond its edge is a fall, and from a robot pitched down a ramp, the
 * floor at its foot is an obstacle: Eq. (1) measures heights against the plane the robot stands
 * on. But such a height appears gradually, by the slope's gradient for every metre driven on,
 * while the edge of a ditch or a step's face meets the beams' line at once: the height jumps
 * within a scan or two. A rise or a fall that stayed within max_slope of the travel since the
 * ground was last flat is a slope; apply() then clears its severities and its flag. A height
 * that appears without travel (turning in place) is never a slope. Beyond fall_max (what Remark
 * 3.2 calls harmless) or obstacle_max (what the robot should attempt) it is never one either.
 */
class SlopeFilter {
 public:
  SlopeFilter(const SlopeParams& params, const InclinedLaserParams& bands);

  /** @brief `travel` [m]: the odometry's path length so far (never decreasing). */
  void apply(double travel, InclinedHazards* hazards);

  bool risingSlope() const { return rise_.slope; }
  bool fallingSlope() const { return fall_.slope; }

 private:
  /** One side (rise or fall): the travel when the ground was last flat, and the verdict. */
  struct Side {
    double flat_at = 0.0;
    bool seen_flat = false;
    bool slope = false;
    void update(double travel, double height, double limit, const SlopeParams& p);
  };
  SlopeParams params_;
  InclinedLaserParams bands_;
  Side rise_, fall_;
};

}  // namespace rugbot_perception

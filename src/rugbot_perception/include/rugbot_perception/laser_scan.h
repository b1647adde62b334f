// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <cmath>
#include <string>
#include <vector>

namespace rugbot_perception {

/** A planar scan as perception needs it: ranges [m] from the rightmost beam counter-clockwise. */
struct LaserScan {
  std::vector<float> ranges;
  float angle_min = 0.0f;        ///< [rad] of beam 0
  float angle_increment = 0.0f;  ///< [rad]
  float range_min = 0.0f;        ///< [m]
  float range_max = 0.0f;        ///< [m]

  /**
   * @brief The distance a beam stands for, or NaN for an error beam.
   * REP 117: NaN = no measurement, +Inf = nothing within range (free: an open hall is not a
   * wall), -Inf = an object too close to measure. -Inf counts as an obstacle at distance 0, the
   * safe reading; +Inf as a return at infinity; NaN and finite values outside
   * [range_min, range_max] (Hokuyo error codes) are errors.
   */
  float distance(std::size_t i) const {
    const float r = ranges[i];
    if (r == -INFINITY) return 0.0f;
    if (r == INFINITY) return INFINITY;
    if (std::isfinite(r) && r >= range_min && r <= range_max) return r;
    return NAN;
  }
};

/**
 * @brief Why a scan cannot be analysed at all ("" when it can): no beams, angles that are not
 * finite or do not increase, range limits that are not a range, or limits that look like
 * millimetres. Such a scan counts as one without valid beams: blocked, never free.
 */
std::string scanProblem(const LaserScan& scan);

}  // namespace rugbot_perception

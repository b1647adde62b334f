// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <cstddef>

#include "rugbot_perception/laser_scan.h"

namespace rugbot_perception {

/** @brief Table I of the paper in SI units: beam fractions and distances [m] of the front LRF. */
struct FrontLaserParams {
  double f_right_min = 0.0, f_right_max = 3.0 / 8.0;
  double f_front_min = 3.0 / 8.0, f_front_max = 5.0 / 8.0;
  double f_left_min = 5.0 / 8.0, f_left_max = 1.0;
  double d_min = 0.28;          ///< d^F_min: front severity 1 within
  double d_max = 0.60;          ///< d^F_max: end of the linear front ramp
  double d_ignore_side = 0.60;  ///< d^F_IgnoreSide: beyond, sides are damped
  double d_sd = 0.31;           ///< d^F_SD: side severity 1 within
  double d_shd = 0.60;          ///< d^F_SHD: side severity half at
  double d_side_max = 0.70;     ///< d^F_SideMax: no side severity beyond

  /** @brief gamma = 0.693 / (d_SHD - d_SD) [1/m]. */
  double gamma() const { return 0.693 / (d_shd - d_sd); }
  /** @brief Throws std::invalid_argument naming the first bad value. */
  void validate() const;
};

/** @brief Obstacle severities from one front scan. */
struct FrontSeverities {
  double front = 0.0, left = 0.0, right = 0.0;
  bool obstacle = false;  ///< an obstacle within d_SideMax on a side or d_IgnoreSide in front
  bool error = false;     ///< a sector had no valid beam: its severity is 1 (unknown is unsafe)
};

/** Assigns side and front severities to a front scan exactly as Algorithms III.1 and III.2. */
class FrontLaserSeverity {
 public:
  explicit FrontLaserSeverity(const FrontLaserParams& params);

  FrontSeverities compute(const LaserScan& scan) const;

  /** @brief Beams [first, last) of a sector for a scan of n beams: n f_min <= i < n f_max. */
  static void sector(std::size_t n, double f_min, double f_max, std::size_t* first, std::size_t* last);

 private:
  /** @brief Shortest valid distance in [first, last), NaN when none is valid. */
  static float shortest(const LaserScan& scan, std::size_t first, std::size_t last);
  double sideSeverity(float d, bool* obstacle) const;

  FrontLaserParams p_;
};

}  // namespace rugbot_perception

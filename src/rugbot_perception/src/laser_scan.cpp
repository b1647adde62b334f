// SPDX-License-Identifier: BSD-3-Clause
#include "rugbot_perception/laser_scan.h"

namespace rugbot_perception {

std::string scanProblem(const LaserScan& s) {
  if (s.ranges.empty()) return "no beams";
  if (!std::isfinite(s.angle_min) || !std::isfinite(s.angle_increment) || s.angle_increment <= 0.0f)
    return "angle_increment " + std::to_string(s.angle_increment) + " rad does not step counter-clockwise";
  if (!std::isfinite(s.range_min) || !std::isfinite(s.range_max) || s.range_min < 0.0f || s.range_max <= s.range_min)
    return "range limits " + std::to_string(s.range_min) + ".." + std::to_string(s.range_max) + " m are not a range";
  // No laser on a rescue robot reaches 100 m: such limits are millimetres sent as metres.
  if (s.range_max > 100.0f) return "range_max " + std::to_string(s.range_max) + " m: ranges not in metres?";
  return "";
}

}  // namespace rugbot_perception

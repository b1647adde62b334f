// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <algorithm>
#include <cmath>

namespace rugbot_victims {

/**
 * @brief The line of sight from a camera at `from` to what it saw at `to`, in the map plane [m].
 * A blob is placed by the depth points behind it, so what one blob is may be placed anywhere
 * along this line: on the body, on the wall beyond it, on a wall's end in front of it.
 */
class SightLine {
 public:
  SightLine(double from_x, double from_y, double to_x, double to_y)
      : x0_(from_x), y0_(from_y), dx_(to_x - from_x), dy_(to_y - from_y), range_(std::hypot(dx_, dy_)) {}

  /** @brief False when `from` and `to` coincide (no direction) or either is not finite. */
  bool valid() const { return std::isfinite(range_) && range_ > 1e-6; }
  double range() const { return range_; }
  /** @brief How far along the line (x, y)'s foot is from the camera; negative behind it. */
  double along(double x, double y) const { return ((x - x0_) * dx_ + (y - y0_) * dy_) / range_; }
  /** @brief How far (x, y) is from the line, extended both ways. */
  double across(double x, double y) const { return std::abs((x - x0_) * dy_ - (y - y0_) * dx_) / range_; }
  /** @brief How far (x, y) is from the segment between the camera and what it saw. */
  double toSegment(double x, double y) const {
    const double u = std::clamp(along(x, y) / range_, 0.0, 1.0);
    return std::hypot(x0_ + u * dx_ - x, y0_ + u * dy_ - y);
  }

 private:
  double x0_, y0_, dx_, dy_, range_;
};

}  // namespace rugbot_victims

// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <cmath>

namespace rugbot_mapping {

/** @brief A planar pose: x, y [m], theta [rad] in (-pi, pi]. */
struct Pose2D {
  double x = 0.0, y = 0.0, theta = 0.0;

  /** @brief this * other: `other` given in this pose's frame. */
  Pose2D operator*(const Pose2D& o) const {
    const double c = std::cos(theta), s = std::sin(theta);
    return {x + c * o.x - s * o.y, y + s * o.x + c * o.y, std::remainder(theta + o.theta, 2.0 * M_PI)};
  }
  Pose2D inverse() const {
    const double c = std::cos(theta), s = std::sin(theta);
    return {-c * x - s * y, s * x - c * y, -theta};
  }
  /** @brief The pose of `to` in this pose's frame: inverse() * to. */
  Pose2D between(const Pose2D& to) const { return inverse() * to; }
};

}  // namespace rugbot_mapping

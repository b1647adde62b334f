// SPDX-License-Identifier: BSD-3-Clause
// Walls as segments, sampled into the points the collision guard keeps the body off: the corner a
// mission's robot was wedged in, for Back Off's and the escape planner's tests.
#pragma once

#include <cmath>
#include <vector>

#include "rugbot_perception/steep_obstacles.h"

namespace rugbot_autonomy {
namespace testing {

/** @brief A wall's face, a segment in the plane [m]. */
struct Segment {
  double x0, y0, x1, y1;
};

/** @brief Points every 2 cm along the segments, at the front laser's height. */
inline std::vector<rugbot_perception::Point3> pointsOf(const std::vector<Segment>& walls) {
  std::vector<rugbot_perception::Point3> pts;
  for (const Segment& w : walls) {
    const int n = static_cast<int>(std::hypot(w.x1 - w.x0, w.y1 - w.y0) / 0.02);
    for (int k = 0; k <= n; ++k)
      pts.push_back({w.x0 + (w.x1 - w.x0) * k / n, w.y0 + (w.y1 - w.y0) * k / n, 0.4});
  }
  return pts;
}

/**
 * @brief The yellow arena's wall_7 and wall_8 by their faces: a wall along x = 0.05 and, across
 * its foot, one along y = -0.95 out to x = 0.75. A mission's robot stood wedged in this corner at
 * (0.44, -0.15), heading -81 deg: its tail's corner 3 cm off wall_7, its flippers 0.25 m off wall_8.
 */
inline std::vector<Segment> wedgedCorner() { return {{0.05, -1.0, 0.05, 3.0}, {0.05, -0.95, 0.75, -0.95}}; }

/**
 * @brief The yellow arena's north-east pocket by its faces: 1.4 m wide (y 1.55 to 2.95), closed at
 * x = 3.95, open west of x = 1.95 where the wall along its south side ends. Too narrow for the
 * robot to turn on the spot (0.7 m sweep and the guard's margin), and deeper than Back Off's
 * reversals reached: a mission's robot backed out 1.2 m, stood at (2.27, 2.21), and asked the
 * operator three times.
 */
inline std::vector<Segment> northEastPocket() {
  return {{1.95, 1.55, 3.95, 1.55}, {3.95, 1.55, 3.95, 2.95}, {-0.5, 2.95, 3.95, 2.95}, {1.95, 1.45, 1.95, 1.55}};
}

}  // namespace testing
}  // namespace rugbot_autonomy

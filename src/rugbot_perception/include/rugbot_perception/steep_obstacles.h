// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <vector>

namespace rugbot_perception {

/** @brief A point in 3D [m]. */
struct Point3 {
  double x = 0.0, y = 0.0, z = 0.0;
};

struct SteepObstacleParams {
  double min_height = 0.17;  ///< [m] above base_link's ground plane: higher than the 15 cm steps the flippers climb
  double max_height = 0.50;  ///< [m] the body's height: what is higher, the robot passes under
  double min_rise = 0.06;    ///< [m] steepness is judged over at least this rise, above the depth noise
  double max_run = 1.0;      ///< [m of horizontal run per m of rise] steeper than 45 deg (a 15 deg ramp runs 3.7)
  int max_rows = 40;         ///< rows searched below a point for that rise
  void validate() const;
};

/**
 * @brief The points of an organised depth cloud (row-major, row 0 at the top, in base_link, NaN
 * where no return) that lie on a steep surface between `min_height` and `max_height`: what the
 * body would hit below the front laser's plane, 0.4 m up (a lying victim, a low box).
 *
 * A point counts when, down its image column, the first point at least `min_rise` lower is at
 * most `max_run * rise` nearer horizontally: a wall or a box's side, not a ramp, whose surface
 * rises less than it runs, and not a flying pixel between two depths, whose neighbours in its
 * column scatter in range. The ground is base_link's plane, so on a ramp the ramp is the ground.
 */
std::vector<Point3> steepObstacles(const std::vector<Point3>& points, int width, int height,
                                   const SteepObstacleParams& params);

}  // namespace rugbot_perception

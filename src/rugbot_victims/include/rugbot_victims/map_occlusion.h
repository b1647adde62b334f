// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <cstdint>
#include <vector>

namespace rugbot_victims {

/** @brief The SLAM's occupancy grid as nav_msgs/OccupancyGrid has it (row-major, -1 unknown, 0..100). */
struct OccupancyView {
  int width = 0, height = 0;
  double resolution = 0.05;             ///< [m]
  double origin_x = 0.0, origin_y = 0.0;  ///< [m] corner of cell (0, 0), map frame
  std::vector<int8_t> cells;
  int8_t occupied_from = 65;            ///< a cell this likely or more is a wall
};

/**
 * @brief How far [m] (x, y) lies beyond the first occupied cell on the line of sight from the
 * camera at (from_x, from_y); 0 when no occupied cell is before it, or the grid does not cover
 * the camera. A detection a wall's thickness and more behind a wall the camera sees is not what
 * the camera saw: the lasers map walls where they are, the depth behind a blob's fringe is not.
 */
double depthBehindOccupied(const OccupancyView& grid, double from_x, double from_y, double x, double y);

}  // namespace rugbot_victims

// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <cmath>
#include <cstdint>
#include <vector>

namespace rugbot_autonomy {

/**
 * An occupancy grid as nav_msgs/OccupancyGrid carries it, axis-aligned: cells row-major from the
 * origin (the corner of cell (0, 0)), -1 unknown, 0..100 occupancy probability in percent.
 */
struct GridMap {
  int width = 0;
  int height = 0;
  double resolution = 0.05;  ///< [m]
  double origin_x = 0.0;     ///< [m]
  double origin_y = 0.0;
  std::vector<int8_t> cells;

  bool contains(int i, int j) const { return i >= 0 && j >= 0 && i < width && j < height; }
  int index(int i, int j) const { return j * width + i; }
  int8_t at(int i, int j) const { return cells[static_cast<std::size_t>(index(i, j))]; }
  void cellOf(double x, double y, int* i, int* j) const {
    *i = static_cast<int>(std::floor((x - origin_x) / resolution));
    *j = static_cast<int>(std::floor((y - origin_y) / resolution));
  }
  void centreOf(int i, int j, double* x, double* y) const {
    *x = origin_x + (i + 0.5) * resolution;
    *y = origin_y + (j + 0.5) * resolution;
  }
};

}  // namespace rugbot_autonomy

// SPDX-License-Identifier: BSD-3-Clause
#include "rugbot_victims/map_occlusion.h"

#include <cmath>

#include "rugbot_common/grid_line.h"

namespace rugbot_victims {

double depthBehindOccupied(const OccupancyView& grid, double from_x, double from_y, double x, double y) {
  if (grid.width <= 0 || grid.height <= 0 || grid.cells.size() != static_cast<std::size_t>(grid.width) * grid.height ||
      !(grid.resolution > 0.0) || !std::isfinite(from_x + from_y + x + y))
    return 0.0;
  auto cell = [&](double v, double origin) { return static_cast<int>(std::floor((v - origin) / grid.resolution)); };
  const int i0 = cell(from_x, grid.origin_x), j0 = cell(from_y, grid.origin_y);
  const int i1 = cell(x, grid.origin_x), j1 = cell(y, grid.origin_y);
  auto inside = [&](int i, int j) { return i >= 0 && j >= 0 && i < grid.width && j < grid.height; };
  if (!inside(i0, j0)) return 0.0;
  double behind = 0.0;
  rugbot_common::forEachCellOnLine(i0, j0, i1, j1, [&](int i, int j) {
    if (!inside(i, j)) return false;
    if (grid.cells[static_cast<std::size_t>(j) * grid.width + i] < grid.occupied_from) return true;
    const double cx = grid.origin_x + (i + 0.5) * grid.resolution, cy = grid.origin_y + (j + 0.5) * grid.resolution;
    behind = std::hypot(x - from_x, y - from_y) - std::hypot(cx - from_x, cy - from_y);
    return false;
  });
  return behind > 0.0 ? behind : 0.0;
}

}  // namespace rugbot_victims

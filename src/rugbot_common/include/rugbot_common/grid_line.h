// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <cstdlib>

namespace rugbot_common {

/**
 * @brief Visits the cells of a grid on the line from (i0, j0) to (i1, j1) (Bresenham), the start
 * first, the end excluded; stops early when `visit(i, j)` returns false. Returns whether it got to
 * the end. The occupancy grid marks a ray's free cells with it, the search coverage what a camera
 * sees up to the first wall.
 */
template <typename Visit>
bool forEachCellOnLine(int i0, int j0, int i1, int j1, Visit visit) {
  const int dx = std::abs(i1 - i0), dy = -std::abs(j1 - j0), sx = i0 < i1 ? 1 : -1, sy = j0 < j1 ? 1 : -1;
  int err = dx + dy, x = i0, y = j0;
  while (!(x == i1 && y == j1)) {
    if (!visit(x, y)) return false;
    const int e2 = 2 * err;
    if (e2 >= dy) err += dy, x += sx;
    if (e2 <= dx) err += dx, y += sy;
  }
  return true;
}

}  // namespace rugbot_common

// SPDX-License-Identifier: BSD-3-Clause
#include "rugbot_autonomy/shared_map.h"

#include <cstddef>

namespace rugbot_autonomy {

void fillUnknownFrom(const GridMap& other, const Pose2D& other_in_own, GridMap* own) {
  if (other.width <= 0 || other.height <= 0 || !(other.resolution > 0.0) ||
      other.cells.size() != static_cast<std::size_t>(other.width) * other.height)
    return;
  for (int j = 0; j < own->height; ++j)
    for (int i = 0; i < own->width; ++i) {
      int8_t& cell = own->cells[static_cast<std::size_t>(own->index(i, j))];
      if (cell >= 0) continue;
      double x, y, ox, oy;
      own->centreOf(i, j, &x, &y);
      toLocal(other_in_own, x, y, &ox, &oy);
      int oi, oj;
      other.cellOf(ox, oy, &oi, &oj);
      if (other.contains(oi, oj) && other.at(oi, oj) >= 0) cell = other.at(oi, oj);
    }
}

}  // namespace rugbot_autonomy

// SPDX-License-Identifier: BSD-3-Clause
#include "rugbot_autonomy/shared_map.h"

#include <algorithm>
#include <cstddef>
#include <limits>
#include <stdexcept>

namespace rugbot_autonomy {

namespace {
bool usable(const GridMap& g) {
  return g.width > 0 && g.height > 0 && g.resolution > 0.0 &&
         g.cells.size() == static_cast<std::size_t>(g.width) * g.height;
}
}  // namespace

void fillUnknownFrom(const GridMap& other, const Pose2D& other_in_own, GridMap* own) {
  if (!usable(other)) return;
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

GridMap teamMap(const std::vector<PlacedMap>& maps, double resolution) {
  if (!(resolution > 0.0)) throw std::invalid_argument("team map: resolution must be > 0");
  double min_x = std::numeric_limits<double>::infinity(), min_y = min_x;
  double max_x = -min_x, max_y = -min_x;
  for (const PlacedMap& m : maps) {
    if (!m.map || !usable(*m.map)) continue;
    const GridMap& g = *m.map;
    const double c = std::cos(m.pose.yaw), s = std::sin(m.pose.yaw);
    for (double cx : {g.origin_x, g.origin_x + g.width * g.resolution})
      for (double cy : {g.origin_y, g.origin_y + g.height * g.resolution}) {
        const double x = m.pose.x + c * cx - s * cy, y = m.pose.y + s * cx + c * cy;
        min_x = std::min(min_x, x), max_x = std::max(max_x, x);
        min_y = std::min(min_y, y), max_y = std::max(max_y, y);
      }
  }
  GridMap team;
  team.resolution = resolution;
  if (!(min_x < max_x)) return team;
  // Cells on a whole multiple of the resolution, so that the grid does not jitter as maps grow;
  // a corner within 1e-6 cells of a cell boundary is on it (0.2 + 0.4 is not 0.6 in doubles).
  constexpr double kEps = 1e-6;
  team.origin_x = std::floor(min_x / resolution + kEps) * resolution;
  team.origin_y = std::floor(min_y / resolution + kEps) * resolution;
  team.width = static_cast<int>(std::ceil((max_x - team.origin_x) / resolution - kEps));
  team.height = static_cast<int>(std::ceil((max_y - team.origin_y) / resolution - kEps));
  team.cells.assign(static_cast<std::size_t>(team.width) * team.height, -1);
  for (const PlacedMap& m : maps)
    if (m.map) fillUnknownFrom(*m.map, m.pose, &team);
  return team;
}

}  // namespace rugbot_autonomy

// SPDX-License-Identifier: BSD-3-Clause
#include "rugbot_perception/steep_obstacles.h"

#include <cmath>
#include <stdexcept>

namespace rugbot_perception {

void SteepObstacleParams::validate() const {
  if (!(min_height < max_height && min_rise > 0.0 && max_run >= 0.0 && max_rows > 0))
    throw std::invalid_argument("steep obstacles: min_height < max_height, min_rise > 0, max_run >= 0, max_rows > 0");
}

std::vector<Point3> steepObstacles(const std::vector<Point3>& points, int width, int height,
                                   const SteepObstacleParams& p) {
  if (width < 0 || height < 0 || points.size() != static_cast<std::size_t>(width) * static_cast<std::size_t>(height))
    throw std::invalid_argument("steep obstacles: the cloud is not width x height points");
  std::vector<Point3> out;
  for (int r = 0; r < height; ++r)
    for (int c = 0; c < width; ++c) {
      const Point3& a = points[static_cast<std::size_t>(r) * width + c];
      if (!(a.z >= p.min_height && a.z <= p.max_height) || !std::isfinite(a.x) || !std::isfinite(a.y)) continue;
      for (int k = r + 1; k < height && k <= r + p.max_rows; ++k) {
        const Point3& b = points[static_cast<std::size_t>(k) * width + c];
        if (!std::isfinite(b.z)) continue;
        const double rise = a.z - b.z;
        if (rise < p.min_rise) continue;
        if (std::hypot(a.x - b.x, a.y - b.y) <= p.max_run * rise) out.push_back(a);
        break;
      }
    }
  return out;
}

}  // namespace rugbot_perception

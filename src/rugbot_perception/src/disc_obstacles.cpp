// SPDX-License-Identifier: BSD-3-Clause
#include "rugbot_perception/disc_obstacles.h"

#include <cmath>

namespace rugbot_perception {

void shadeDiscs(const std::vector<Disc>& discs, LaserScan* scan) {
  if (discs.empty()) return;
  for (std::size_t i = 0; i < scan->ranges.size(); ++i) {
    const double a = scan->angle_min + scan->angle_increment * static_cast<double>(i);
    const double c = std::cos(a), s = std::sin(a);
    double nearest = INFINITY;
    for (const Disc& d : discs) {
      const double along = d.x * c + d.y * s;         // the centre's projection on the beam
      const double across2 = d.x * d.x + d.y * d.y - along * along;
      const double r2 = d.radius * d.radius;
      if (across2 > r2) continue;
      const double t = along - std::sqrt(r2 - across2);  // entering the disc
      if (d.x * d.x + d.y * d.y > r2 && t > 0.0 && t < nearest) nearest = t;
    }
    if (nearest == INFINITY) continue;
    const float d = scan->distance(i);
    if (std::isnan(d) || nearest < d) scan->ranges[i] = static_cast<float>(std::max(nearest, double(scan->range_min)));
  }
}

}  // namespace rugbot_perception

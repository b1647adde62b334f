// SPDX-License-Identifier: BSD-3-Clause
#include "rugbot_perception/ground_returns.h"

#include <cmath>
#include <stdexcept>

namespace rugbot_perception {

void GroundReturnParams::validate() const {
  if (!(std::isfinite(margin) && margin >= 0.0)) throw std::invalid_argument("ground returns: margin must be >= 0");
}

GroundReturns::GroundReturns(const GroundReturnParams& params, const PlanarLaserMount& mount)
    : params_(params), mount_(mount) {
  params_.validate();
  if (!(std::isfinite(mount_.x) && std::isfinite(mount_.height) && mount_.height > 0.0))
    throw std::invalid_argument("ground returns: the laser must be mounted above the ground plane");
}

double GroundReturns::reach(double bearing, double roll, double pitch) const {
  if (params_.margin <= 0.0) return INFINITY;
  // base_link's axes in the level frame: R = Ry(pitch) Rx(roll), yaw does not matter. The
  // heights (z) of the laser and of a unit beam at `bearing` in base_link's plane.
  const double cp = std::cos(pitch), sp = std::sin(pitch), cr = std::cos(roll), sr = std::sin(roll);
  const double laser_z = -sp * mount_.x + cp * cr * mount_.height;
  const double beam_z = -sp * std::cos(bearing) + cp * sr * std::sin(bearing);
  if (beam_z >= 0.0) return INFINITY;
  return (laser_z + params_.margin) / -beam_z;
}

int GroundReturns::clear(LaserScan* scan, double roll, double pitch) const {
  int cleared = 0;
  for (std::size_t i = 0; i < scan->ranges.size(); ++i) {
    const float r = scan->ranges[i];
    if (!std::isfinite(r) || r < scan->range_min || r > scan->range_max) continue;
    if (r >= reach(scan->angle_min + scan->angle_increment * static_cast<double>(i), roll, pitch)) {
      scan->ranges[i] = INFINITY;
      ++cleared;
    }
  }
  return cleared;
}

}  // namespace rugbot_perception

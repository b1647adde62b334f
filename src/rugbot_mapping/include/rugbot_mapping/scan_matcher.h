// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include "rugbot_mapping/occupancy_grid.h"
#include "rugbot_mapping/pose2d.h"

namespace rugbot_mapping {

struct MatcherParams {
  int iterations = 15;          ///< Gauss-Newton steps per level
  int levels = 3;               ///< coarse-to-fine: the map at 4x, 2x, 1x its cell size (0: the prior as it is)
  double max_correction = 0.5;  ///< [m] a match that moves the prior further is refused
  double prior_weight = 0.0;    ///< pull to the prior, as a fraction of the scan's mean information (0: none)
  void validate() const;
};

/**
 * Scan-to-map matching by Gauss-Newton on the bilinearly interpolated occupancy of the map (as
 * Hector SLAM does): the pose that puts the scan's endpoints on occupied cells, started from the
 * odometry prior, first on coarser copies of the map (a wider basin), then on the map itself.
 */
class ScanMatcher {
 public:
  explicit ScanMatcher(const MatcherParams& params);
  /** @brief The refined pose; `score` (optional) is the mean occupancy at the endpoints [0..1]. */
  Pose2D match(const OccupancyGrid& map, const ScanPoints& scan, const Pose2D& prior, double* score = nullptr) const;

 private:
  MatcherParams params_;
};

}  // namespace rugbot_mapping

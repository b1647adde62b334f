// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <vector>

#include "rugbot_mapping/occupancy_grid.h"
#include "rugbot_mapping/pose2d.h"
#include "rugbot_mapping/scan_matcher.h"

namespace rugbot_mapping {

/** @brief A planar scan as the SLAM needs it (any beam count and field of view). */
struct PlanarScan {
  std::vector<float> ranges;
  double angle_min = 0.0, angle_increment = 0.0, range_min = 0.0, range_max = 0.0;
};

struct SlamParams {
  GridParams grid;
  MatcherParams matcher;
  double max_range = 30.0;      ///< [m] longer returns are inserted as free space up to max_free_range
  /// [m] a beam without a return clears this far (at most the scan's range_max): a real laser sees
  /// a dark wall to ~10 m, and beyond, a missing return is a window or glass as often as free space
  /// (30 m cleared the Freiburg logs' maps through their windows, and cost a third of the time).
  double max_free_range = 8.0;
  double max_tilt = 0.17;   ///< [rad] scans taken tilted more than this (a ramp) are skipped
  void validate() const;
};

/** @brief A pose of the trajectory, at a scan's time. */
struct StampedPose {
  double time = 0.0;
  Pose2D pose;
};

/**
 * Scan-matching SLAM, front end: each scan's pose is predicted from the odometry since the last
 * one, refined by matching the scan to the map built so far, and the scan then goes into the
 * map. The first scan fixes the map frame at the first odometry pose.
 */
class ScanSlam {
 public:
  explicit ScanSlam(const SlamParams& params);

  /**
   * @brief Adds a scan with the odometry pose at its time and the robot's tilt [rad].
   * @return false (and nothing changes) for a tilted scan or one without a usable beam.
   */
  bool add(const PlanarScan& scan, const Pose2D& odometry, double time, double tilt = 0.0);

  const OccupancyGrid& map() const { return map_; }
  const std::vector<StampedPose>& trajectory() const { return trajectory_; }
  std::size_t skipped() const { return skipped_; }
  /** @brief The map frame's pose in the odometry frame (tf map -> odom is its inverse's...). */
  Pose2D mapToOdom() const { return map_to_odom_; }

  /** @brief The scan's endpoints in the sensor frame: valid returns hit, longer ones clipped free. */
  static ScanPoints points(const PlanarScan& scan, double max_range, double max_free_range);

 private:
  SlamParams params_;
  OccupancyGrid map_;
  ScanMatcher matcher_;
  std::vector<StampedPose> trajectory_;
  Pose2D last_odometry_, last_pose_, map_to_odom_;
  std::size_t skipped_ = 0;
};

/** @brief Trajectory in TUM format: `timestamp x y z qx qy qz qw`, one line a pose. */
void writeTum(const std::vector<StampedPose>& trajectory, const std::string& path);
std::vector<StampedPose> readTum(const std::string& path);

}  // namespace rugbot_mapping

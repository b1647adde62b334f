// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <vector>

#include "rugbot_mapping/occupancy_grid.h"
#include "rugbot_mapping/pose_graph.h"
#include "rugbot_mapping/scan_matcher.h"
#include "rugbot_mapping/scan_slam.h"

namespace rugbot_mapping {

struct GraphSlamParams {
  SlamParams front;                 ///< grid, matcher, range, tilt
  double keyframe_distance = 0.25;  ///< [m] a new keyframe after this much travel ...
  double keyframe_angle = 0.25;     ///< [rad] ... or this much turning
  int local_keyframes = 20;         ///< the front end matches against a map of the last ones
  int loop_min_separation = 40;     ///< keyframes between a loop's two ends, at least
  double loop_radius = 3.5;         ///< [m] candidates within this of the current estimate
  int loop_candidates = 3;          ///< tried per keyframe, nearest first
  int loop_every = 2;               ///< keyframes between searches for closures
  double loop_window = 0.9;         ///< [m] correlative search +- around the estimate
  double loop_angle_window = 0.4;   ///< [rad]
  double loop_min_score = 0.68;     ///< mean occupancy at the endpoints to accept a closure
  void validate() const;
};

/**
 * Scan-matching SLAM with loop closure: the front end of ScanSlam against a local map of the
 * last keyframes, keyframes in a pose graph, and loop closures found by a correlative search of
 * the current scan in a submap around each older keyframe nearby, refined by Gauss-Newton and
 * accepted on their score; every accepted closure re-optimises the graph.
 */
class GraphSlam {
 public:
  explicit GraphSlam(const GraphSlamParams& params);
  bool add(const PlanarScan& scan, const Pose2D& odometry, double time, double tilt = 0.0);

  /** @brief Every scan's pose, keyframes as optimised and the others relative to theirs. */
  std::vector<StampedPose> trajectory() const;
  /** @brief The map of every keyframe at its optimised pose. */
  OccupancyGrid map() const;
  std::size_t skipped() const { return skipped_; }
  std::size_t loopClosures() const { return loops_; }
  std::size_t keyframes() const { return scans_.size(); }

 private:
  OccupancyGrid submap(int first, int last, double resolution) const;
  void rebuildLocalMap();
  void closeLoops(int current);
  bool correlativeSearch(const OccupancyGrid& coarse, const ScanPoints& scan, const Pose2D& guess, Pose2D* best) const;

  GraphSlamParams params_;
  ScanMatcher matcher_;
  PoseGraph graph_;
  OccupancyGrid local_;
  int local_first_ = 0;
  std::vector<ScanPoints> scans_;  // one a keyframe
  struct ScanRecord {
    double time;
    int keyframe;
    Pose2D relative;
  };
  std::vector<ScanRecord> records_;
  Pose2D last_odometry_, last_pose_;
  std::size_t skipped_ = 0, loops_ = 0;
};

}  // namespace rugbot_mapping

// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <vector>

#include "rugbot_mapping/icp_matcher.h"
#include "rugbot_mapping/occupancy_grid.h"
#include "rugbot_mapping/pose_graph.h"
#include "rugbot_mapping/scan_matcher.h"
#include "rugbot_mapping/scan_slam.h"

namespace rugbot_mapping {

struct GraphSlamParams {
  bool matching = true;             ///< false: every scan at its odometry pose (the baseline)
  SlamParams front;                 ///< grid, matcher, range, tilt
  IcpParams icp;                    ///< the fine match after the grid's, front end and loops
  int icp_keyframes = 8;            ///< the front end's ICP reference: the last ones' lines
  double recover_below = 0.7;       ///< a front-end match with fewer ICP inliers than this is ...
  double recover_window = 0.3;      ///< [m] ... searched again around the prior, this far ...
  double recover_angle_window = 0.6;  ///< [rad] ... and this far in heading (a fast turn)
  double doubt_below = 0.3;         ///< a scan with fewer inliers even then stays out of the map ...
  double doubt_jump = 0.3;          ///< [m] ... as does one matched further than this from its prior ...
  double doubt_turn = 0.35;         ///< [rad] ... or turned further than this ...
  int doubt_max_run = 5;            ///< ... unless this many in a row did (new ground, not a glitch)
  double keyframe_distance = 0.25;  ///< [m] a new keyframe after this much travel ...
  double keyframe_angle = 0.25;     ///< [rad] ... or this much turning
  int local_keyframes = 20;         ///< the front end matches against a map of the last ones
  int loop_min_separation = 40;     ///< keyframes between a loop's two ends, at least
  double loop_radius = 3.5;         ///< [m] candidates within this of the current estimate
  int loop_candidates = 3;          ///< tried per keyframe, nearest first
  int loop_every = 2;               ///< keyframes between searches for closures
  double loop_window = 0.4;         ///< [m] correlative search +- around the estimate right after a closure ...
  double loop_window_growth = 0.02; ///< ... widened this much a metre travelled since the last closure ...
  double loop_max_window = 2.5;     ///< [m] ... up to this (the candidates' radius grows with it)
  double loop_angle_window = 0.4;   ///< [rad]
  double loop_min_score = 0.68;     ///< mean occupancy at the endpoints to accept a closure ...
  double loop_min_inliers = 0.6;    ///< ... and share of them on the submap's lines after ICP
  double loop_sigma = 0.05;         ///< [m] a closure's error in a room (more along a corridor)
  double loop_max_chi2 = 25.0;      ///< a closure this far out after optimising is dropped (5 sigma)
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
  std::size_t loopClosures() const { return loops_ - rejected_; }
  /** @brief Closures dropped after optimising: they disagreed with all the others. */
  std::size_t rejectedClosures() const { return rejected_; }
  /** @brief Front-end matches that were poor and searched again. */
  std::size_t recoveries() const { return recoveries_; }
  /** @brief Scans that fitted nothing and were left out of the map. */
  std::size_t doubtful() const { return doubtful_; }
  std::size_t keyframes() const { return scans_.size(); }

 private:
  OccupancyGrid submap(int first, int last, double resolution, bool hits_only = false) const;
  void rebuildLocalMap();
  LineCloud lines(int first, int last) const;
  void closeLoops(int current);
  /** @param share if given, the share of the scan's hits on occupied cells at the best offset */
  bool correlativeSearch(const OccupancyGrid& coarse, const ScanPoints& scan, const Pose2D& guess, double window,
                         double angle_window, Pose2D* best, double* share = nullptr) const;
  Pose2D matchFrontEnd(const ScanPoints& scan, const Pose2D& prior, double* inliers);

  GraphSlamParams params_;
  ScanMatcher matcher_, loop_matcher_;
  IcpMatcher icp_;
  LineCloud recent_;  // the last icp_keyframes keyframes' lines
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
  Pose2D run_pose_, run_odometry_;  // a doubtful run's last good match, and its odometry
  std::size_t skipped_ = 0, loops_ = 0, recoveries_ = 0, doubtful_ = 0, rejected_ = 0;
  int doubtful_run_ = 0;
  double travel_ = 0.0;  // [m] keyframe to keyframe since the last closure
};

}  // namespace rugbot_mapping

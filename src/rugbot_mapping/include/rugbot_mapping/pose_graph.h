// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <vector>

#include <Eigen/Core>

#include "rugbot_mapping/pose2d.h"

namespace rugbot_mapping {

/** @brief A measured relative pose of node `to` in the frame of node `from`, with its information. */
struct PoseEdge {
  int from = 0, to = 0;
  Pose2D measurement;
  Eigen::Matrix3d information = Eigen::Matrix3d::Identity();
  /// Loop closures may be wrong: a robust (Huber) weight shrinks one that disagrees with the rest.
  bool robust = false;
};

/**
 * A 2D pose graph optimised by sparse Gauss-Newton (Eigen's SimplicialLDLT), the first node held
 * fixed: sequential edges from scan matching and loop-closure edges pull the poses together;
 * robust edges are reweighted each iteration (Huber, 3 sigma), so a false closure is outvoted.
 */
class PoseGraph {
 public:
  int addNode(const Pose2D& initial);
  void addEdge(const PoseEdge& edge) { edges_.push_back(edge); }
  /** @brief Gauss-Newton until the step is tiny or `iterations` are spent; returns the final chi^2. */
  double optimize(int iterations = 10);
  /**
   * @brief Removes the robust edges whose chi^2 at the current poses exceeds `max_chi2`: after an
   * optimisation the right closures agree with the chain and each other, a false one stands out.
   * @return how many were removed.
   */
  int removeOutliers(double max_chi2);

  const std::vector<Pose2D>& poses() const { return poses_; }
  Pose2D& pose(int i) { return poses_[i]; }
  const std::vector<PoseEdge>& edges() const { return edges_; }

 private:
  std::vector<Pose2D> poses_;
  std::vector<PoseEdge> edges_;
};

}  // namespace rugbot_mapping

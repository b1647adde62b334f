// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <vector>

#include <Eigen/Core>

#include "rugbot_mapping/occupancy_grid.h"
#include "rugbot_mapping/pose2d.h"

namespace rugbot_mapping {

/**
 * Reference points for point-to-line ICP: the hit endpoints of some scans in one frame, each with
 * the normal of the wall it lies on (fitted to its neighbours along the scan), and a bucket grid
 * for nearest-neighbour lookups. Points on no clear line (clutter, a lone return) are left out.
 */
class LineCloud {
 public:
  /** @param cell [m] bucket size; lookups reach at most this far. */
  explicit LineCloud(double cell = 0.3) : cell_(cell) {}

  /** @brief Adds a scan's lines at `pose`; call index() before the next lookup. */
  void add(const ScanPoints& scan, const Pose2D& pose);
  /** @brief Thins the points to one per 5 cm (the newest) and builds the lookup buckets. */
  void index();

  /** @brief The point nearest (x, y) within `radius` (<= the cell size), or -1. */
  int nearest(double x, double y, double radius) const;
  std::size_t size() const { return x_.size(); }
  double x(int k) const { return x_[k]; }
  double y(int k) const { return y_[k]; }
  double nx(int k) const { return nx_[k]; }
  double ny(int k) const { return ny_[k]; }
  /** @brief Signed distance of (x, y) from the line through point k. */
  double lineDistance(int k, double x, double y) const { return nx_[k] * (x - x_[k]) + ny_[k] * (y - y_[k]); }

 private:
  void thin();

  double cell_;
  std::vector<double> x_, y_, nx_, ny_;
  // Buckets in compressed rows: the points of bucket b are order_[start_[b] .. start_[b + 1]).
  double min_x_ = 0.0, min_y_ = 0.0;
  int width_ = 0, height_ = 0;
  std::vector<int> start_, order_;
};

struct IcpParams {
  int iterations = 20;
  double max_distance = 0.25;  ///< [m] correspondence gate of the first iterations ...
  double min_distance = 0.08;  ///< [m] ... shrinking to this ...
  /// [m/m] ... but never below this times the hit's range: the reference's points on a wall lie
  /// further apart the further it is (0.35 m at 20 m and 1 deg), and a gate of 8 cm there paired
  /// nothing, so far walls neither constrained the match nor counted as inliers.
  double gate_per_metre = 0.02;
  double prior_weight = 0.01;  ///< pull to the start, per pair, as a share of one pair's (0: none)
  double huber = 0.02;         ///< [m] residuals beyond this count linearly
  double max_correction = 0.3; ///< [m] a result further than this from the start is refused
  void validate() const;
};

struct IcpResult {
  bool converged = false;
  double inliers = 0.0;  ///< share of the scan's hits within min_distance of a line at the result
  int correspondences = 0;
  /// The normal equations over the pairs (J^T W J / pairs, x y theta): how well the scan pins each
  /// direction, the shape of the match's information.
  Eigen::Matrix3d hessian = Eigen::Matrix3d::Zero();
  /// The weakest direction's share of the constraint: the smallest eigenvalue of the hessian's
  /// translation block, 0 in a featureless corridor, 0.5 in a square room.
  double conditioning() const;
};

/**
 * Point-to-line ICP (Censi's PL-ICP in its Gauss-Newton form): each hit endpoint is paired with the
 * nearest reference point, and the pose minimises the Huber-weighted distances of the endpoints to
 * the reference points' lines. Far more precise than matching to a 5 cm grid; it needs a start
 * within a few decimetres, which the grid matcher gives.
 */
class IcpMatcher {
 public:
  explicit IcpMatcher(const IcpParams& params);
  Pose2D match(const LineCloud& reference, const ScanPoints& scan, const Pose2D& start, IcpResult* result = nullptr) const;

 private:
  IcpParams params_;
};

}  // namespace rugbot_mapping

// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <cstddef>
#include <vector>

#include <Eigen/Geometry>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

namespace rugbot_perception {

/** @brief One 3D sensor's filter chain, in SI units. */
struct CloudFilterParams {
  double min_range = 0.15;  ///< [m] closer returns are the sensor's own window or noise
  double max_range = 5.0;   ///< [m] beyond, depth noise is too large to map
  /// Neighbour support: a point is kept when at least `min_support` of its 8 image neighbours lie
  /// within jump_abs + jump_rel * range of it. Removes time-of-flight flying pixels (a mix of two
  /// surfaces, alike neither) and stereo speckle (a lone depth), keeps surfaces and their edges.
  double jump_abs = 0.05;   ///< [m]
  double jump_rel = 0.03;
  int min_support = 3;
  double voxel = 0.0;       ///< [m] PCL VoxelGrid leaf after the rest (0: off)
  /// The output keeps the input's rows and columns, a removed point NaN (voxel must be 0): for
  /// consumers that walk image neighbours (steepObstacles).
  bool keep_organised = false;
  /// The robot's own body in base_link (flippers and tracks seen by a low camera) is cut out.
  Eigen::AlignedBox3f body{Eigen::Vector3f(-0.30f, -0.32f, -0.05f), Eigen::Vector3f(0.56f, 0.32f, 0.45f)};
  void validate() const;
};

/** @brief What the filter removed, for diagnostics. */
struct CloudFilterStats {
  std::size_t input = 0, invalid = 0, range = 0, unsupported = 0, body = 0, output = 0;
};

/**
 * The filter chain of a depth sensor's organised cloud (row-major, NaN where nothing returned):
 * range limits, neighbour support (flying pixels, speckle), the robot's body, then an optional
 * PCL voxel grid; the survivors are moved into the target frame (odom or map), packed or, with
 * `keep_organised`, in their pixels.
 */
class CloudFilter {
 public:
  explicit CloudFilter(const CloudFilterParams& params);

  /**
   * @param cloud organised, in the sensor frame; throws std::invalid_argument when it is not
   * (width * height != size).
   * @param sensor_to_base the sensor's mount; @param sensor_to_target its pose in the target frame.
   */
  void filter(const pcl::PointCloud<pcl::PointXYZ>& cloud, const Eigen::Isometry3f& sensor_to_base,
              const Eigen::Isometry3f& sensor_to_target, pcl::PointCloud<pcl::PointXYZ>* out,
              CloudFilterStats* stats = nullptr) const;

  const CloudFilterParams& params() const { return params_; }

 private:
  CloudFilterParams params_;
  mutable std::vector<float> range_;  // scratch: each pixel's range, NaN when invalid
};

}  // namespace rugbot_perception

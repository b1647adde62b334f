// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <optional>
#include <vector>

#include <Eigen/Core>
#include <opencv2/core.hpp>

namespace rugbot_victims {

/**
 * @brief An ideal camera in a REP 103 body frame (x forward, y left, z up), as the simulator's
 * and the URDF's camera links are: pixel u grows to the right (-y), v downwards (-z).
 */
struct Pinhole {
  double f = 1.0, cx = 0.0, cy = 0.0;
  int width = 0, height = 0;
  static Pinhole fromFov(int width, int height, double horizontal_fov);
  /** @brief The pixel a point projects to; false behind the camera or outside the image. */
  bool project(const Eigen::Vector3f& p, cv::Point* pixel) const;
};

/** @brief Where a blob is, from the depth points behind it. */
struct Location {
  Eigen::Vector3f position = Eigen::Vector3f::Zero();  ///< in the camera's frame [m]
  int support = 0;                                     ///< depth points inside the blob
  /// The depth points' density behind the blob against their density where the depth camera sees
  /// in the image (the box of their pixels): about 1 for a blob wholly in its view.
  double coverage = 0.0;
};

/** @brief How a blob's depth points become its place. */
struct LocateParams {
  int min_support = 5;  ///< depth points the blob needs behind it; fewer, and it has no place
  /// The coverage a blob needs. The webcam sees 60 deg, the SwissRanger beside it 47.5: a blob at
  /// the webcam's edge lies mostly outside the depth camera's view, and the few points it has
  /// behind it are of what the depth camera sees past the body (mission run 11 placed a head seen
  /// beside a wall's end on the corner 0.8 m behind it, at a coverage of 0.04). 0: any.
  double min_coverage = 0.0;
  /// [m] The points are the body's near side; its centre lies about half a body's thickness
  /// farther, so the place is moved this much on along the ray (a victim seen head-first through a
  /// gap was placed on its head, 0.35-0.5 m from its centre).
  double beyond = 0.0;
  /// [m] The points behind a blob are of more than one surface where the blob's outline meets
  /// what lies beyond the body (the wall at its back) or in front of it (a door's frame): the
  /// cameras are 8 cm apart, so the outline takes their depth. Points are split into surfaces
  /// where their ranges, sorted, jump by more than this, and the blob is placed on the surface
  /// deepest inside the blob's mask (the body fills the blob; the others fringe it). 0: the
  /// median of every point (a victim 5 m off was placed on a door's frame 2 m before it).
  double surface_gap = 0.0;
  void validate() const;
};

/**
 * Locates an image blob in 3D from a depth cloud already in the camera's frame (the SwissRanger
 * cloud moved there with tf): the per-axis median of the points that project into the blob's
 * mask (which may be a reduction of the camera's image), of the surface deepest inside the mask
 * where they are of several (`surface_gap`), moved on by `beyond`. A blob with
 * fewer than `min_support` points behind it, or a coverage under `min_coverage`, has no place.
 */
std::optional<Location> locateBlob(const cv::Mat& mask, const Pinhole& camera, const std::vector<Eigen::Vector3f>& points,
                                   const LocateParams& params = LocateParams());

}  // namespace rugbot_victims

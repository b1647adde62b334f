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
};

/**
 * Locates an image blob in 3D from a depth cloud already in the camera's frame (the SwissRanger
 * cloud moved there with tf): the per-axis median of the points that project into the blob's
 * mask (which may be a reduction of the camera's image) and lie on the body. Needs at least
 * `min_support` of them; a blob nothing was measured behind has no place.
 *
 * The depth camera looks from beside the image's camera, so past a body's outline it sees what
 * lies behind (a wall 0.5 m behind a victim), and those points project into the blob too; with
 * a small blob (a head at the image's edge) they were most of them, and a victim was reported a
 * second time on the wall behind it. The body's points are the near ones: those within
 * `body_depth` [m] of the nearest (the 2nd percentile of the ranges: a stray point does not
 * decide, and the background may be most of the points). What hides part of the body (a wall's
 * end in front of it) is seen as itself, outside the blob, but its points land on the blob's
 * rim, so the rim is left out (a 3 x 3 erosion) where enough points remain without it.
 *
 * Those points are the body's near side; its centre lies about half a body's thickness farther,
 * so the result is moved `beyond` [m] further along the ray from the camera (a victim seen
 * head-first through a gap was placed on its head, 0.35-0.5 m from its centre).
 */
std::optional<Location> locateBlob(const cv::Mat& mask, const Pinhole& camera, const std::vector<Eigen::Vector3f>& points,
                                   int min_support = 5, double beyond = 0.0, double body_depth = 0.35);

}  // namespace rugbot_victims

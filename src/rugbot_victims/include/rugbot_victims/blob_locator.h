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
 * mask (which may be a reduction of the camera's image). Needs at least `min_support` of them; a blob nothing was measured behind has no place.
 * Those points are the body's near side; its centre lies about half a body's thickness farther,
 * so the result is moved `beyond` [m] further along the ray from the camera (a victim seen
 * head-first through a gap was placed on its head, 0.35-0.5 m from its centre).
 */
std::optional<Location> locateBlob(const cv::Mat& mask, const Pinhole& camera, const std::vector<Eigen::Vector3f>& points,
                                   int min_support = 5, double beyond = 0.0);

}  // namespace rugbot_victims

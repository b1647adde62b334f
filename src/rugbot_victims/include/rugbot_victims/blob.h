// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <opencv2/core.hpp>

namespace rugbot_victims {

/** @brief A region of the image [pixels of the input frame] and its size. */
struct Blob {
  cv::Rect box;
  cv::Point2d centroid;
  double area = 0.0;         ///< [pixels of the input frame]
  double temperature = 0.0;  ///< mean [deg C] (thermal blobs)
  cv::Mat mask;              ///< CV_8U, the blob's pixels (255); the image's size or a reduction of it
};

}  // namespace rugbot_victims

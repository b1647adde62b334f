// SPDX-License-Identifier: BSD-3-Clause
// Checks of incoming clouds, before any iterator or pcl::fromROSMsg reads them.
#pragma once

#include <string>

#include <sensor_msgs/PointCloud2.h>

namespace rugbot_perception {

/** @brief Why a cloud cannot be read ("" when it can): no float32 x, y, z fields, or sizes that do not add up. */
std::string cloudProblem(const sensor_msgs::PointCloud2& cloud);

}  // namespace rugbot_perception

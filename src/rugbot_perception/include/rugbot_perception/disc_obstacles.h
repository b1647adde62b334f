// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <vector>

#include "rugbot_perception/laser_scan.h"

namespace rugbot_perception {

/** @brief A round obstacle in the laser's frame [m]. */
struct Disc {
  double x = 0.0;
  double y = 0.0;
  double radius = 0.0;
};

/**
 * @brief Shortens every beam to where it first meets a disc, as if the laser saw it. Used for
 * obstacles the lasers cannot see but the stack knows of: a found victim lies below the front
 * laser (0.4 m up) and is met by the inclined laser only at the flippers' tips. A disc around the
 * laser itself is left out: where it is, is not known well enough to steer by.
 */
void shadeDiscs(const std::vector<Disc>& discs, LaserScan* scan);

}  // namespace rugbot_perception

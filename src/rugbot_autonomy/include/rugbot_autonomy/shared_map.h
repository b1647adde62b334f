// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include "rugbot_autonomy/grid_map.h"
#include "rugbot_autonomy/pose2d.h"

namespace rugbot_autonomy {

/**
 * @brief What the team knows, in `own`'s cells: `own`, with each of its unknown cells taken from
 * `other` where `other` knows it. `other_in_own` is `other`'s frame in `own`'s (x, y, yaw).
 *
 * For frontiers only: a robot plans its way on its own map, which its lasers have seen and its
 * guard agrees with, but a frontier whose unknown side a teammate has already mapped is explored.
 */
void fillUnknownFrom(const GridMap& other, const Pose2D& other_in_own, GridMap* own);

}  // namespace rugbot_autonomy

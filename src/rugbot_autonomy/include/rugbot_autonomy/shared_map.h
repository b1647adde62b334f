// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <vector>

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

/** @brief A robot's map and its frame's pose in the team's frame. */
struct PlacedMap {
  const GridMap* map = nullptr;
  Pose2D pose;
};

/**
 * @brief One map of what the team has seen, for the operator: an axis-aligned grid in the team's
 * frame, of `resolution`, that covers every map's footprint; each cell is taken from the first map
 * of `maps` that knows it. Two robots' maps drawn one over the other hide each other, because
 * rviz draws unknown cells opaque. Empty maps are skipped; no map at all gives an empty grid.
 * Throws std::invalid_argument for a resolution that is not positive.
 */
GridMap teamMap(const std::vector<PlacedMap>& maps, double resolution);

}  // namespace rugbot_autonomy

// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <cstddef>
#include <cstdint>
#include <unordered_set>

#include "rugbot_autonomy/grid_map.h"
#include "rugbot_autonomy/pose2d.h"

namespace rugbot_autonomy {

struct SearchCoverageParams {
  double range = 3.5;             ///< [m] the victim detectors find a victim this far away
  double fov = 0.785;             ///< [rad] horizontal, of the narrowest victim camera (thermal: every victim is warm)
  double footprint_radius = 0.6;  ///< [m] around the robot counts as searched: no victim lies under it
  /// [m] a victim centred this near a looked-at cell has part of its body there, and the thermal
  /// camera finds it by that part: the strips along walls a camera passing by never quite looks
  /// into are searched (without it the robot drove into the corners of small rooms to look)
  double victim_radius = 0.3;
  int occupied_threshold = 50;    ///< cells at or above [%] block the view
  void validate() const;
};

/**
 * Where the victim cameras have looked: the map cells a camera's view reached, up to `range`,
 * within `fov`, up to the first wall or unknown cell (what the map does not know to be open is not
 * counted as seen). The lasers map a room long before the cameras look into all of it: a victim
 * at the end of a corridor mapped from its other end, or in a niche seen only from the side, is on
 * the map and was never in a camera's view. The frontier planner treats the free cells not looked
 * at as unexplored (mask), so the robot goes to look at them.
 *
 * Cells are kept by their place (at the grid's resolution), not by index, so a map that grows
 * keeps what was seen.
 */
class SearchCoverage {
 public:
  explicit SearchCoverage(const SearchCoverageParams& params = {});

  /** @brief Marks what a camera at `view` (position and heading, in `grid`'s frame) sees of `grid`. */
  void look(const GridMap& grid, const Pose2D& view);
  /** @brief Whether the cell of `grid` holding (x, y) has been looked at. */
  bool searched(const GridMap& grid, double x, double y) const;
  /**
   * @brief `known` (the map the planner takes as explored; same cells as `grid`) with every cell
   * that is free in `grid` and farther than victim_radius from any cell looked at made unknown.
   */
  GridMap mask(const GridMap& grid, const GridMap& known) const;
  std::size_t cells() const { return seen_.size(); }
  /** @brief Forgets everything: the next search starts over. */
  void clear() { seen_.clear(); }

 private:
  std::int64_t key(const GridMap& grid, int i, int j) const;

  SearchCoverageParams params_;
  double resolution_ = 0.0;  ///< of the grids looked at; another resolution starts over
  std::unordered_set<std::int64_t> seen_;
};

}  // namespace rugbot_autonomy

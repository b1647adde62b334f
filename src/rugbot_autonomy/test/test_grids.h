// SPDX-License-Identifier: BSD-3-Clause
// Occupancy grids drawn as text, and a robot small for them, for the planner and search coverage tests.
#pragma once

#include <string>
#include <vector>

#include "rugbot_autonomy/frontier_planner.h"
#include "rugbot_autonomy/grid_map.h"

namespace rugbot_autonomy {
namespace testing {

/** '#' occupied, '.' free, '?' unknown; row 0 of `rows` is the top (largest y). 0.1 m cells. */
inline GridMap draw(const std::vector<std::string>& rows) {
  GridMap g;
  g.resolution = 0.1;
  g.height = static_cast<int>(rows.size());
  g.width = static_cast<int>(rows[0].size());
  g.cells.resize(static_cast<std::size_t>(g.width * g.height));
  for (int j = 0; j < g.height; ++j)
    for (int i = 0; i < g.width; ++i) {
      const char c = rows[static_cast<std::size_t>(g.height - 1 - j)][static_cast<std::size_t>(i)];
      g.cells[static_cast<std::size_t>(g.index(i, j))] = c == '#' ? 100 : c == '.' ? 0 : -1;
    }
  return g;
}

/** A room 1 m by 0.4 m with frontiers (unknown cells) at both ends. */
inline GridMap roomWithTwoFrontiers() {
  return draw({
      "############",
      "?..........?",
      "?..........?",
      "?..........?",
      "?..........?",
      "############",
  });
}

/** A robot for draw()'s 0.1 m cells: a gap of 4 free cells passes, 2 do not. */
inline FrontierPlannerParams smallPlanner() {
  FrontierPlannerParams p;
  p.inscribed_radius = 0.15;  // 1.5 cells
  p.inflation_radius = 0.25;
  p.min_frontier_cells = 2;
  p.min_goal_distance = 0.2;
  p.escape_radius = 0.0;
  p.turn_cost = 0.0;  // the tests that want it set it
  return p;
}

}  // namespace testing
}  // namespace rugbot_autonomy

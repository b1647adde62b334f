// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <cmath>
#include <optional>
#include <vector>

#include "rugbot_autonomy/grid_map.h"
#include "rugbot_autonomy/plan.h"
#include "rugbot_autonomy/search_area.h"

namespace rugbot_autonomy {

struct FrontierPlannerParams {
  int occupied_threshold = 50;    ///< cells at or above [%] are obstacles
  double inscribed_radius = 0.32; ///< [m] nearer an obstacle the robot's body touches it
  double inflation_radius = 0.6;  ///< [m] out to here cells cost more, so paths keep off walls
  double inflation_cost = 4.0;    ///< extra cost per metre right at inscribed_radius, falling to 0
  double escape_radius = 0.5;     ///< [m] around the robot, inscribed cells are passable (to get out)
  int min_frontier_cells = 6;     ///< smaller frontiers are noise
  double min_goal_distance = 0.5; ///< [m] frontier cells this near the robot are its own blind spot, never goals
  double blacklist_radius = 0.5;  ///< [m] around a failed goal no frontier is chosen
  double blacklist_time = 120.0;  ///< [s] for this long (0: for ever): the map, the robot's place and the way there change
  double teammate_radius = 3.0;   ///< [m] a frontier this near another robot is its to explore...
  double teammate_cost = 6.0;     ///< [m] ...and costs up to this much more (linearly less farther out)
  double outside_area_cost = 30.0;  ///< [m] a frontier outside the robot's search area costs this much more
  /// [m per rad] a frontier whose path starts off the robot's heading costs this much more per
  /// radian of turn: turning in place is slow, and it is where a tracked robot's motors stall
  double turn_cost = 0.4;
  /// [m] a frontier needs a view, not a visit (the lasers and cameras see metres ahead): its goal
  /// is the last cell on the way to it this far from obstacles and from unexplored cells, where
  /// the robot can still turn round (its sweep radius and a margin), reached facing the frontier.
  /// A dead end narrower than a turn is looked into from its mouth, not entered: inside, the robot
  /// gets out only by reversing. A frontier whose such cell is the robot's place has been looked
  /// at from here and is left out (0: off, the frontier's cheapest cell)
  double turn_clearance = 0.0;
  /// [m] a frontier the robot cannot get to (the mapped mouth of a pocket narrower than its body)
  /// is looked into from the cheapest reachable cell within this range that sees it over mapped
  /// floor, where the robot can turn round (turn_clearance), and it turns there to face it (0:
  /// off, such frontiers are left out)
  double view_range = 0.0;
  void validate() const;
};

/** @brief What a planning run found, in the grid's frame. */
struct FrontierPlan {
  bool found = false;
  Pose2D goal;
  std::vector<Pose2D> path;  ///< robot to goal, one point per cell
  std::optional<double> face;  ///< [rad] at the goal, turn to this heading: a view goal (view_range)
  double cost = 0.0;         ///< [m] path length weighted by the inflation
  int frontiers = 0;         ///< reachable frontiers of min_frontier_cells or more
  int blacklisted = 0;       ///< of those, left out because a goal failed there
};

/**
 * Frontier exploration on the occupancy grid: frontier cells are known-free cells beside unknown
 * ones; Dijkstra from the robot over free cells (unknown is never entered, obstacles grown by the
 * robot's inscribed radius, an inflation cost beyond) reaches some of them; of the reachable
 * frontiers the cheapest to get to wins. Unreachable frontiers are never chosen; a goal the robot
 * failed to reach is blacklisted and nothing near it is chosen for `blacklist_time`. With other
 * robots, a frontier near where one is or has been costs more (up to `teammate_cost` within
 * `teammate_radius` of the nearest such place): each robot maps alone, and a frontier of its own
 * map that a teammate has driven past is already explored. Where the teammates' maps come in too,
 * `explored` (the own map with its unknown cells filled from theirs, fillUnknownFrom) decides
 * what a frontier is: a frontier whose unknown side a teammate has mapped is none. With
 * `view_range`, a mapped frontier no path reaches is a goal too: a place to look into it from.
 */
class FrontierPlanner {
 public:
  explicit FrontierPlanner(const FrontierPlannerParams& params = {});

  /**
   * @brief The cheapest reachable frontier at `time` [s] (for the blacklist's expiry); `teammates`
   * are where the other robots are and have been, in the grid's frame; `explored`, if given, is
   * what the team knows in `grid`'s cells (same geometry, else std::invalid_argument); `area`, if
   * given, is the robot's search area: frontiers outside it cost outside_area_cost more, so it
   * searches there only when its own part is done.
   */
  FrontierPlan plan(const GridMap& grid, const Pose2D& robot, double time = 0.0,
                    const std::vector<Pose2D>& teammates = {}, const GridMap* explored = nullptr,
                    const SearchArea* area = nullptr) const;
  /** @brief As above, for a robot whose heading is not known (no turn_cost). */
  FrontierPlan plan(const GridMap& grid, double robot_x, double robot_y, double time = 0.0,
                    const std::vector<Pose2D>& teammates = {}, const GridMap* explored = nullptr,
                    const SearchArea* area = nullptr) const {
    return plan(grid, Pose2D{robot_x, robot_y, std::nan("")}, time, teammates, explored, area);
  }
  /** @brief Leaves frontiers near `goal` out from `time` [s] for blacklist_time. */
  void blacklist(const Pose2D& goal, double time = 0.0) { blacklist_.push_back({goal, time}); }
  std::size_t blacklisted(double time) const;
  /**
   * @brief The robot has looked from `view` (a view goal, facing its pocket): a pocket seen from
   * there (view_range, over mapped floor) is no goal any more, until forgetLooks(). Unlike a
   * reachable frontier, a look into a pocket maps nothing there that would end it.
   */
  void lookedFrom(const Pose2D& view) { looked_from_.push_back(view); }
  /** @brief The search starts over: pockets looked into are goals again. */
  void forgetLooks() { looked_from_.clear(); }
  std::size_t looks() const { return looked_from_.size(); }

 private:
  struct Failed {
    Pose2D goal;
    double time;
  };
  bool isBlacklisted(double x, double y, double time) const;
  bool expired(const Failed& f, double time) const {
    return params_.blacklist_time > 0.0 && time - f.time >= params_.blacklist_time;
  }

  FrontierPlannerParams params_;
  std::vector<Failed> blacklist_;
  std::vector<Pose2D> looked_from_;
};

}  // namespace rugbot_autonomy

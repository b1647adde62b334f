// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <memory>
#include <mutex>
#include <optional>
#include <vector>

#include "rugbot_autonomy/frontier_planner.h"
#include "rugbot_autonomy/grid_map.h"
#include "rugbot_autonomy/search_area.h"
#include "rugbot_autonomy/search_coverage.h"
#include "rugbot_perception/steep_obstacles.h"

namespace rugbot_autonomy {

struct ExplorationParams {
  FrontierPlannerParams planner;
  bool search = false;           ///< also go where the victim cameras have not looked
  SearchCoverageParams coverage; ///< used with `search`
  double victim_radius = 0.4;    ///< [m] a found victim is planned around as a disc this wide
  double teammate_spacing = 0.5; ///< [m] the teammates' trails keep a place this far from the others
  void validate() const;
};

/** @brief A teammate's map and where its frame lies in the grid's. */
struct PlacedGrid {
  GridMap grid;
  Pose2D pose;
};

/** @brief One planning run's inputs, all in the grid's frame (the map's). */
struct ExplorationInput {
  Pose2D robot;
  double time = 0.0;  ///< [s] for the blacklist's expiry
  std::vector<Pose2D> views;                        ///< camera poses since the last run
  std::vector<rugbot_perception::Point3> victims;   ///< found, not rejected
  std::vector<rugbot_perception::Point3> below;     ///< depth obstacles the lasers do not see
  std::vector<Pose2D> teammates;                    ///< the other robots now
  std::vector<PlacedGrid> teammate_maps;  ///< their frontiers are explored: their maps fill our unknown
  const SearchArea* area = nullptr;     ///< the operator's search area, if any
};

/** @brief What a planning run found. */
struct Exploration {
  FrontierPlan plan;
  /// what the planner took as explored (for rviz: autonomy/searched), when anything but the grid
  std::optional<GridMap> explored;
  bool new_goal = false;          ///< a goal a metre or more from the last new goal
  bool search_restarted = false;  ///< all the reachable map was looked at: the search starts over
  std::size_t looked_cells = 0;   ///< the cameras' coverage, before a restart
  std::size_t free_cells = 0;     ///< of the grid, counted only when a restart was judged (else 0)
};

/**
 * The motion planner thread's work without ROS (paper Fig. 7): the frontier planner on the map,
 * with what the map does not show stamped in (found victims as discs, depth obstacles below the
 * lasers: a path through either ends with the guard holding the robot in front of it, again and
 * again, as costmap_2d's obstacle layer knows), where the teammates are and have been, where the
 * victim cameras have not looked (SearchCoverage), and the search's restart once all of it was
 * looked at (a victim the detectors missed once may be found the next time).
 *
 * plan() runs on one thread; goalFailed() and goalViewed() may come from another (the cycle)
 * while it runs: they are queued and applied at the next plan, so a cycle never waits for a plan.
 */
class ExplorationPlanner {
 public:
  explicit ExplorationPlanner(const ExplorationParams& params = {});

  Exploration plan(const GridMap& grid, const ExplorationInput& in);
  /** @brief The robot could not get to `goal` (grid frame) at `time` [s]: blacklisted. Thread-safe. */
  void goalFailed(const Pose2D& goal, double time);
  /** @brief The robot looked into a pocket from `view` (grid frame). Thread-safe. */
  void goalViewed(const Pose2D& view);
  /** @brief Pockets looked into, as of the last plan. */
  std::size_t looks() const { return planner_.looks(); }
  const std::vector<Pose2D>& teammateTrail() const { return teammate_trail_; }

 private:
  void applyFeedback();

  ExplorationParams params_;
  FrontierPlanner planner_;
  std::unique_ptr<SearchCoverage> coverage_;
  std::vector<Pose2D> teammate_trail_;
  std::optional<Pose2D> last_goal_;

  std::mutex feedback_mutex_;
  struct Feedback {
    Pose2D pose;
    double time;
    bool failed;  ///< else viewed
  };
  std::vector<Feedback> feedback_;  ///< under feedback_mutex_
};

}  // namespace rugbot_autonomy

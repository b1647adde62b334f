// SPDX-License-Identifier: BSD-3-Clause
#include "rugbot_autonomy/exploration_planner.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "rugbot_autonomy/shared_map.h"

namespace rugbot_autonomy {

void ExplorationParams::validate() const {
  planner.validate();
  if (search) coverage.validate();
  if (!(victim_radius >= 0.0)) throw std::invalid_argument("guard/victim_radius must be >= 0 m");
  if (!(teammate_spacing > 0.0)) throw std::invalid_argument("the teammates' trail spacing must be > 0 m");
}

ExplorationPlanner::ExplorationPlanner(const ExplorationParams& params) : params_(params), planner_(params.planner) {
  params_.coverage.occupied_threshold = params_.planner.occupied_threshold;
  params_.validate();
  if (params_.search) coverage_ = std::make_unique<SearchCoverage>(params_.coverage);
}

void ExplorationPlanner::goalFailed(const Pose2D& goal, double time) {
  std::lock_guard<std::mutex> lock(feedback_mutex_);
  feedback_.push_back({goal, time, true});
}

void ExplorationPlanner::goalViewed(const Pose2D& view) {
  std::lock_guard<std::mutex> lock(feedback_mutex_);
  feedback_.push_back({view, 0.0, false});
}

void ExplorationPlanner::applyFeedback() {
  std::vector<Feedback> feedback;
  {
    std::lock_guard<std::mutex> lock(feedback_mutex_);
    feedback.swap(feedback_);
  }
  for (const Feedback& f : feedback) {
    if (f.failed) planner_.blacklist(f.pose, f.time);
    else planner_.lookedFrom(f.pose);
  }
}

Exploration ExplorationPlanner::plan(const GridMap& map, const ExplorationInput& in) {
  applyFeedback();
  Exploration out;
  // The cameras look over a lying victim (0.25 m high, the thermal camera 0.30 m up): they see
  // the map as the lasers made it, before the victims are stamped in. Seen through the stamped
  // map, the floor behind a victim was never looked at, and the robot kept going back.
  if (coverage_) {
    for (const Pose2D& v : in.views) coverage_->look(map, v);
    coverage_->look(map, in.robot);
  }
  GridMap grid = map;
  for (const auto& v : in.victims) fillDisc(&grid, v.x, v.y, params_.victim_radius, 100);
  for (const auto& b : in.below) fillDisc(&grid, b.x, b.y, 0.0, 100);
  // Where the teammates are and have been: what they drove past is explored already.
  for (const Pose2D& m : in.teammates) {
    const bool known = std::any_of(teammate_trail_.begin(), teammate_trail_.end(), [&](const Pose2D& t) {
      return std::hypot(t.x - m.x, t.y - m.y) < params_.teammate_spacing;
    });
    if (!known) teammate_trail_.push_back(m);
  }
  // What the planner takes as explored: the map, its unknown filled from the teammates' maps,
  // with the free cells the cameras have not looked at unknown.
  if (!in.teammate_maps.empty() || coverage_) {
    GridMap known = grid;
    for (const PlacedGrid& t : in.teammate_maps) fillUnknownFrom(t.grid, t.pose, &known);
    if (coverage_) known = coverage_->mask(grid, known);
    out.explored = std::move(known);
  }
  out.plan = planner_.plan(grid, in.robot, in.time, teammate_trail_, out.explored ? &*out.explored : nullptr,
                           in.area);
  if (out.plan.found &&
      (!last_goal_ || std::hypot(out.plan.goal.x - last_goal_->x, out.plan.goal.y - last_goal_->y) > 1.0)) {
    out.new_goal = true;
    last_goal_ = out.plan.goal;
  }
  out.looked_cells = coverage_ ? coverage_->cells() : 0;
  if (out.plan.found || !coverage_ || out.plan.frontiers > 0) return out;
  // Nothing left to explore: the free cells are counted only now, to judge a restart.
  out.free_cells = static_cast<std::size_t>(std::count_if(
      grid.cells.begin(), grid.cells.end(), [&](int8_t c) { return c >= 0 && c < params_.planner.occupied_threshold; }));
  if (out.free_cells > 0 && out.looked_cells >= out.free_cells / 2) {
    // All looked at: a victim the detectors missed once (a still body, a view cut short) may be
    // found the next time. (Not on a map just begun, whose few cells have no reachable frontier.)
    coverage_->clear();
    planner_.forgetLooks();
    out.search_restarted = true;
  }
  return out;
}

}  // namespace rugbot_autonomy

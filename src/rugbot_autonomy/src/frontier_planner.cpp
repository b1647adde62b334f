// SPDX-License-Identifier: BSD-3-Clause
#include "rugbot_autonomy/frontier_planner.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <queue>
#include <stdexcept>
#include <utility>

namespace rugbot_autonomy {

void FrontierPlannerParams::validate() const {
  if (!(occupied_threshold > 0 && occupied_threshold <= 100 && inscribed_radius >= 0.0 &&
        inflation_radius >= inscribed_radius && inflation_cost >= 0.0 && escape_radius >= 0.0 &&
        min_frontier_cells >= 1 && min_goal_distance >= 0.0 && blacklist_radius >= 0.0 && blacklist_time >= 0.0 &&
        teammate_radius > 0.0 && teammate_cost >= 0.0 && outside_area_cost >= 0.0 && turn_cost >= 0.0 &&
        turn_clearance >= 0.0))
    throw std::invalid_argument(
        "planner: occupied_threshold in (0, 100], inflation_radius >= inscribed_radius >= 0, "
        "min_frontier_cells >= 1, teammate_radius > 0, the other values >= 0");
}

FrontierPlanner::FrontierPlanner(const FrontierPlannerParams& params) : params_(params) { params_.validate(); }

std::size_t FrontierPlanner::blacklisted(double time) const {
  std::size_t n = 0;
  for (const Failed& f : blacklist_) n += expired(f, time) ? 0 : 1;
  return n;
}

bool FrontierPlanner::isBlacklisted(double x, double y, double time) const {
  for (const Failed& f : blacklist_)
    if (!expired(f, time) && std::hypot(f.goal.x - x, f.goal.y - y) < params_.blacklist_radius) return true;
  return false;
}

namespace {
constexpr int kDi[8] = {1, -1, 0, 0, 1, 1, -1, -1};
constexpr int kDj[8] = {0, 0, 1, -1, 1, -1, 1, -1};
}  // namespace

FrontierPlan FrontierPlanner::plan(const GridMap& g, const Pose2D& robot, double time,
                                   const std::vector<Pose2D>& teammates, const GridMap* explored,
                                   const SearchArea* area) const {
  const double robot_x = robot.x, robot_y = robot.y;
  FrontierPlan result;
  if (g.width <= 0 || g.height <= 0 || g.cells.size() != static_cast<std::size_t>(g.width) * g.height ||
      !(g.resolution > 0.0))
    return result;
  if (explored && (explored->width != g.width || explored->height != g.height ||
                   explored->cells.size() != g.cells.size() || explored->resolution != g.resolution ||
                   explored->origin_x != g.origin_x || explored->origin_y != g.origin_y))
    throw std::invalid_argument("planner: the team's map is not in the grid's cells");
  const GridMap& known = explored ? *explored : g;
  int si = 0, sj = 0;
  g.cellOf(robot_x, robot_y, &si, &sj);
  if (!g.contains(si, sj)) return result;

  const std::vector<float> dist =
      chamferDistance(g, [&](std::size_t k) { return g.cells[k] >= params_.occupied_threshold; });
  const double res = g.resolution;
  const std::size_t n = g.cells.size();
  // Cost per metre of entering a cell; infinity where the robot cannot go.
  auto cellCost = [&](int i, int j) {
    const std::size_t k = static_cast<std::size_t>(g.index(i, j));
    const int8_t c = g.cells[k];
    if (c < 0 || c >= params_.occupied_threshold) return std::numeric_limits<double>::infinity();
    const double d = dist[k] * res;
    if (d < params_.inscribed_radius) {
      double cx, cy;
      g.centreOf(i, j, &cx, &cy);
      if (std::hypot(cx - robot_x, cy - robot_y) > params_.escape_radius)
        return std::numeric_limits<double>::infinity();
      return 1.0 + params_.inflation_cost * 4.0;  // getting out of a tight spot, not a way to go
    }
    if (d >= params_.inflation_radius || params_.inflation_radius <= params_.inscribed_radius) return 1.0;
    const double t = (params_.inflation_radius - d) / (params_.inflation_radius - params_.inscribed_radius);
    return 1.0 + params_.inflation_cost * t;
  };

  std::vector<double> cost(n, std::numeric_limits<double>::infinity());
  std::vector<int> parent(n, -1);
  using Item = std::pair<double, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> open;
  const int start = g.index(si, sj);
  cost[static_cast<std::size_t>(start)] = 0.0;
  open.push({0.0, start});
  while (!open.empty()) {
    const auto [c, k] = open.top();
    open.pop();
    if (c > cost[static_cast<std::size_t>(k)]) continue;
    const int i = k % g.width, j = k / g.width;
    for (int m = 0; m < 8; ++m) {
      const int ni = i + kDi[m], nj = j + kDj[m];
      if (!g.contains(ni, nj)) continue;
      const double step = cellCost(ni, nj);
      if (!std::isfinite(step)) continue;
      const double nc = c + step * res * (m < 4 ? 1.0 : M_SQRT2);
      const std::size_t nk = static_cast<std::size_t>(g.index(ni, nj));
      if (nc < cost[nk]) {
        cost[nk] = nc;
        parent[nk] = k;
        open.push({nc, static_cast<int>(nk)});
      }
    }
  }

  // Reached frontier cells, clustered 8-connected; each cluster's goal is its cheapest cell.
  auto isFrontier = [&](int i, int j) {
    if (!std::isfinite(cost[static_cast<std::size_t>(g.index(i, j))])) return false;
    for (int m = 0; m < 4; ++m)
      if (g.contains(i + kDi[m], j + kDj[m]) && known.at(i + kDi[m], j + kDj[m]) < 0) return true;
    return false;
  };
  std::vector<char> seen(n, 0);
  int best_goal = -1;
  double best_cost = std::numeric_limits<double>::infinity();
  std::size_t best_size = 0;
  // Where the robot can turn round: this far from obstacles and from what is not explored.
  std::vector<float> room;
  if (params_.turn_clearance > 0.0)
    room = chamferDistance(
        g, [&](std::size_t k) { return g.cells[k] >= params_.occupied_threshold || known.cells[k] < 0; });
  std::vector<int> stack;
  for (int j = 0; j < g.height; ++j)
    for (int i = 0; i < g.width; ++i) {
      const std::size_t k0 = static_cast<std::size_t>(g.index(i, j));
      if (seen[k0] || !isFrontier(i, j)) continue;
      std::size_t size = 0;
      int goal = -1;
      stack.assign(1, static_cast<int>(k0));
      seen[k0] = 1;
      while (!stack.empty()) {
        const int k = stack.back();
        stack.pop_back();
        ++size;
        const int ci = k % g.width, cj = k / g.width;
        // The cheapest cell beyond the robot's blind spot: a frontier that reaches up to the robot
        // (an unsearched room it stands at the edge of) is still a goal, farther in.
        double cx, cy;
        g.centreOf(ci, cj, &cx, &cy);
        if (std::hypot(cx - robot_x, cy - robot_y) >= params_.min_goal_distance &&
            (goal < 0 || cost[static_cast<std::size_t>(k)] < cost[static_cast<std::size_t>(goal)]))
          goal = k;
        for (int m = 0; m < 8; ++m) {
          const int ni = ci + kDi[m], nj = cj + kDj[m];
          if (!g.contains(ni, nj)) continue;
          const std::size_t nk = static_cast<std::size_t>(g.index(ni, nj));
          if (!seen[nk] && isFrontier(ni, nj)) seen[nk] = 1, stack.push_back(static_cast<int>(nk));
        }
      }
      if (static_cast<int>(size) < params_.min_frontier_cells || goal < 0) continue;
      ++result.frontiers;
      if (!room.empty()) {
        // Looked at from the last cell on the way there where the robot can still turn round,
        // reached facing it; standing there already, it has looked from here.
        int view = -1;
        for (int k = goal; k >= 0 && view < 0; k = parent[static_cast<std::size_t>(k)])
          if (room[static_cast<std::size_t>(k)] * res >= params_.turn_clearance) view = k;
        if (view >= 0) {
          double vx, vy;
          g.centreOf(view % g.width, view / g.width, &vx, &vy);
          if (std::hypot(vx - robot_x, vy - robot_y) < params_.min_goal_distance) continue;
          goal = view;
        }
      }
      double gx, gy;
      g.centreOf(goal % g.width, goal / g.width, &gx, &gy);
      if (isBlacklisted(gx, gy, time)) {
        ++result.blacklisted;
        continue;
      }
      double c = cost[static_cast<std::size_t>(goal)], nearest = params_.teammate_radius;
      for (const Pose2D& mate : teammates) nearest = std::min(nearest, std::hypot(gx - mate.x, gy - mate.y));
      c += params_.teammate_cost * (1.0 - nearest / params_.teammate_radius);
      if (area && !area->contains(gx, gy)) c += params_.outside_area_cost;
      if (std::isfinite(robot.yaw) && params_.turn_cost > 0.0) {
        // The turn onto the path: towards its first cell half a metre out (the goal if nearer).
        int first = goal;
        for (int k = goal; k >= 0; k = parent[static_cast<std::size_t>(k)]) {
          double px, py;
          g.centreOf(k % g.width, k / g.width, &px, &py);
          if (std::hypot(px - robot_x, py - robot_y) < 0.5) break;
          first = k;
        }
        double fx, fy;
        g.centreOf(first % g.width, first / g.width, &fx, &fy);
        c += params_.turn_cost * std::abs(normalizeAngle(std::atan2(fy - robot_y, fx - robot_x) - robot.yaw));
      }
      if (c < best_cost - 1e-9 || (std::abs(c - best_cost) <= 1e-9 && size > best_size))
        best_cost = c, best_goal = goal, best_size = size;
    }
  if (best_goal < 0) return result;

  result.found = true;
  result.cost = best_cost;
  for (int k = best_goal; k >= 0; k = parent[static_cast<std::size_t>(k)]) {
    Pose2D p;
    g.centreOf(k % g.width, k / g.width, &p.x, &p.y);
    result.path.push_back(p);
  }
  std::reverse(result.path.begin(), result.path.end());
  result.goal = result.path.back();
  return result;
}

}  // namespace rugbot_autonomy

// SPDX-License-Identifier: BSD-3-Clause
#include "rugbot_autonomy/frontier_planner.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <queue>
#include <stdexcept>
#include <utility>

#include "rugbot_common/grid_line.h"

namespace rugbot_autonomy {

void FrontierPlannerParams::validate() const {
  if (!(occupied_threshold > 0 && occupied_threshold <= 100 && inscribed_radius >= 0.0 &&
        inflation_radius >= inscribed_radius && inflation_cost >= 0.0 && escape_radius >= 0.0 &&
        min_frontier_cells >= 1 && min_goal_distance >= 0.0 && blacklist_radius >= 0.0 && blacklist_time >= 0.0 &&
        teammate_radius > 0.0 && teammate_cost >= 0.0 && outside_area_cost >= 0.0 && turn_cost >= 0.0 &&
        turn_clearance >= 0.0 && view_range >= 0.0))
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

/** @brief Where to look into a frontier no path reaches from: a reached cell, and the heading. */
struct ViewGoal {
  int cell = -1;       ///< -1: no reached cell sees it
  std::size_t size = 0;
  double face = 0.0;
};

/**
 * The frontiers of mapped floor beside unmapped cells that no path reaches (a pocket narrower
 * than the body, whose mouth the lasers saw a little way into), deeper than a body's width
 * beyond the reached cells, each with the cheapest reached cell, with room to turn, that sees one
 * of its cells within view_range over mapped floor.
 */
std::vector<ViewGoal> unreachableViews(const GridMap& g, const GridMap& known, const std::vector<double>& cost,
                                       const FrontierPlannerParams& p, const std::vector<Pose2D>& looked_from) {
  auto isFloor = [&](int i, int j) {
    const int8_t c = g.at(i, j);
    return c >= 0 && c < p.occupied_threshold;
  };
  auto unmapped = [&](int i, int j) { return g.at(i, j) < 0 && known.at(i, j) < 0; };
  auto isFrontier = [&](int i, int j) {
    if (std::isfinite(cost[static_cast<std::size_t>(g.index(i, j))]) || !isFloor(i, j)) return false;
    for (int m = 0; m < 4; ++m)
      if (g.contains(i + kDi[m], j + kDj[m]) && unmapped(i + kDi[m], j + kDj[m])) return true;
    return false;
  };
  const int reach = static_cast<int>(std::ceil(p.view_range / g.resolution));
  const std::vector<float> depth =
      chamferDistance(g, [&](std::size_t k) { return std::isfinite(cost[k]); });  // [cells] from reached ones
  // Room to turn round is room from walls and from what may hide one: the search's unlooked-at
  // floor (unexplored for the view rule) hides none, and near a pocket there is little else.
  std::vector<float> room;
  if (p.turn_clearance > 0.0)
    room = chamferDistance(g, [&](std::size_t k) { return g.cells[k] < 0 || g.cells[k] >= p.occupied_threshold; });
  std::vector<ViewGoal> views;
  std::vector<int> candidates;
  forEachCluster(g, isFrontier, [&](const std::vector<int>& cluster) {
    if (static_cast<int>(cluster.size()) < p.min_frontier_cells) return;
    // Within a body's width of where the robot can go, such a frontier is a hole in the map of
    // a wall beside the floor (seen at a slant, 0.35-0.5 m from the nearest reached cell in
    // the missions' maps); a pocket's frontier lies deeper (0.9-1.4 m).
    const bool deep = std::any_of(cluster.begin(), cluster.end(), [&](int k) {
      return depth[static_cast<std::size_t>(k)] * g.resolution >= 2.0 * p.inscribed_radius;
    });
    if (!deep) return;
    int lo_i = g.width, hi_i = -1, lo_j = g.height, hi_j = -1;
    for (int k : cluster) {
      const int ci = k % g.width, cj = k / g.width;
      lo_i = std::min(lo_i, ci), hi_i = std::max(hi_i, ci), lo_j = std::min(lo_j, cj), hi_j = std::max(hi_j, cj);
    }
    // A few of its cells, spread over it, are enough to try the sight lines to: whether cell
    // (vi, vj) sees the cluster, and which way.
    const std::size_t stride = std::max<std::size_t>(1, cluster.size() / 8);
    auto sees = [&](int vi, int vj, double* face) {
      for (std::size_t t = 0; t < cluster.size(); t += stride) {
        const int ti = cluster[t] % g.width, tj = cluster[t] / g.width;
        if (std::hypot(ti - vi, tj - vj) > reach) continue;
        if (!rugbot_common::forEachCellOnLine(vi, vj, ti, tj, [&](int a, int b) { return isFloor(a, b); })) continue;
        *face = std::atan2(tj - vj, ti - vi);
        return true;
      }
      return false;
    };
    // Looked into already from one of the places the robot looked from.
    for (const Pose2D& v : looked_from) {
      int vi, vj;
      double face;
      g.cellOf(v.x, v.y, &vi, &vj);
      if (g.contains(vi, vj) && sees(vi, vj, &face)) return;
    }
    // Reached cells in range of the cluster, cheapest first; the first that sees it wins.
    candidates.clear();
    for (int cj = std::max(0, lo_j - reach); cj <= std::min(g.height - 1, hi_j + reach); ++cj)
      for (int ci = std::max(0, lo_i - reach); ci <= std::min(g.width - 1, hi_i + reach); ++ci) {
        const std::size_t k = static_cast<std::size_t>(g.index(ci, cj));
        if (std::isfinite(cost[k]) && (room.empty() || room[k] * g.resolution >= p.turn_clearance))
          candidates.push_back(static_cast<int>(k));
      }
    std::sort(candidates.begin(), candidates.end(), [&](int a, int b) {
      return cost[static_cast<std::size_t>(a)] < cost[static_cast<std::size_t>(b)];
    });
    ViewGoal view;
    view.size = cluster.size();
    for (std::size_t c = 0; c < candidates.size() && view.cell < 0; ++c)
      if (sees(candidates[c] % g.width, candidates[c] / g.width, &view.face)) view.cell = candidates[c];
    views.push_back(view);
  });
  return views;
}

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
  int best_goal = -1;
  double best_cost = std::numeric_limits<double>::infinity();
  std::size_t best_size = 0;
  // Where the robot can turn round: this far from obstacles and from what is not explored.
  std::vector<float> room;
  if (params_.turn_clearance > 0.0)
    room = chamferDistance(
        g, [&](std::size_t k) { return g.cells[k] >= params_.occupied_threshold || known.cells[k] < 0; });
  std::optional<double> best_face;
  // A goal's cost: the way there, plus what makes it less wanted; the cheapest wins.
  auto consider = [&](int goal, std::size_t size, std::optional<double> face) {
    double gx, gy;
    g.centreOf(goal % g.width, goal / g.width, &gx, &gy);
    if (isBlacklisted(gx, gy, time)) {
      ++result.blacklisted;
      return;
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
      best_cost = c, best_goal = goal, best_size = size, best_face = face;
  };
  forEachCluster(g, isFrontier, [&](const std::vector<int>& cluster) {
    // The cheapest cell beyond the robot's blind spot: a frontier that reaches up to the robot
    // (an unsearched room it stands at the edge of) is still a goal, farther in.
    int goal = -1;
    for (int k : cluster) {
      double cx, cy;
      g.centreOf(k % g.width, k / g.width, &cx, &cy);
      if (std::hypot(cx - robot_x, cy - robot_y) >= params_.min_goal_distance &&
          (goal < 0 || cost[static_cast<std::size_t>(k)] < cost[static_cast<std::size_t>(goal)]))
        goal = k;
    }
    const std::size_t size = cluster.size();
    if (static_cast<int>(size) < params_.min_frontier_cells || goal < 0) return;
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
        if (std::hypot(vx - robot_x, vy - robot_y) < params_.min_goal_distance) return;
        goal = view;
      }
    }
    consider(goal, size, std::nullopt);
  });
  if (params_.view_range > 0.0)
    for (const ViewGoal& v : unreachableViews(g, known, cost, params_, looked_from_)) {
      // One that nothing reached sees is no frontier to the robot, as before view_range: were
      // it counted, the search would never start over (in a mission, for the last 400 s). One
      // whose view cell is where the robot stands is a goal too, to turn and face it: the run
      // that got there may have ended before its turn (yielding near the pocket's walls), and
      // a pocket counts as looked into only once faced (lookedFrom).
      if (v.cell < 0) continue;
      ++result.frontiers;
      consider(v.cell, v.size, v.face);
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
  result.face = best_face;
  return result;
}

}  // namespace rugbot_autonomy

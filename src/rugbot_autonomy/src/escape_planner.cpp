// SPDX-License-Identifier: BSD-3-Clause
#include "rugbot_autonomy/escape_planner.h"

#include <cmath>
#include <queue>
#include <stdexcept>
#include <unordered_set>

namespace rugbot_autonomy {

void EscapeParams::validate() const {
  if (!(speed > 0.0 && turn_rate > 0.0 && duration > 0.0 && cycle > 0.0 && reach > 0.0 && max_poses > 0 && cell > 0.0 &&
        yaw_cell > 0.0))
    throw std::invalid_argument("escape: speed, turn_rate, duration, cycle, reach, max_poses, cell, yaw_cell must be > 0");
}

EscapePlanner::EscapePlanner(const EscapeParams& params, const TrackGeometry& geometry)
    : params_(params), geometry_(geometry) {
  params_.validate();
  // Forward and back at two speeds, and on the spot; straight, or turning either way at three rates.
  for (double v : {-params_.speed, -0.5 * params_.speed, 0.0, 0.5 * params_.speed, params_.speed})
    for (double w : {0.0, 1.0, -1.0, 0.5, -0.5, 0.25, -0.25})
      if (v != 0.0 || w != 0.0) arcs_.emplace_back(v, w * params_.turn_rate);
}

std::vector<EscapePlanner::Arc> EscapePlanner::plan(const Pose2D& start, const Safe& safe, const Clearance& clearance,
                                                    const Goal& goal) const {
  const EscapeParams& p = params_;
  if (goal(start)) return {};
  auto key = [&](const Pose2D& q) {
    const long long ix = std::llround((q.x - start.x) / p.cell), iy = std::llround((q.y - start.y) / p.cell);
    const long long iyaw = std::llround(normalizeAngle(q.yaw - start.yaw) / p.yaw_cell);
    return (ix & 0xfffff) | (iy & 0xfffff) << 20 | (iyaw & 0xfffff) << 40;
  };
  struct Node {
    Pose2D pose;
    int parent, arc, depth;
    double clearance;
  };
  std::vector<Node> nodes{{start, -1, -1, 0, clearance(start)}};
  // The roomiest pose first, the shallower of equals: into the open by the fewest arcs.
  auto roomier = [&](int a, int b) {
    return nodes[a].clearance != nodes[b].clearance ? nodes[a].clearance < nodes[b].clearance : nodes[a].depth > nodes[b].depth;
  };
  std::priority_queue<int, std::vector<int>, decltype(roomier)> open(roomier);
  open.push(0);
  std::unordered_set<long long> seen{key(start)};
  for (int expanded = 0; !open.empty() && expanded < p.max_poses; ++expanded) {
    const int k = open.top();
    open.pop();
    const Pose2D from = nodes[k].pose;
    if (k > 0 && goal(from)) {  // checked when expanded, not when found: the roomiest is likeliest
      std::vector<Arc> out(static_cast<std::size_t>(nodes[k].depth));
      for (int i = k; nodes[i].parent >= 0; i = nodes[i].parent) {
        const auto [av, aw] = arcs_[static_cast<std::size_t>(nodes[i].arc)];
        out[static_cast<std::size_t>(nodes[i].depth - 1)] = Arc{geometry_.command(av, aw), p.duration};
      }
      return out;
    }
    for (std::size_t a = 0; a < arcs_.size(); ++a) {
      const auto [v, w] = arcs_[a];
      const Pose2D to = compose(from, alongArc(v, w, p.duration));
      if (std::hypot(to.x - start.x, to.y - start.y) > p.reach) continue;
      const long long id = key(to);
      if (seen.count(id)) continue;
      // The guard checks the command afresh every cycle, each time its horizon ahead: the arc
      // must pass from each cycle's pose along it, not only from where it begins.
      const TrackCommand cmd = geometry_.command(v, w);
      bool clear = true;
      for (double t = 0.0; clear && t < p.duration - 1e-9; t += p.cycle) clear = safe(cmd, compose(from, alongArc(v, w, t)));
      if (!clear) continue;
      seen.insert(id);
      nodes.push_back(Node{to, k, static_cast<int>(a), nodes[k].depth + 1, clearance(to)});
      open.push(static_cast<int>(nodes.size()) - 1);
    }
  }
  return {};
}

}  // namespace rugbot_autonomy

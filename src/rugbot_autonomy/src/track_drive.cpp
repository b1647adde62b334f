// SPDX-License-Identifier: BSD-3-Clause
#include "rugbot_autonomy/track_drive.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace rugbot_autonomy {

bool turnTowards(const TrackGeometry& g, const Pose2D& pose, double target_yaw, double max_rate,
                 double min_rate, double tolerance, TrackCommand* cmd) {
  const double err = normalizeAngle(target_yaw - pose.yaw);
  if (std::abs(err) <= tolerance) {
    *cmd = TrackCommand{};
    return true;
  }
  const double rate = std::clamp(2.0 * std::abs(err), min_rate, max_rate);
  *cmd = g.command(0.0, std::copysign(rate, err));
  return false;
}

namespace {
/** @brief Calls f(x, y) with each measured return of the scan in base_link (the laser at `mount`). */
template <typename F>
void forEachReturn(const rugbot_perception::LaserScan& scan, const Pose2D& mount, F f) {
  const double c = std::cos(mount.yaw), s = std::sin(mount.yaw);
  for (std::size_t i = 0; i < scan.ranges.size(); ++i) {
    const float d = scan.distance(i);
    if (std::isnan(d) || std::isinf(d)) continue;
    const double a = scan.angle_min + scan.angle_increment * static_cast<double>(i);
    const double lx = d * std::cos(a), ly = d * std::sin(a);
    f(mount.x + c * lx - s * ly, mount.y + s * lx + c * ly);
  }
}
}  // namespace

bool turnInPlaceClear(const rugbot_perception::LaserScan& scan, const Pose2D& mount, double radius) {
  bool clear = true;
  forEachReturn(scan, mount, [&](double x, double y) { clear = clear && x * x + y * y >= radius * radius; });
  return clear;
}

double clearAhead(const rugbot_perception::LaserScan& scan, const Pose2D& mount, double half_width) {
  double nearest = std::numeric_limits<double>::infinity();
  forEachReturn(scan, mount, [&](double x, double y) {
    if (x > 0.0 && std::abs(y) < half_width) nearest = std::min(nearest, x);
  });
  return nearest;
}

bool PathFollower::reached(const Pose2D& pose, double tolerance) const {
  return !path_.empty() && std::hypot(path_.back().x - pose.x, path_.back().y - pose.y) <= tolerance;
}

void PathFollower::advance(const Pose2D& pose) {
  // Over a short window only, so a path that doubles back is not cut.
  std::size_t best = index_;
  double best_d = std::hypot(path_[index_].x - pose.x, path_[index_].y - pose.y);
  for (std::size_t i = index_ + 1; i < path_.size() && i < index_ + 40; ++i) {
    const double d = std::hypot(path_[i].x - pose.x, path_[i].y - pose.y);
    if (d < best_d) best_d = d, best = i;
  }
  index_ = best;
}

bool PathFollower::carrot(const Pose2D& pose, double lookahead, double* lx, double* ly) {
  if (path_.empty()) return false;
  advance(pose);
  std::size_t c = index_;
  while (c + 1 < path_.size() && std::hypot(path_[c].x - pose.x, path_[c].y - pose.y) < lookahead) ++c;
  toLocal(pose, path_[c].x, path_[c].y, lx, ly);
  return true;
}

TrackCommand PathFollower::command(const TrackGeometry& g, const Pose2D& pose, double lookahead,
                                   double speed, double max_rate) {
  double lx = 0.0, ly = 0.0;
  if (!carrot(pose, lookahead, &lx, &ly)) return TrackCommand{};
  const double d2 = lx * lx + ly * ly;
  if (d2 < 1e-9) return TrackCommand{};
  // A carrot on the wrong side (behind when driving forwards) is turned to in place first.
  if ((speed >= 0.0) != (lx >= 0.0) && std::abs(lx) > std::abs(ly) * 0.2) {
    const double bearing = speed >= 0.0 ? std::atan2(ly, lx) : std::atan2(-ly, -lx);
    return g.command(0.0, std::copysign(max_rate, bearing));
  }
  const double curvature = 2.0 * ly / d2;  // the arc through the robot and the carrot
  double w = speed * curvature;
  if (std::abs(w) > max_rate) {
    // Keep the arc, slow down along it.
    const double v = speed * max_rate / std::abs(w);
    return g.command(v, std::copysign(max_rate, w));
  }
  return g.command(speed, w);
}

TrackCommand PathFollower::retrace(const TrackGeometry& g, const Pose2D& pose, double speed, double max_rate) {
  if (path_.empty()) return TrackCommand{};
  advance(pose);
  // The pose on the path nearest the robot, between the nearest point and the next: its heading
  // is the one to have, and the offset from its line is steered out. Reversing, an offset to the
  // left of the path is undone by heading a little to the left of the path's heading (the body
  // moves backwards, away from the left).
  constexpr double kHeadingGain = 2.0;     // [1/s]
  constexpr double kOffsetGain = 2.0;      // [rad/m]
  constexpr double kMaxCorrection = 0.35;  // [rad]
  constexpr double kTurnOnly = 0.6;        // [rad] this far off the heading it only turns
  Pose2D target = path_[index_];
  double turn_per_m = 0.0;  // the path's change of heading per metre, onwards
  if (index_ + 1 < path_.size()) {
    const Pose2D& next = path_[index_ + 1];
    const double dx = next.x - target.x, dy = next.y - target.y, len2 = dx * dx + dy * dy;
    if (len2 > 1e-12) {
      const double t = std::clamp(((pose.x - target.x) * dx + (pose.y - target.y) * dy) / len2, 0.0, 1.0);
      const double dyaw = normalizeAngle(next.yaw - target.yaw);
      target = Pose2D{target.x + t * dx, target.y + t * dy, normalizeAngle(target.yaw + t * dyaw)};
      turn_per_m = dyaw / std::sqrt(len2);
    }
  }
  double ox, oy;
  toLocal(target, pose.x, pose.y, &ox, &oy);
  const double wanted = target.yaw + std::clamp(kOffsetGain * oy, -kMaxCorrection, kMaxCorrection);
  const double err = normalizeAngle(wanted - pose.yaw);
  // Off the heading, turn more than move, so the body does not sweep new ground: the way in may
  // have had a turn on the spot.
  const double v = -speed * std::max(0.0, 1.0 - std::abs(err) / kTurnOnly);
  const double w = std::clamp(kHeadingGain * err + turn_per_m * std::abs(v), -max_rate, max_rate);
  return g.command(v, w);
}

}  // namespace rugbot_autonomy

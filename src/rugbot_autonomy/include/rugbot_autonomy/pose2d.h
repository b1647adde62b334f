// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <cmath>
#include <cstddef>
#include <deque>

namespace rugbot_autonomy {

/** @brief A planar pose [m, m, rad]. */
struct Pose2D {
  double x = 0.0;
  double y = 0.0;
  double yaw = 0.0;
};

/** @brief `a` wrapped into (-pi, pi]. */
inline double normalizeAngle(double a) {
  a = std::remainder(a, 2.0 * M_PI);
  return a <= -M_PI ? a + 2.0 * M_PI : a;
}

/** @brief The point (x, y), given in the frame of `p`'s parent, in the frame of `p`. */
inline void toLocal(const Pose2D& p, double x, double y, double* lx, double* ly) {
  const double dx = x - p.x, dy = y - p.y, c = std::cos(p.yaw), s = std::sin(p.yaw);
  *lx = c * dx + s * dy;
  *ly = -s * dx + c * dy;
}

/** @brief The body's pose after `t` [s] on the arc (v [m/s], w [rad/s]), relative to its start. */
inline Pose2D alongArc(double v, double w, double t) {
  const double yaw = w * t;
  if (std::abs(w) < 1e-6) return Pose2D{v * t, 0.0, yaw};
  return Pose2D{v / w * std::sin(yaw), v / w * (1.0 - std::cos(yaw)), yaw};
}

/** @brief `local`, a pose relative to `base`, in `base`'s parent frame. */
inline Pose2D compose(const Pose2D& base, const Pose2D& local) {
  const double c = std::cos(base.yaw), s = std::sin(base.yaw);
  return Pose2D{base.x + c * local.x - s * local.y, base.y + s * local.x + c * local.y, normalizeAngle(base.yaw + local.yaw)};
}

/** @brief The inverse of the transform `t` (a pose in its parent): compose(inverse(t), compose(t, p)) == p. */
inline Pose2D inverse(const Pose2D& t) {
  const double c = std::cos(t.yaw), s = std::sin(t.yaw);
  return Pose2D{-(c * t.x + s * t.y), s * t.x - c * t.y, normalizeAngle(-t.yaw)};
}

/**
 * The way the robot came: its odometry positions, one every `spacing` metres, newest last, at most
 * `length` metres of them. Back Off reverses along it, into space the robot has just driven through.
 */
class Trail {
 public:
  explicit Trail(double spacing = 0.05, double length = 3.0) : spacing_(spacing), length_(length) {}

  void add(const Pose2D& p) {
    // Backing along the trail retraces it: the way the robot came gets shorter.
    const std::size_t n = points_.size();
    if (n >= 2 && std::hypot(p.x - points_[n - 2].x, p.y - points_[n - 2].y) < spacing_) {
      points_.pop_back();
      return;
    }
    if (!points_.empty() && std::hypot(p.x - points_.back().x, p.y - points_.back().y) < spacing_) return;
    points_.push_back(p);
    while (points_.size() > 1 && static_cast<double>(points_.size() - 1) * spacing_ > length_) points_.pop_front();
  }
  void clear() { points_.clear(); }
  const std::deque<Pose2D>& points() const { return points_; }
  /** @brief [m] Along the points: how far back the way the robot came is known. */
  double length() const {
    double sum = 0.0;
    for (std::size_t k = 1; k < points_.size(); ++k)
      sum += std::hypot(points_[k].x - points_[k - 1].x, points_[k].y - points_[k - 1].y);
    return sum;
  }

 private:
  double spacing_, length_;
  std::deque<Pose2D> points_;
};

}  // namespace rugbot_autonomy

// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <vector>

#include "rugbot_autonomy/behaviour.h"
#include "rugbot_autonomy/pose2d.h"

namespace rugbot_autonomy {

/** @brief Differential-drive kinematics of the tracks. */
struct TrackGeometry {
  double track_width = 0.42;  ///< [m] between the belts' centre lines (rugbot_driver::TrackDriveParams)
  double sweep_radius = 0.7;  ///< [m] the circle the body's corners sweep turning in place, with margin
  /** @brief Belt speeds for a body speed v [m/s] and turn rate w [rad/s] (counter-clockwise +). */
  TrackCommand command(double v, double w) const {
    TrackCommand c;
    c.left = v - 0.5 * w * track_width;
    c.right = v + 0.5 * w * track_width;
    return c;
  }
  /** @brief The inverse of command(): the body speed [m/s] and turn rate [rad/s] of belt speeds. */
  double speed(const TrackCommand& c) const { return 0.5 * (c.left + c.right); }
  double turnRate(const TrackCommand& c) const { return (c.right - c.left) / track_width; }
};

/**
 * @brief Turns in place towards `target_yaw` [rad]: a proportional turn rate clamped to
 * `max_rate` [rad/s] with a floor of `min_rate` so friction cannot stall it short.
 * @return whether the heading is within `tolerance` [rad] (the command is then zero).
 */
bool turnTowards(const TrackGeometry& g, const Pose2D& pose, double target_yaw, double max_rate,
                 double min_rate, double tolerance, TrackCommand* cmd);

/**
 * @brief Whether the robot can turn in place: no beam of the front scan (laser at `mount` in
 * base_link) ends within `radius` [m] of base_link's origin, where a corner of the body would
 * swing into it. Error beams are ignored; -Inf (too close to measure) blocks.
 */
bool turnInPlaceClear(const rugbot_perception::LaserScan& scan, const Pose2D& mount, double radius);

/**
 * @brief How far ahead the front scan is clear in a strip `half_width` [m] either side of
 * base_link's x axis: the x of the nearest return in it (infinity if none).
 */
double clearAhead(const rugbot_perception::LaserScan& scan, const Pose2D& mount, double half_width);

/**
 * Pure pursuit along a polyline, forwards or backwards: the carrot is the first point at least
 * `lookahead` [m] ahead along the path from the point nearest the robot, and the arc through it
 * sets the turn rate for body speed `speed` [m/s] (negative: reversing).
 */
class PathFollower {
 public:
  void setPath(std::vector<Pose2D> path) {
    path_ = std::move(path);
    index_ = 0;
  }
  const std::vector<Pose2D>& path() const { return path_; }
  /** @brief Whether the robot is within `tolerance` [m] of the last point. */
  bool reached(const Pose2D& pose, double tolerance) const;
  /** @brief The carrot in the robot's frame; false on an empty path. */
  bool carrot(const Pose2D& pose, double lookahead, double* lx, double* ly);
  /** @brief Pursuit command; the turn rate is clamped to `max_rate` [rad/s]. */
  TrackCommand command(const TrackGeometry& g, const Pose2D& pose, double lookahead, double speed,
                       double max_rate);
  /**
   * @brief Reverses through the path's poses, heading included, at `speed` [m/s] (> 0): the
   * body then sweeps again the space it swept driving forwards, which pursuit of the positions
   * alone does not (it cuts corners and swings the body out). The turn rate is clamped to
   * `max_rate` [rad/s].
   */
  TrackCommand retrace(const TrackGeometry& g, const Pose2D& pose, double speed, double max_rate);

 private:
  /** @brief Advances index_ to the point nearest `pose` within a short window. */
  void advance(const Pose2D& pose);
  std::vector<Pose2D> path_;
  std::size_t index_ = 0;  ///< progress: the nearest point never moves backwards along the path
};

}  // namespace rugbot_autonomy

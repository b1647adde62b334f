// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <functional>
#include <vector>

#include "rugbot_autonomy/behaviour.h"
#include "rugbot_autonomy/pose2d.h"
#include "rugbot_autonomy/track_drive.h"

namespace rugbot_autonomy {

struct EscapeParams {
  double speed = 0.2;      ///< [m/s] the fastest arc, forward or back; half of it too
  double turn_rate = 0.3;  ///< [rad/s] the sharpest arc's turn; a half and a quarter of it too
  double duration = 0.3;   ///< [s] each arc is driven this long
  double cycle = 0.1;      ///< [s] the autonomy cycle: the guard checks the arc again from each cycle's pose
  /// [m] the plan keeps within this of its start: the lasers look forward, and what the guard
  /// knows of the ground behind thins out with distance
  double reach = 0.5;
  int max_poses = 120;  ///< poses expanded at most: the search must fit within an autonomy cycle
  double cell = 0.02;   ///< [m] poses this near, and
  double yaw_cell = 0.035;  ///< [rad] this near in heading, count as one
  void validate() const;
};

/**
 * A long tracked robot wedged at a slant against a wall, its tail's corner at the wall and
 * something ahead, can neither turn on the spot (a corner swings into one wall or the other) nor
 * go straight back (the tail closes on the wall): every single motion a behaviour asks for is
 * refused, and it stands for good. The way out is a short sequence of slow arcs, forward and back,
 * each let through by the collision guard from the pose it starts at: square up to the wall, back
 * past parallel so the tail leaves it, then out on a gentle arc. This searches such sequences for a
 * pose where `goal` holds (a turn on the spot is clear), best first, the roomiest pose (farthest
 * from the nearest obstacle) expanded next, on a lattice of poses, so that a search of a hundred
 * poses or so finds it within a cycle.
 */
class EscapePlanner {
 public:
  /** @brief The guard's verdict on driving `cmd` for its horizon from `pose` (odom). */
  using Safe = std::function<bool(const TrackCommand& cmd, const Pose2D& pose)>;
  /** @brief [m] From `pose` to the nearest obstacle. */
  using Clearance = std::function<double(const Pose2D& pose)>;
  using Goal = std::function<bool(const Pose2D& pose)>;
  struct Arc {
    TrackCommand cmd;
    double duration;  ///< [s]
  };

  explicit EscapePlanner(const EscapeParams& params = {}, const TrackGeometry& geometry = {});
  /**
   * @brief The arcs from `start` to a pose where `goal` holds; empty where none is found within
   * `max_poses` and `reach` (or `start` is one already).
   */
  std::vector<Arc> plan(const Pose2D& start, const Safe& safe, const Clearance& clearance, const Goal& goal) const;

 private:
  EscapeParams params_;
  TrackGeometry geometry_;
  std::vector<std::pair<double, double>> arcs_;  ///< (v [m/s], w [rad/s]) tried from each pose
};

}  // namespace rugbot_autonomy

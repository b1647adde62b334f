// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include "rugbot_autonomy/pose2d.h"

namespace rugbot_autonomy {

/**
 * @brief The part of the site an operator gives one robot to search: a box in a frame of the
 * operator's (the world's), and where that frame lies in the frame it is asked in (the robot's
 * map). An operator who supervises several robots splits the site among them, as RoboCup Rescue
 * teams do; a robot that has searched its part goes on into the rest.
 */
struct SearchArea {
  double min_x = 0.0, min_y = 0.0, max_x = 0.0, max_y = 0.0;  ///< [m] in the operator's frame
  Pose2D frame;  ///< the operator's frame in the asking frame

  /** @brief Whether (x, y), in the asking frame, is in the box. */
  bool contains(double x, double y) const {
    double lx, ly;
    toLocal(frame, x, y, &lx, &ly);
    return lx >= min_x && lx <= max_x && ly >= min_y && ly <= max_y;
  }
};

}  // namespace rugbot_autonomy

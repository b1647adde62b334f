// SPDX-License-Identifier: BSD-3-Clause
// rviz markers that show why the robot is about to turn: the Situation's directional severities
// as coloured sectors around the robot.
#pragma once

#include <std_msgs/Header.h>
#include <visualization_msgs/MarkerArray.h>

#include "rugbot_perception/situation.h"

namespace rugbot_perception {

/** @brief A fan on the ground around `x, y` from angle_min to angle_max [rad], radius [m]. */
struct Fan {
  double x = 0.0, y = 0.0;
  double angle_min = 0.0, angle_max = 0.0;
  double radius = 0.7;
};

/** @brief A strip on the ground across the robot at `x`, from y_min to y_max [m]. */
struct Strip {
  double x = 0.0, y_min = 0.0, y_max = 0.0;
};

/** @brief Where the sectors lie in base_link, from the sensors' mounts and the analysers' beams. */
struct SituationLayout {
  Fan obstacle_right, obstacle_front, obstacle_left;  ///< the front laser's sectors
  Strip ditch_right, ditch_front, ditch_left;         ///< where the inclined laser meets the floor
};

/**
 * @brief Obstacle fans, ditch strips (green = 0 to red = 1) and a text naming the set flags.
 * Every marker keeps its id from call to call, so rviz replaces rather than accumulates.
 */
visualization_msgs::MarkerArray situationMarkers(const Situation& situation, const SituationLayout& layout,
                                                 const std_msgs::Header& header);

}  // namespace rugbot_perception

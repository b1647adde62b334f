// SPDX-License-Identifier: BSD-3-Clause
// The autonomy nodelet's parameters, read and checked in one place, and its behaviours loaded.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include <boost/shared_ptr.hpp>
#include <pluginlib/class_loader.hpp>
#include <ros/node_handle.h>

#include "rugbot_autonomy/behaviour.h"
#include "rugbot_autonomy/behaviour_selector.h"
#include "rugbot_autonomy/collision_guard.h"
#include "rugbot_autonomy/executive.h"
#include "rugbot_autonomy/exploration_planner.h"
#include "rugbot_perception/steep_obstacles.h"

namespace rugbot_autonomy {

/** @brief Everything the autonomy nodelet is configured with (config/rugbot.yaml's autonomy part). */
struct AutonomyConfig {
  double rate = 10.0;  ///< [Hz] of the watchdog's cycles when Situations stop coming
  std::string default_behaviour = "obstacle_avoidance";
  std::string odom_frame = "odom", base_frame = "base_link";
  ExecutiveParams executive;
  ExplorationParams exploration;
  CollisionGuardParams guard;
  TrackGeometry geometry;
  std::string depth_cloud;  ///< the guard's depth camera topic, "" for none
  DepthView depth_view;     ///< its field of view; the pose is filled per cloud
  rugbot_perception::SteepObstacleParams steep;
  /// [m] the map's walls within this of the robot are the guard's too (0: off): its reach (1.1 m)
  /// plus what the robot drives between two maps (1 Hz), with room
  double map_wall_radius = 2.5;
  std::vector<std::string> teammate_frames;  ///< other robots' base frames, for the guard and planner
  std::vector<std::string> teammate_maps;    ///< their map topics: frontiers they mapped are explored
  std::vector<double> search_area;  ///< [min_x, min_y, max_x, max_y] in search_area_frame, or empty
  std::string search_area_frame;    ///< default: the map's frame
};

/** @brief The private parameters under `pnh`; std::invalid_argument names a bad one. */
AutonomyConfig readAutonomyConfig(const ros::NodeHandle& pnh);

/**
 * @brief The behaviours listed in `behaviours` ({name, type} each, pluginlib types), each
 * initialised from its own namespace below `pnh`, and the selector over them with
 * `default_name` as its default. std::invalid_argument on a bad list or an unknown type.
 */
std::unique_ptr<BehaviourSelector> loadBehaviours(const ros::NodeHandle& pnh, const std::string& default_name,
                                                  pluginlib::ClassLoader<Behaviour>* loader,
                                                  std::vector<boost::shared_ptr<Behaviour>>* behaviours,
                                                  std::vector<std::string>* names);

}  // namespace rugbot_autonomy

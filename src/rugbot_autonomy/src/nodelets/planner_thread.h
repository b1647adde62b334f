// SPDX-License-Identifier: BSD-3-Clause
// The autonomy's motion planner thread (paper Fig. 7): the ExplorationPlanner on every map.
#pragma once

#include <condition_variable>
#include <functional>
#include <map>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include <nav_msgs/OccupancyGrid.h>
#include <ros/ros.h>
#include <tf2_ros/buffer.h>

#include "rugbot_autonomy/exploration_planner.h"
#include "rugbot_autonomy/plan.h"
#include "autonomy_config.h"

namespace rugbot_autonomy {

/** @brief The cycle's side of a planning run, in the odometry frame, taken under its lock. */
struct CycleSnapshot {
  Pose2D pose;
  std::vector<Pose2D> views;                       ///< camera poses since the last run
  std::vector<rugbot_perception::Point3> victims;  ///< found, not rejected
  std::vector<rugbot_perception::Point3> below;    ///< the guard's depth obstacles
};

/**
 * Plans on the latest `map` (any frame tf places in the odometry frame; maps that come while a
 * plan runs replace each other) on a thread of its own, so a cycle never waits for a plan. Uses
 * the teammates' maps (`teammate_maps`), their base frames and the search area through tf.
 * Publishes `autonomy/plan` (nav_msgs/Path, latched) and `autonomy/searched` (while someone
 * listens). What it needs from the cycle and gives back goes through the hooks, each called on
 * the planner thread.
 */
class PlannerThread {
 public:
  struct Hooks {
    std::function<bool(CycleSnapshot*)> snapshot;  ///< false: no pose yet, no plan
    /// the map's walls within map_wall_radius of the robot, in the odometry frame, for the guard
    std::function<void(std::vector<rugbot_perception::Point3>)> walls;
    std::function<void(Plan, const Pose2D& odom_from_map)> plan;  ///< the plan, in the odometry frame
  };

  PlannerThread(const AutonomyConfig& config, const tf2_ros::Buffer& tf, ros::NodeHandle& nh, Hooks hooks);
  ~PlannerThread();  ///< stops and joins the thread

  /** @brief Failed and viewed goals go here, from any thread (grid frame). */
  ExplorationPlanner& exploration() { return exploration_; }

 private:
  void loop();
  void planOn(const nav_msgs::OccupancyGrid& map);
  std::vector<PlacedGrid> teammateMaps(const std::string& frame);
  bool searchArea(const std::string& frame, SearchArea* area) const;

  const AutonomyConfig& config_;
  const tf2_ros::Buffer& tf_;
  Hooks hooks_;
  ExplorationPlanner exploration_;  ///< plan() on the thread only
  ros::Subscriber map_sub_;
  std::vector<ros::Subscriber> teammate_map_subs_;
  ros::Publisher path_pub_, searched_pub_;

  std::mutex mutex_;  ///< for the inputs below, never held while planning
  std::condition_variable cv_;
  bool shutting_down_ = false;
  nav_msgs::OccupancyGrid::ConstPtr pending_map_;
  std::map<std::string, nav_msgs::OccupancyGrid::ConstPtr> teammate_maps_;  ///< by topic
  std::thread thread_;  ///< last: started once everything above exists
};

}  // namespace rugbot_autonomy

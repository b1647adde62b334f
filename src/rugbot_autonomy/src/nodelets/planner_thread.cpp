// SPDX-License-Identifier: BSD-3-Clause
#include "planner_thread.h"

#include <cmath>

#include <nav_msgs/Path.h>
#include <rugbot_common/guarded_callback.h>

#include "msg_conversions.h"

namespace rugbot_autonomy {

using rugbot_common::guarded;

PlannerThread::PlannerThread(const AutonomyConfig& config, const tf2_ros::Buffer& tf, ros::NodeHandle& nh,
                             Hooks hooks)
    : config_(config), tf_(tf), hooks_(std::move(hooks)), exploration_(config.exploration) {
  path_pub_ = nh.advertise<nav_msgs::Path>("autonomy/plan", 1, /*latch=*/true);
  searched_pub_ = nh.advertise<nav_msgs::OccupancyGrid>("autonomy/searched", 1);
  map_sub_ = nh.subscribe<nav_msgs::OccupancyGrid>(
      "map", 1, guarded("autonomy: map", [this](const nav_msgs::OccupancyGrid::ConstPtr& m) {
        {
          std::lock_guard<std::mutex> lock(mutex_);
          pending_map_ = m;
        }
        cv_.notify_one();
      }));
  // The teammates' maps: a frontier one of them has mapped past is explored (their maps decide
  // frontiers only; the way is planned on this robot's own map).
  for (const std::string& topic : config_.teammate_maps)
    teammate_map_subs_.push_back(nh.subscribe<nav_msgs::OccupancyGrid>(
        topic, 1, guarded("autonomy: " + topic, [this, topic](const nav_msgs::OccupancyGrid::ConstPtr& m) {
          std::lock_guard<std::mutex> lock(mutex_);
          teammate_maps_[topic] = m;
        })));
  thread_ = std::thread(&PlannerThread::loop, this);
}

PlannerThread::~PlannerThread() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    shutting_down_ = true;
  }
  cv_.notify_all();
  if (thread_.joinable()) thread_.join();
}

void PlannerThread::loop() {
  while (true) {
    nav_msgs::OccupancyGrid::ConstPtr map;
    {
      std::unique_lock<std::mutex> lock(mutex_);
      cv_.wait(lock, [&] { return shutting_down_ || pending_map_; });
      if (shutting_down_) return;
      map.swap(pending_map_);
    }
    try {
      const ros::WallTime started = ros::WallTime::now();
      planOn(*map);
      // The cycles never wait for a plan; a slow one only leaves them an older plan.
      const double took = (ros::WallTime::now() - started).toSec();
      if (took > 2.0) ROS_WARN("autonomy: planning took %.1f s (wall)", took);
    } catch (const std::exception& e) {
      ROS_WARN_THROTTLE(5.0, "autonomy: planner: %s", e.what());
    }
  }
}

void PlannerThread::planOn(const nav_msgs::OccupancyGrid& map) {
  const std::string& frame = map.header.frame_id;
  // The odometry frame in the grid's: the map's frame moves under odometry as SLAM corrects it.
  Pose2D odom_from_map;
  if (frame != config_.odom_frame) odom_from_map = poseOf(tf_.lookupTransform(config_.odom_frame, frame, ros::Time(0)));
  const Pose2D map_from_odom = inverse(odom_from_map);
  const auto to_map = [&](const rugbot_perception::Point3& p) {
    const Pose2D q = compose(map_from_odom, Pose2D{p.x, p.y, 0.0});
    return rugbot_perception::Point3{q.x, q.y, p.z};
  };
  CycleSnapshot now;
  if (!hooks_.snapshot(&now)) return;
  ExplorationInput in;
  in.robot = compose(map_from_odom, now.pose);
  for (const Pose2D& v : now.views) in.views.push_back(compose(map_from_odom, v));
  for (const auto& v : now.victims) in.victims.push_back(to_map(v));
  for (const auto& b : now.below) in.below.push_back(to_map(b));
  in.time = ros::Time::now().toSec();
  in.teammates = lookupPoses(tf_, config_.teammate_frames, frame);
  in.teammate_maps = teammateMaps(frame);
  SearchArea area;
  if (searchArea(frame, &area)) in.area = &area;
  const GridMap grid = gridOf(map);
  // The map's walls near the robot, for the guard: its own memory of the blind side ends with
  // travel, and Back Off reverses into it (the victims it keeps off itself).
  std::vector<rugbot_perception::Point3> walls;
  if (config_.map_wall_radius > 0.0)
    forEachOccupiedWithin(grid, in.robot.x, in.robot.y, config_.map_wall_radius,
                          config_.exploration.planner.occupied_threshold, [&](double x, double y) {
                            const Pose2D w = compose(odom_from_map, Pose2D{x, y, 0.0});
                            walls.push_back(rugbot_perception::Point3{w.x, w.y, 0.0});
                          });
  hooks_.walls(std::move(walls));
  const Exploration ex = exploration_.plan(grid, in);
  const FrontierPlan& fp = ex.plan;
  if (ex.explored && searched_pub_.getNumSubscribers() > 0) searched_pub_.publish(gridMsg(*ex.explored, map.header));
  if (ex.search_restarted)
    ROS_INFO("autonomy: the cameras have looked at all of the map the robot can reach (%zu of %zu free cells); "
             "searching it again",
             ex.looked_cells, ex.free_cells);
  if (!fp.found)
    ROS_INFO_THROTTLE(10.0, "autonomy: no frontier to explore (%d reachable, %d blacklisted)", fp.frontiers,
                      fp.blacklisted);
  if (ex.new_goal) {
    // The log tells what the search went for, and when.
    if (fp.face)
      ROS_INFO("autonomy: goal (%.2f, %.2f) in %s, cost %.1f: a view into a pocket no path reaches, facing %.0f deg",
               fp.goal.x, fp.goal.y, frame.c_str(), fp.cost, *fp.face * 180.0 / M_PI);
    else
      ROS_INFO("autonomy: goal (%.2f, %.2f) in %s, cost %.1f: a frontier", fp.goal.x, fp.goal.y, frame.c_str(),
               fp.cost);
  }
  Plan plan;
  plan.valid = fp.found;
  plan.stamp = ros::Time::now().toSec();
  plan.goal = compose(odom_from_map, fp.goal);
  if (fp.face) plan.face = normalizeAngle(odom_from_map.yaw + *fp.face);
  for (const Pose2D& p : fp.path) plan.path.push_back(compose(odom_from_map, p));
  path_pub_.publish(pathMsg(plan.path, config_.odom_frame, ros::Time::now()));
  hooks_.plan(std::move(plan), odom_from_map);
}

bool PlannerThread::searchArea(const std::string& frame, SearchArea* area) const {
  const std::vector<double>& box = config_.search_area;
  if (box.empty()) return false;
  *area = SearchArea{box[0], box[1], box[2], box[3], Pose2D{}};
  if (config_.search_area_frame.empty() || config_.search_area_frame == frame) return true;
  try {
    area->frame = poseOf(tf_.lookupTransform(frame, config_.search_area_frame, ros::Time(0)));
    return true;
  } catch (const tf2::TransformException& e) {
    ROS_WARN_THROTTLE(10.0, "autonomy: search area in %s not placed (%s); searching everywhere",
                      config_.search_area_frame.c_str(), e.what());
    return false;
  }
}

std::vector<PlacedGrid> PlannerThread::teammateMaps(const std::string& frame) {
  std::map<std::string, nav_msgs::OccupancyGrid::ConstPtr> maps;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    maps = teammate_maps_;
  }
  std::vector<PlacedGrid> placed;
  for (const auto& [topic, m] : maps) {
    if (!m) continue;
    try {
      placed.push_back(PlacedGrid{gridOf(*m), poseOf(tf_.lookupTransform(frame, m->header.frame_id, ros::Time(0)))});
    } catch (const tf2::TransformException& e) {
      ROS_WARN_THROTTLE(10.0, "autonomy: teammate map %s not placed (%s); its frontiers count", topic.c_str(),
                        e.what());
    }
  }
  return placed;
}

}  // namespace rugbot_autonomy

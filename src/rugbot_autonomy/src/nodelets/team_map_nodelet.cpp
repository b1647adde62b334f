// SPDX-License-Identifier: BSD-3-Clause
// The team's map for the operator: every robot's SLAM map placed through tf in one frame (the
// world, joined by the start poses) and drawn as one grid, `team/map`, latched, at `rate` (the
// SLAM maps come at 1 Hz).
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include <nav_msgs/OccupancyGrid.h>
#include <nodelet/nodelet.h>
#include <ros/ros.h>
#include <rugbot_common/guarded_callback.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/transform_listener.h>

#include "rugbot_autonomy/shared_map.h"
#include "msg_conversions.h"

namespace rugbot_autonomy {

using rugbot_common::guarded;

class TeamMapNodelet : public nodelet::Nodelet {
 private:
  void onInit() override {
    ros::NodeHandle nh = getNodeHandle();
    ros::NodeHandle pnh = getPrivateNodeHandle();
    std::vector<std::string> topics;
    pnh.param("maps", topics, topics);
    pnh.param<std::string>("frame", frame_, "world");
    double rate = 1.0;
    pnh.param("rate", rate, rate);
    pnh.param("resolution", resolution_, 0.05);
    if (topics.empty() || !(rate > 0.0) || !(resolution_ > 0.0)) {
      NODELET_FATAL("team_map: need ~maps (a list of map topics), ~rate > 0 and ~resolution > 0 in %s; "
                    "no team map", pnh.getNamespace().c_str());
      return;
    }
    topics_ = topics;
    tf_buffer_ = std::make_unique<tf2_ros::Buffer>();
    tf_listener_ = std::make_unique<tf2_ros::TransformListener>(*tf_buffer_, nh);
    pub_ = nh.advertise<nav_msgs::OccupancyGrid>("team/map", 1, /*latch=*/true);
    for (const std::string& topic : topics)
      subs_.push_back(nh.subscribe<nav_msgs::OccupancyGrid>(
          topic, 1, guarded("team_map: " + topic, [this, topic](const nav_msgs::OccupancyGrid::ConstPtr& m) {
            std::lock_guard<std::mutex> lock(mutex_);
            latest_[topic] = m;
          })));
    timer_ = nh.createTimer(ros::Duration(1.0 / rate), guarded("team_map: publish", [this](const ros::TimerEvent& e) {
      publish(e.current_real);
    }));
    NODELET_INFO("team_map: joining %zu maps in %s", topics.size(), frame_.c_str());
  }

  void publish(const ros::Time& now) {
    std::map<std::string, nav_msgs::OccupancyGrid::ConstPtr> latest;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      latest = latest_;
    }
    // In the order of ~maps: where two robots both know a cell, the first one's reading is shown.
    std::vector<GridMap> grids;
    std::vector<Pose2D> poses;
    grids.reserve(topics_.size());
    for (const std::string& topic : topics_) {
      const auto it = latest.find(topic);
      if (it == latest.end()) continue;
      try {
        poses.push_back(poseOf(tf_buffer_->lookupTransform(frame_, it->second->header.frame_id, ros::Time(0))));
        grids.push_back(gridOf(*it->second));
      } catch (const tf2::TransformException& e) {
        NODELET_WARN_THROTTLE(10.0, "team_map: %s not placed in %s: %s", topic.c_str(), frame_.c_str(), e.what());
      }
    }
    if (grids.empty()) return;
    std::vector<PlacedMap> placed;
    for (std::size_t k = 0; k < grids.size(); ++k) placed.push_back(PlacedMap{&grids[k], poses[k]});
    std_msgs::Header header;
    header.stamp = now;
    header.frame_id = frame_;
    pub_.publish(gridMsg(teamMap(placed, resolution_), header));
  }

  std::vector<std::string> topics_;
  std::string frame_;
  double resolution_ = 0.05;
  std::unique_ptr<tf2_ros::Buffer> tf_buffer_;
  std::unique_ptr<tf2_ros::TransformListener> tf_listener_;
  ros::Publisher pub_;
  std::vector<ros::Subscriber> subs_;
  ros::Timer timer_;
  std::mutex mutex_;  // latest_: the subscriptions and the timer may run on different threads
  std::map<std::string, nav_msgs::OccupancyGrid::ConstPtr> latest_;
};

}  // namespace rugbot_autonomy

#include <pluginlib/class_list_macros.hpp>
PLUGINLIB_EXPORT_CLASS(rugbot_autonomy::TeamMapNodelet, nodelet::Nodelet)

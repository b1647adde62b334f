// SPDX-License-Identifier: BSD-3-Clause
// Live SLAM on the front laser: scan_front with the odometry (tf odom -> base_link at the scan's
// stamp) and the gyro's tilt -> `map` (nav_msgs/OccupancyGrid, map_rate), tf map -> odom and
// `slam/pose`; `slam/save` writes the map (PGM + YAML) and the trajectory (TUM), as does the
// shutdown when `save_on_shutdown` names a folder.
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <mutex>
#include <optional>
#include <string>

#include <geometry_msgs/PoseStamped.h>
#include <geometry_msgs/TransformStamped.h>
#include <nav_msgs/OccupancyGrid.h>
#include <nodelet/nodelet.h>
#include <ros/ros.h>
#include <rugbot_common/guarded_callback.h>
#include <rugbot_msgs/SaveMap.h>
#include <sensor_msgs/Imu.h>
#include <sensor_msgs/LaserScan.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/transform_broadcaster.h>
#include <tf2_ros/transform_listener.h>

#include "rugbot_mapping/graph_slam.h"
#include "rugbot_mapping/ros_conversions.h"
#include "rugbot_mapping/slam_params.h"

namespace rugbot_mapping {

using rugbot_common::guarded;

class SlamNodelet : public nodelet::Nodelet {
 public:
  ~SlamNodelet() override {
    if (!save_on_shutdown_.empty() && slam_) save(save_on_shutdown_);
  }

 private:
  void onInit() override;
  void scanCb(const sensor_msgs::LaserScan::ConstPtr& msg);
  void publishMap(const ros::Time& stamp);
  std::string save(const std::string& folder);

  std::string map_frame_ = "map", odom_frame_ = "odom", base_frame_ = "base_link", save_on_shutdown_;
  ros::Subscriber scan_sub_, imu_sub_;
  ros::Publisher map_pub_, pose_pub_;
  ros::ServiceServer save_srv_;
  ros::Timer map_timer_;
  std::unique_ptr<tf2_ros::Buffer> tf_buffer_;
  std::unique_ptr<tf2_ros::TransformListener> tf_listener_;
  std::unique_ptr<tf2_ros::TransformBroadcaster> tf_pub_;
  std::mutex mutex_;  // the imu callback's tilt
  double tilt_ = 0.0;
  std::unique_ptr<GraphSlam> slam_;  // used on the nodelet's single-threaded queue only
  Pose2D map_to_odom_;
  std::optional<Pose2D> start_;  // base_link in odom at the first scan: the map frame's origin
};

namespace {
/** $ROS_HOME (else ~/.ros)/rugbot/slam, as the other nodelets keep their files. */
std::string defaultFolder() {
  const char* ros_home = std::getenv("ROS_HOME");
  const char* home = std::getenv("HOME");
  return (ros_home ? std::string(ros_home) : std::string(home ? home : ".") + "/.ros") + "/rugbot/slam";
}

}  // namespace

void SlamNodelet::onInit() {
  ros::NodeHandle& nh = getNodeHandle();
  ros::NodeHandle& pnh = getPrivateNodeHandle();
  GraphSlamParams p;
  double map_rate = 0.5;
  pnh.param("map_frame", map_frame_, map_frame_);
  pnh.param("odom_frame", odom_frame_, odom_frame_);
  pnh.param("base_frame", base_frame_, base_frame_);
  pnh.param("map_rate", map_rate, map_rate);
  // The SLAM's own parameters: the list config/rugbot.yaml's slam: section and the offline tools read.
  for (const SlamParam& s : slamParams(p)) {
    switch (s.kind) {
      case SlamParam::Kind::Double: pnh.param(s.name, *static_cast<double*>(s.field), *static_cast<double*>(s.field)); break;
      case SlamParam::Kind::Int: pnh.param(s.name, *static_cast<int*>(s.field), *static_cast<int*>(s.field)); break;
      case SlamParam::Kind::Bool: pnh.param(s.name, *static_cast<bool*>(s.field), *static_cast<bool*>(s.field)); break;
    }
  }
  pnh.param("save_on_shutdown", save_on_shutdown_, save_on_shutdown_);
  try {
    slam_ = std::make_unique<GraphSlam>(p);
  } catch (const std::exception& e) {
    NODELET_FATAL("slam: bad parameter in %s: %s", pnh.getNamespace().c_str(), e.what());
    return;
  }
  tf_buffer_ = std::make_unique<tf2_ros::Buffer>();
  tf_listener_ = std::make_unique<tf2_ros::TransformListener>(*tf_buffer_, nh);
  tf_pub_ = std::make_unique<tf2_ros::TransformBroadcaster>();
  map_pub_ = nh.advertise<nav_msgs::OccupancyGrid>("map", 1, /*latch=*/true);
  pose_pub_ = nh.advertise<geometry_msgs::PoseStamped>("slam/pose", 5);
  imu_sub_ = nh.subscribe<sensor_msgs::Imu>(
      "imu/data", 10, guarded("slam: imu/data", [this](const sensor_msgs::Imu::ConstPtr& m) {
        std::lock_guard<std::mutex> lock(mutex_);
        tilt_ = tiltOf(m->orientation);
      }));
  scan_sub_ = nh.subscribe<sensor_msgs::LaserScan>(
      "scan_front", 5, guarded("slam: scan_front", &SlamNodelet::scanCb, this));
  save_srv_ = nh.advertiseService<rugbot_msgs::SaveMap::Request, rugbot_msgs::SaveMap::Response>(
      "slam/save", [this](rugbot_msgs::SaveMap::Request& req, rugbot_msgs::SaveMap::Response& res) {
        const std::string folder = req.path.empty() ? defaultFolder() : req.path;
        res.message = save(folder);
        res.success = res.message == folder;
        return true;
      });
  if (map_rate > 0)
    map_timer_ = nh.createTimer(ros::Duration(1.0 / map_rate),
                                guarded("slam: map", [this](const ros::TimerEvent& e) { publishMap(e.current_real); }));
}

void SlamNodelet::scanCb(const sensor_msgs::LaserScan::ConstPtr& msg) {
  geometry_msgs::TransformStamped odom;
  try {
    // The odometry at the scan's time, and the laser's mount (the SLAM maps the laser's pose).
    const auto base = tf_buffer_->lookupTransform(odom_frame_, base_frame_, msg->header.stamp, ros::Duration(0.1));
    const auto mount = tf_buffer_->lookupTransform(base_frame_, msg->header.frame_id, ros::Time(0));
    const Pose2D laser = planar(base.transform) * planar(mount.transform);
    // The map frame is the robot's pose when the SLAM started (world -> robotN/map is the start
    // pose), not the laser's, nor odom's: odometry need not start there (a restarted SLAM, a gyro
    // with a heading of its own; the simulator's had started at the start yaw). So the SLAM gets
    // odometry from there.
    if (!start_) start_ = planar(base.transform);
    const PlanarScan scan = planarScan(*msg);
    double tilt;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      tilt = tilt_;
    }
    if (!slam_->add(scan, start_->inverse() * laser, msg->header.stamp.toSec(), tilt)) return;
    const Pose2D laser_in_map = slam_->trajectory().back().pose;
    // map -> odom, so that map -> odom -> base_link -> laser puts the laser where SLAM says.
    map_to_odom_ = laser_in_map * laser.inverse();
    geometry_msgs::TransformStamped t;
    t.header.stamp = msg->header.stamp;
    t.header.frame_id = map_frame_;
    t.child_frame_id = odom_frame_;
    t.transform.translation.x = map_to_odom_.x;
    t.transform.translation.y = map_to_odom_.y;
    t.transform.rotation = yawQuaternion(map_to_odom_.theta);
    tf_pub_->sendTransform(t);
    const Pose2D base_in_map = map_to_odom_ * planar(base.transform);
    geometry_msgs::PoseStamped pose;
    pose.header = t.header;
    pose.pose.position.x = base_in_map.x;
    pose.pose.position.y = base_in_map.y;
    pose.pose.orientation = yawQuaternion(base_in_map.theta);
    pose_pub_.publish(pose);
  } catch (const tf2::TransformException& e) {
    NODELET_WARN_THROTTLE(10.0, "slam: scan_front skipped: no odometry at its stamp: %s", e.what());
  }
}

void SlamNodelet::publishMap(const ros::Time& stamp) {
  if (map_pub_.getNumSubscribers() == 0 || slam_->keyframes() == 0) return;
  const OccupancyGrid g = slam_->map();
  nav_msgs::OccupancyGrid m;
  m.header.stamp = stamp;
  m.header.frame_id = map_frame_;
  m.info.resolution = static_cast<float>(g.resolution());
  m.info.width = static_cast<uint32_t>(g.width());
  m.info.height = static_cast<uint32_t>(g.height());
  m.info.origin.position.x = g.originX();
  m.info.origin.position.y = g.originY();
  m.info.origin.orientation.w = 1.0;
  m.data.resize(static_cast<std::size_t>(g.width()) * g.height());
  for (int j = 0; j < g.height(); ++j)
    for (int i = 0; i < g.width(); ++i)
      m.data[static_cast<std::size_t>(j) * g.width() + i] =
          g.known(i, j) ? static_cast<int8_t>(std::lround(100.0 / (1.0 + std::exp(-g.logOdds(i, j))))) : -1;
  map_pub_.publish(m);
}

std::string SlamNodelet::save(const std::string& folder) {
  try {
    std::filesystem::create_directories(folder);
    slam_->map().save(folder + "/map");
    writeTum(slam_->trajectory(), folder + "/trajectory.tum");
    NODELET_INFO("slam: map and trajectory saved to %s", folder.c_str());
    return folder;
  } catch (const std::exception& e) {
    NODELET_ERROR("slam: %s", e.what());
    return e.what();
  }
}

}  // namespace rugbot_mapping

#include <pluginlib/class_list_macros.hpp>
PLUGINLIB_EXPORT_CLASS(rugbot_mapping::SlamNodelet, nodelet::Nodelet)

// SPDX-License-Identifier: BSD-3-Clause
// The 3D occupancy map: every filtered cloud into an OcTree (OctomapInserter), the occupied
// voxels to rviz incrementally (only the chunks that changed), the whole set as a cloud and the
// 2D projection at low rates, the map as rugbot_msgs/OctomapBinary, and save (.bt) / reset.
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include <nav_msgs/OccupancyGrid.h>
#include <nodelet/nodelet.h>
#include <ros/ros.h>
#include <rugbot_common/guarded_callback.h>
#include <rugbot_msgs/OctomapBinary.h>
#include <rugbot_msgs/SaveMap.h>
#include <sensor_msgs/PointCloud2.h>
#include <sensor_msgs/point_cloud2_iterator.h>
#include <std_srvs/Trigger.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/transform_listener.h>
#include <visualization_msgs/MarkerArray.h>

#include "rugbot_perception/cloud_conversions.h"
#include "rugbot_perception/occupied_voxels.h"
#include "rugbot_perception/octomap_inserter.h"

namespace rugbot_perception {

using rugbot_common::guarded;

class OctomapNodelet : public nodelet::Nodelet {
 private:
  void onInit() override;
  void cloudCb(const sensor_msgs::PointCloud2::ConstPtr& msg, const std::string& sensor_frame);
  void publishChunks(const std::vector<OccupiedVoxels::Chunk>& chunks, const ros::Time& stamp);
  void publishPoints(const ros::Time& stamp);
  void publishGrid(const ros::Time& stamp);
  void publishBinary(const ros::Time& stamp);
  bool saveCb(rugbot_msgs::SaveMap::Request& req, rugbot_msgs::SaveMap::Response& res);
  bool resetCb(std_srvs::Trigger::Request& req, std_srvs::Trigger::Response& res);

  std::string frame_ = "odom", default_path_;
  double max_range_ = 5.0, floor_z_ = 0.05, obstacle_min_z_ = 0.10, obstacle_max_z_ = 0.50, drop_z_ = 0.10;
  double color_min_z_ = -0.3, color_max_z_ = 1.2;
  int prune_every_ = 100, inserted_ = 0;
  std::unique_ptr<octomap::OcTree> tree_;
  std::unique_ptr<OctomapInserter> inserter_;
  OccupiedVoxels occupied_;
  std::unique_ptr<tf2_ros::Buffer> tf_buffer_;
  std::unique_ptr<tf2_ros::TransformListener> tf_listener_;
  std::vector<ros::Subscriber> subs_;
  ros::Publisher markers_pub_, points_pub_, grid_pub_, binary_pub_;
  ros::ServiceServer save_srv_, reset_srv_;
  ros::Timer points_timer_, grid_timer_, binary_timer_;
};

namespace {
/** Blue (low) through green to red (high): the usual height colouring. */
std_msgs::ColorRGBA heightColour(double z, double lo, double hi) {
  const double t = std::clamp((z - lo) / (hi - lo), 0.0, 1.0);
  std_msgs::ColorRGBA c;
  c.r = static_cast<float>(std::clamp(2.0 * t - 0.5, 0.0, 1.0));
  c.g = static_cast<float>(1.0 - std::abs(2.0 * t - 1.0));
  c.b = static_cast<float>(std::clamp(1.5 - 2.0 * t, 0.0, 1.0));
  c.a = 1.0f;
  return c;
}

std::string defaultMapPath() {
  const char* ros_home = std::getenv("ROS_HOME");
  const char* home = std::getenv("HOME");
  return (ros_home ? std::string(ros_home) : std::string(home ? home : ".") + "/.ros") + "/rugbot/octomap.bt";
}
}  // namespace

void OctomapNodelet::onInit() {
  ros::NodeHandle& nh = getNodeHandle();
  ros::NodeHandle& pnh = getPrivateNodeHandle();
  double resolution = 0.05, hit = 0.7, miss = 0.4, clamp_min = 0.12, clamp_max = 0.97;
  double points_rate = 1.0, grid_rate = 1.0, binary_rate = 0.2;
  int chunk_voxels = 16;
  std::vector<std::string> clouds = {"swissranger/points_filtered", "stereo/points_filtered"};
  std::vector<std::string> frames = {"swissranger_link", "stereo_link"};
  pnh.param("frame", frame_, frame_);
  pnh.param("resolution", resolution, resolution);
  pnh.param("prob_hit", hit, hit);
  pnh.param("prob_miss", miss, miss);
  pnh.param("clamping_min", clamp_min, clamp_min);
  pnh.param("clamping_max", clamp_max, clamp_max);
  pnh.param("max_range", max_range_, max_range_);
  pnh.param("prune_every", prune_every_, prune_every_);
  pnh.param("chunk_voxels", chunk_voxels, chunk_voxels);
  pnh.param("points_rate", points_rate, points_rate);
  pnh.param("grid_rate", grid_rate, grid_rate);
  pnh.param("binary_rate", binary_rate, binary_rate);
  pnh.param("floor_z", floor_z_, floor_z_);
  pnh.param("obstacle_min_z", obstacle_min_z_, obstacle_min_z_);
  pnh.param("obstacle_max_z", obstacle_max_z_, obstacle_max_z_);
  pnh.param("drop_z", drop_z_, drop_z_);
  pnh.param("clouds", clouds, clouds);
  pnh.param("sensor_frames", frames, frames);
  pnh.param<std::string>("path", default_path_, "");
  try {
    if (!(resolution >= 0.01 && resolution <= 1.0)) throw std::invalid_argument("resolution must be in [0.01, 1] m");
    if (!(hit > 0.5 && hit < 1.0 && miss > 0.0 && miss < 0.5)) throw std::invalid_argument("need 0.5 < prob_hit < 1, 0 < prob_miss < 0.5");
    if (!(clamp_min > 0.0 && clamp_min < clamp_max && clamp_max < 1.0)) throw std::invalid_argument("need 0 < clamping_min < clamping_max < 1");
    if (clouds.size() != frames.size()) throw std::invalid_argument("clouds and sensor_frames must pair up");
    if (!(max_range_ > 0.0)) throw std::invalid_argument("max_range must be > 0");
    occupied_ = OccupiedVoxels(chunk_voxels);
  } catch (const std::exception& e) {
    NODELET_FATAL("octomap: bad parameter in %s: %s", pnh.getNamespace().c_str(), e.what());
    return;
  }
  if (default_path_.empty()) default_path_ = defaultMapPath();
  tree_ = std::make_unique<octomap::OcTree>(resolution);
  tree_->setProbHit(hit);
  tree_->setProbMiss(miss);
  tree_->setClampingThresMin(clamp_min);
  tree_->setClampingThresMax(clamp_max);
  inserter_ = std::make_unique<OctomapInserter>(tree_.get(), max_range_);
  tf_buffer_ = std::make_unique<tf2_ros::Buffer>();
  tf_listener_ = std::make_unique<tf2_ros::TransformListener>(*tf_buffer_, nh);
  // Markers go out per changed chunk; a viewer that connects later gets every chunk once.
  markers_pub_ = nh.advertise<visualization_msgs::MarkerArray>(
      "octomap_markers", 20, guarded("octomap: a new marker viewer", [this](const ros::SingleSubscriberPublisher&) {
        publishChunks(occupied_.chunks(), ros::Time::now());
      }));
  points_pub_ = nh.advertise<sensor_msgs::PointCloud2>("octomap_points", 1, /*latch=*/true);
  grid_pub_ = nh.advertise<nav_msgs::OccupancyGrid>("octomap_grid", 1, /*latch=*/true);
  binary_pub_ = nh.advertise<rugbot_msgs::OctomapBinary>("octomap_binary", 1, /*latch=*/true);
  for (std::size_t i = 0; i < clouds.size(); ++i) {
    const std::string frame = frames[i];
    subs_.push_back(nh.subscribe<sensor_msgs::PointCloud2>(
        clouds[i], 2, guarded("octomap: " + clouds[i], [this, frame](const sensor_msgs::PointCloud2::ConstPtr& m) { cloudCb(m, frame); })));
  }
  save_srv_ = pnh.advertiseService("save", &OctomapNodelet::saveCb, this);
  reset_srv_ = pnh.advertiseService("reset", &OctomapNodelet::resetCb, this);
  if (points_rate > 0)
    points_timer_ = nh.createTimer(ros::Duration(1.0 / points_rate),
                                   guarded("octomap: points", [this](const ros::TimerEvent& e) { publishPoints(e.current_real); }));
  if (grid_rate > 0)
    grid_timer_ = nh.createTimer(ros::Duration(1.0 / grid_rate),
                                 guarded("octomap: grid", [this](const ros::TimerEvent& e) { publishGrid(e.current_real); }));
  if (binary_rate > 0)
    binary_timer_ = nh.createTimer(ros::Duration(1.0 / binary_rate),
                                   guarded("octomap: binary", [this](const ros::TimerEvent& e) { publishBinary(e.current_real); }));
}

void OctomapNodelet::cloudCb(const sensor_msgs::PointCloud2::ConstPtr& msg, const std::string& sensor_frame) {
  std::string problem = cloudProblem(*msg);
  if (problem.empty() && msg->header.frame_id != frame_)
    problem = "in " + msg->header.frame_id + ", not the map's frame " + frame_ + " (filter it first)";
  geometry_msgs::TransformStamped origin;
  if (problem.empty()) {
    try {
      origin = tf_buffer_->lookupTransform(frame_, sensor_frame, msg->header.stamp, ros::Duration(0.1));
    } catch (const tf2::TransformException& e) {
      problem = std::string("no pose of ") + sensor_frame + " at its stamp: " + e.what();
    }
  }
  if (!problem.empty()) {
    NODELET_WARN_THROTTLE(10.0, "octomap: a cloud refused: %s", problem.c_str());
    return;
  }
  std::vector<Eigen::Vector3f> points;
  points.reserve(static_cast<std::size_t>(msg->width) * msg->height);
  for (sensor_msgs::PointCloud2ConstIterator<float> x(*msg, "x"), y(*msg, "y"), z(*msg, "z"); x != x.end(); ++x, ++y, ++z)
    points.emplace_back(*x, *y, *z);  // NaN points are skipped by the inserter
  const auto& t = origin.transform.translation;
  inserter_->insert(points, Eigen::Vector3f(t.x, t.y, t.z));
  publishChunks(occupied_.update(*tree_, inserter_->touched()), msg->header.stamp);
  if (prune_every_ > 0 && ++inserted_ % prune_every_ == 0) tree_->prune();  // memory only: states stay
}

void OctomapNodelet::publishChunks(const std::vector<OccupiedVoxels::Chunk>& chunks, const ros::Time& stamp) {
  if (chunks.empty() || markers_pub_.getNumSubscribers() == 0) return;
  visualization_msgs::MarkerArray array;
  const double r = tree_->getResolution();
  for (OccupiedVoxels::Chunk c : chunks) {
    visualization_msgs::Marker m;
    m.header.frame_id = frame_;
    m.header.stamp = stamp;
    m.ns = "octomap";
    m.id = OccupiedVoxels::markerId(c);
    m.type = visualization_msgs::Marker::CUBE_LIST;
    m.pose.orientation.w = 1.0;
    m.scale.x = m.scale.y = m.scale.z = r;
    const auto keys = occupied_.keys(c);
    m.action = keys.empty() ? visualization_msgs::Marker::DELETE : visualization_msgs::Marker::ADD;
    for (const octomap::OcTreeKey& k : keys) {
      const octomap::point3d p = tree_->keyToCoord(k);
      geometry_msgs::Point q;
      q.x = p.x(), q.y = p.y(), q.z = p.z();
      m.points.push_back(q);
      m.colors.push_back(heightColour(p.z(), color_min_z_, color_max_z_));
    }
    array.markers.push_back(std::move(m));
  }
  markers_pub_.publish(array);
}

void OctomapNodelet::publishPoints(const ros::Time& stamp) {
  if (points_pub_.getNumSubscribers() == 0) return;
  sensor_msgs::PointCloud2Ptr cloud(new sensor_msgs::PointCloud2);
  cloud->header.frame_id = frame_;
  cloud->header.stamp = stamp;
  sensor_msgs::PointCloud2Modifier mod(*cloud);
  mod.setPointCloud2FieldsByString(1, "xyz");
  mod.resize(occupied_.size());
  sensor_msgs::PointCloud2Iterator<float> x(*cloud, "x"), y(*cloud, "y"), z(*cloud, "z");
  for (OccupiedVoxels::Chunk c : occupied_.chunks())
    for (const octomap::OcTreeKey& k : occupied_.keys(c)) {
      const octomap::point3d p = tree_->keyToCoord(k);
      *x = p.x(), *y = p.y(), *z = p.z();
      ++x, ++y, ++z;
    }
  points_pub_.publish(cloud);
}

void OctomapNodelet::publishGrid(const ros::Time& stamp) {
  if (grid_pub_.getNumSubscribers() == 0) return;
  const OccupiedVoxels::Projection p = occupied_.project(*tree_, floor_z_, obstacle_min_z_, obstacle_max_z_, drop_z_);
  nav_msgs::OccupancyGrid g;
  g.header.frame_id = frame_;
  g.header.stamp = stamp;
  g.info.resolution = static_cast<float>(p.resolution);
  g.info.width = static_cast<uint32_t>(p.width);
  g.info.height = static_cast<uint32_t>(p.height);
  g.info.origin.position.x = p.origin_x;
  g.info.origin.position.y = p.origin_y;
  g.info.origin.orientation.w = 1.0;
  g.data = p.cells;
  grid_pub_.publish(g);
}

void OctomapNodelet::publishBinary(const ros::Time& stamp) {
  if (binary_pub_.getNumSubscribers() == 0) return;
  rugbot_msgs::OctomapBinary m;
  m.header.frame_id = frame_;
  m.header.stamp = stamp;
  m.binary = true;
  m.id = "OcTree";
  m.resolution = tree_->getResolution();
  std::stringstream data;
  tree_->writeBinaryData(data);
  const std::string s = data.str();
  m.data.assign(s.begin(), s.end());
  binary_pub_.publish(m);
}

bool OctomapNodelet::saveCb(rugbot_msgs::SaveMap::Request& req, rugbot_msgs::SaveMap::Response& res) {
  const std::string path = req.path.empty() ? default_path_ : req.path;
  std::error_code ec;
  std::filesystem::create_directories(std::filesystem::path(path).parent_path(), ec);
  res.success = tree_->writeBinary(path);  // octomap's .bt, readable by its own tools
  res.message = res.success ? path : "cannot write " + path;
  if (res.success) NODELET_INFO("octomap: %zu occupied voxels saved to %s", occupied_.size(), path.c_str());
  return true;
}

bool OctomapNodelet::resetCb(std_srvs::Trigger::Request&, std_srvs::Trigger::Response& res) {
  tree_->clear();
  occupied_.clear();
  visualization_msgs::MarkerArray clear;
  clear.markers.resize(1);
  clear.markers[0].ns = "octomap";
  clear.markers[0].action = visualization_msgs::Marker::DELETEALL;
  markers_pub_.publish(clear);
  res.success = true;
  res.message = "map cleared";
  return true;
}

}  // namespace rugbot_perception

#include <pluginlib/class_list_macros.hpp>
PLUGINLIB_EXPORT_CLASS(rugbot_perception::OctomapNodelet, nodelet::Nodelet)

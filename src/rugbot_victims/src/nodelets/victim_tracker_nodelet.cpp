// SPDX-License-Identifier: BSD-3-Clause
// Fuses victim detections into numbered victims on the map, for the operator and rviz.
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <ctime>
#include <limits>
#include <memory>
#include <mutex>
#include <string>

#include <geometry_msgs/PointStamped.h>
#include <nav_msgs/OccupancyGrid.h>
#include <nodelet/nodelet.h>
#include <ros/ros.h>
#include <rugbot_common/guarded_callback.h>
#include <rugbot_msgs/ConfirmVictim.h>
#include <rugbot_msgs/VictimArray.h>
#include <rugbot_msgs/VictimDetection.h>
#include <tf2_geometry_msgs/tf2_geometry_msgs.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/transform_listener.h>
#include <visualization_msgs/MarkerArray.h>

#include "rugbot_victims/map_occlusion.h"
#include "rugbot_victims/ros_conversions.h"
#include "rugbot_victims/sight_line.h"
#include "rugbot_victims/victim_tracker.h"
#include "rugbot_victims/victims_report.h"

namespace rugbot_victims {

using rugbot_common::guarded;

class VictimTrackerNodelet : public nodelet::Nodelet {
 private:
  void onInit() override;
  void detectionCb(const rugbot_msgs::VictimDetection::ConstPtr& msg);
  bool confirmCb(rugbot_msgs::ConfirmVictim::Request& req, rugbot_msgs::ConfirmVictim::Response& res);
  void publish(const ros::Time& stamp);  // caller holds mutex_
  /** The detection's image beside the report, the first time a victim is seen by that sensor. */
  void saveImage(std::uint32_t id, const rugbot_msgs::VictimDetection& msg);  // caller holds mutex_

  /** A located detection on or behind a teammate robot, seen from `sensor_frame`, is that robot (it moves: motion). */
  bool onTeammate(const geometry_msgs::PointStamped& in_map, const std::string& sensor_frame) const;
  void mapCb(const nav_msgs::OccupancyGrid::ConstPtr& msg);

  std::string map_frame_ = "map";
  double co2_radius_ = 1.5;  // [m] CO2 at the robot supports the victims this close to it
  std::vector<std::string> teammate_frames_;  // other robots' base frames (several robots)
  double teammate_radius_ = 0.7;              // [m]
  std::size_t teammate_drops_ = 0;
  /// [m] A detection this far or more beyond a wall the map has on its line of sight is dropped
  /// (the depth of the blob's fringe, not the body: the body is before the wall). 0: off.
  double behind_wall_ = 0.35;
  std::size_t wall_drops_ = 0;
  OccupancyView map_;  // the SLAM's latest, in map_frame_ (guarded by mutex_)
  ros::Subscriber detection_sub_, map_sub_;
  ros::Publisher victims_pub_, markers_pub_;
  ros::ServiceServer confirm_srv_;
  std::unique_ptr<tf2_ros::Buffer> tf_buffer_;
  std::unique_ptr<tf2_ros::TransformListener> tf_listener_;

  std::mutex mutex_;
  std::unique_ptr<VictimTracker> tracker_;
  std::unique_ptr<VictimsReport> report_;
  std::vector<std::pair<std::uint32_t, uint8_t>> imaged_;  // (victim, source) with an image saved
};

namespace {
/** $ROS_HOME (else ~/.ros)/rugbot/victims/<wall time of the start>: one folder a run. */
std::string defaultReportDirectory() {
  const char* ros_home = std::getenv("ROS_HOME");
  const char* home = std::getenv("HOME");
  const std::string dir = ros_home ? ros_home : std::string(home ? home : ".") + "/.ros";
  char stamp[32];
  const std::time_t now = std::time(nullptr);
  std::strftime(stamp, sizeof(stamp), "%Y-%m-%d_%H-%M-%S", std::localtime(&now));
  return dir + "/rugbot/victims/" + stamp;
}
}  // namespace

void VictimTrackerNodelet::onInit() {
  ros::NodeHandle& nh = getNodeHandle();
  ros::NodeHandle& pnh = getPrivateNodeHandle();
  TrackerParams p;
  pnh.param("map_frame", map_frame_, map_frame_);
  pnh.param("merge_distance", p.merge_distance, p.merge_distance);
  pnh.param("min_detections", p.min_detections, p.min_detections);
  pnh.param("sight_depth", p.sight_depth, p.sight_depth);
  pnh.param("co2_radius", co2_radius_, co2_radius_);
  pnh.param("teammate_frames", teammate_frames_, teammate_frames_);
  pnh.param("teammate_radius", teammate_radius_, teammate_radius_);
  pnh.param("behind_wall", behind_wall_, behind_wall_);
  std::string report_dir;
  pnh.param<std::string>("report_directory", report_dir, "");
  try {
    tracker_ = std::make_unique<VictimTracker>(p);
    if (!(co2_radius_ > 0.0)) throw std::invalid_argument("co2_radius must be > 0");
    if (!(teammate_radius_ > 0.0)) throw std::invalid_argument("teammate_radius must be > 0");
    if (!(std::isfinite(behind_wall_) && behind_wall_ >= 0.0))
      throw std::invalid_argument("behind_wall must be a number of metres >= 0 (0: off)");
  } catch (const std::exception& e) {
    NODELET_FATAL("victim_tracker: bad parameter in %s: %s", pnh.getNamespace().c_str(), e.what());
    return;
  }
  try {
    report_ = std::make_unique<VictimsReport>(report_dir.empty() ? defaultReportDirectory() : report_dir, map_frame_);
    report_->write({});
    NODELET_INFO("victim_tracker: the victims report is %s/victims.md", report_->directory().c_str());
  } catch (const std::exception& e) {
    NODELET_ERROR("victim_tracker: no victims report: %s", e.what());
  }
  tf_buffer_ = std::make_unique<tf2_ros::Buffer>();
  tf_listener_ = std::make_unique<tf2_ros::TransformListener>(*tf_buffer_, nh);
  victims_pub_ = nh.advertise<rugbot_msgs::VictimArray>("victims", 1, /*latch=*/true);
  markers_pub_ = nh.advertise<visualization_msgs::MarkerArray>("victims/markers", 1, /*latch=*/true);
  detection_sub_ = nh.subscribe<rugbot_msgs::VictimDetection>(
      "victim_detections", 20, guarded("victim_tracker: victim_detections", &VictimTrackerNodelet::detectionCb, this));
  confirm_srv_ = nh.advertiseService("victims/confirm", &VictimTrackerNodelet::confirmCb, this);
  if (behind_wall_ > 0.0)
    map_sub_ = nh.subscribe<nav_msgs::OccupancyGrid>("map", 1, guarded("victim_tracker: map", &VictimTrackerNodelet::mapCb, this));
}

void VictimTrackerNodelet::mapCb(const nav_msgs::OccupancyGrid::ConstPtr& msg) {
  if (msg->header.frame_id != map_frame_ || msg->data.size() != static_cast<std::size_t>(msg->info.width) * msg->info.height) {
    NODELET_WARN_THROTTLE(30.0, "victim_tracker: map in frame '%s' (%ux%u, %zu cells) not used: the victims are in '%s'",
                          msg->header.frame_id.c_str(), msg->info.width, msg->info.height, msg->data.size(), map_frame_.c_str());
    return;
  }
  OccupancyView v;
  v.width = static_cast<int>(msg->info.width);
  v.height = static_cast<int>(msg->info.height);
  v.resolution = msg->info.resolution;
  v.origin_x = msg->info.origin.position.x;
  v.origin_y = msg->info.origin.position.y;
  v.cells = msg->data;
  std::lock_guard<std::mutex> lock(mutex_);
  map_ = std::move(v);
}

void VictimTrackerNodelet::detectionCb(const rugbot_msgs::VictimDetection::ConstPtr& msg) {
  if (msg->source > rugbot_msgs::VictimDetection::CO2) {
    NODELET_WARN_THROTTLE(10.0, "victim_tracker: unknown detection source %d", msg->source);
    return;
  }
  // A located detection is where its position says; unlocated evidence (CO2) is where its
  // frame's origin is (the robot), and only strengthens victims near it.
  geometry_msgs::PointStamped in, out, camera;
  in.header = msg->header;
  if (msg->has_position) in.point = msg->position;
  camera.point.x = camera.point.y = std::numeric_limits<double>::quiet_NaN();  // not known in map_frame
  try {
    if (in.header.frame_id == map_frame_) {
      out = in;
    } else {
      out = tf_buffer_->transform(in, map_frame_, ros::Duration(0.2));
      // Where the camera was, the origin of its frame: the detection lies on its line of sight.
      geometry_msgs::PointStamped origin;
      origin.header = in.header;
      camera = tf_buffer_->transform(origin, map_frame_);
    }
  } catch (const tf2::TransformException& e) {
    NODELET_WARN_THROTTLE(10.0, "victim_tracker: cannot place a detection from %s in %s: %s",
                          in.header.frame_id.c_str(), map_frame_.c_str(), e.what());
    return;
  }
  std::lock_guard<std::mutex> lock(mutex_);
  if (!msg->has_position) {
    if (tracker_->support(static_cast<Source>(msg->source), out.point.x, out.point.y, co2_radius_, msg->confidence,
                          msg->header.stamp.toSec()) > 0)
      publish(msg->header.stamp);
    return;
  }
  // A teammate is at ambient temperature: only its motion is mistaken for a victim.
  if (msg->source == rugbot_msgs::VictimDetection::MOTION && onTeammate(out, in.header.frame_id)) {
    if (++teammate_drops_ % 20 == 1)
      NODELET_INFO("victim_tracker: %zu detections dropped so far: on a teammate robot", teammate_drops_);
    return;
  }
  Detection d;
  d.source = static_cast<Source>(msg->source);
  d.x = out.point.x;
  d.y = out.point.y;
  d.z = out.point.z;
  d.confidence = msg->confidence;
  d.temperature = msg->temperature;
  d.time = msg->header.stamp.toSec();
  d.view_x = camera.point.x;
  d.view_y = camera.point.y;
  if (behind_wall_ > 0.0 && depthBehindOccupied(map_, d.view_x, d.view_y, d.x, d.y) >= behind_wall_) {
    if (++wall_drops_ % 20 == 1)
      NODELET_INFO("victim_tracker: %zu detections dropped so far: behind a wall of the map, seen from the camera", wall_drops_);
    return;
  }
  const std::uint32_t id = tracker_->add(d);
  if (id == 0) return;  // a candidate: not a victim until detected again
  saveImage(id, *msg);
  publish(msg->header.stamp);
}

bool VictimTrackerNodelet::onTeammate(const geometry_msgs::PointStamped& p, const std::string& sensor_frame) const {
  if (teammate_frames_.empty()) return false;
  // Where the sensor was: a blob is located by the depth points behind it, so motion of a
  // teammate may be placed on the teammate or on the wall beyond it, along the line of sight.
  auto lookup = [this, &p](const std::string& frame, geometry_msgs::TransformStamped* t) {
    try {
      *t = tf_buffer_->canTransform(map_frame_, frame, p.header.stamp)
               ? tf_buffer_->lookupTransform(map_frame_, frame, p.header.stamp)
               : tf_buffer_->lookupTransform(map_frame_, frame, ros::Time(0));
      return true;
    } catch (const tf2::TransformException&) {
      return false;  // a teammate tf does not know yet is nowhere near
    }
  };
  geometry_msgs::TransformStamped sensor;
  const bool have_sensor = lookup(sensor_frame, &sensor);
  for (const std::string& frame : teammate_frames_) {
    geometry_msgs::TransformStamped t;
    if (!lookup(frame, &t)) continue;
    const double tx = t.transform.translation.x, ty = t.transform.translation.y;
    if (std::hypot(p.point.x - tx, p.point.y - ty) < teammate_radius_) return true;
    if (!have_sensor) continue;
    // Within teammate_radius of the segment from the sensor to the detection.
    const SightLine line(sensor.transform.translation.x, sensor.transform.translation.y, p.point.x, p.point.y);
    if (line.valid() && line.toSegment(tx, ty) < teammate_radius_) return true;
  }
  return false;
}

void VictimTrackerNodelet::saveImage(std::uint32_t id, const rugbot_msgs::VictimDetection& msg) {
  if (!report_ || msg.image.data.empty()) return;
  const std::pair<std::uint32_t, uint8_t> key{id, msg.source};
  if (std::find(imaged_.begin(), imaged_.end(), key) != imaged_.end()) return;
  imaged_.push_back(key);
  const std::string problem = imageProblem(msg.image);
  if (!problem.empty()) {
    NODELET_WARN_THROTTLE(10.0, "victim_tracker: the detection's image is unreadable: %s", problem.c_str());
    return;
  }
  try {
    const sensor_msgs::ImageConstPtr image(new sensor_msgs::Image(msg.image));
    const bool thermal = msg.source == rugbot_msgs::VictimDetection::THERMAL;
    const cv::Mat mat = toMat(image, thermal);
    if (thermal)
      report_->saveThermal(id, mat);
    else
      report_->saveCamera(id, mat);
  } catch (const std::exception& e) {
    NODELET_WARN_THROTTLE(10.0, "victim_tracker: the detection's image is unreadable: %s", e.what());
  }
}

bool VictimTrackerNodelet::confirmCb(rugbot_msgs::ConfirmVictim::Request& req,
                                     rugbot_msgs::ConfirmVictim::Response& res) {
  std::lock_guard<std::mutex> lock(mutex_);
  res.success = tracker_->confirm(req.id, req.accept);
  res.message = res.success ? "victim " + std::to_string(req.id) + (req.accept ? " confirmed" : " discarded")
                            : "no victim " + std::to_string(req.id);
  if (res.success) publish(ros::Time::now());
  return true;
}

void VictimTrackerNodelet::publish(const ros::Time& stamp) {
  rugbot_msgs::VictimArray array;
  array.header.stamp = stamp;
  array.header.frame_id = map_frame_;
  visualization_msgs::MarkerArray markers;
  for (const Victim& v : tracker_->victims()) {
    array.victims.push_back(toMsg(v));
    appendMarkers(array.victims.back(), std::to_string(v.id), array.header, &markers);
  }
  victims_pub_.publish(array);
  markers_pub_.publish(markers);
  if (report_) {
    try {
      report_->write(tracker_->victims());
    } catch (const std::exception& e) {
      NODELET_ERROR_THROTTLE(10.0, "victim_tracker: %s", e.what());
    }
  }
}

}  // namespace rugbot_victims

#include <pluginlib/class_list_macros.hpp>
PLUGINLIB_EXPORT_CLASS(rugbot_victims::VictimTrackerNodelet, nodelet::Nodelet)

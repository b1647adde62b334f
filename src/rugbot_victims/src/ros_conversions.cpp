// SPDX-License-Identifier: BSD-3-Clause
#include "rugbot_victims/ros_conversions.h"

#include <cmath>

#include <cv_bridge/cv_bridge.h>
#include <sensor_msgs/image_encodings.h>
#include <sensor_msgs/point_cloud2_iterator.h>
#include <tf2_eigen/tf2_eigen.h>

namespace rugbot_victims {

namespace enc = sensor_msgs::image_encodings;

rugbot_msgs::Victim toMsg(const Victim& v) {
  rugbot_msgs::Victim m;
  m.id = v.id;
  m.state = static_cast<uint8_t>(v.state);
  m.position.x = v.x;
  m.position.y = v.y;
  m.position.z = v.z;
  m.motion_evidence = v.evidence[0];
  m.thermal_evidence = v.evidence[1];
  m.co2_evidence = v.evidence[2];
  m.detections = v.detections;
  m.temperature = v.temperature;
  m.first_seen = ros::Time(v.first_seen);
  m.last_seen = ros::Time(v.last_seen);
  return m;
}

Victim fromMsg(const rugbot_msgs::Victim& m) {
  Victim v;
  v.id = m.id;
  v.state = m.state <= 2 ? static_cast<VictimState>(m.state) : VictimState::kPending;
  v.x = m.position.x;
  v.y = m.position.y;
  v.z = m.position.z;
  v.evidence = {m.motion_evidence, m.thermal_evidence, m.co2_evidence};
  v.detections = m.detections;
  v.temperature = m.temperature;
  v.first_seen = m.first_seen.toSec();
  v.last_seen = m.last_seen.toSec();
  return v;
}

void appendMarkers(const rugbot_msgs::Victim& v, const std::string& label, const std_msgs::Header& header,
                   visualization_msgs::MarkerArray* markers) {
  visualization_msgs::Marker sphere;
  sphere.header = header;
  sphere.ns = "victims";
  sphere.id = static_cast<int>(v.id);
  sphere.type = visualization_msgs::Marker::SPHERE;
  sphere.pose.position = v.position;
  sphere.pose.orientation.w = 1.0;
  sphere.scale.x = sphere.scale.y = sphere.scale.z = 0.3;
  sphere.color.a = 0.9f;
  const bool discarded = v.state == rugbot_msgs::Victim::DISCARDED, confirmed = v.state == rugbot_msgs::Victim::CONFIRMED;
  sphere.color.r = discarded ? 0.5f : 1.0f;
  sphere.color.g = confirmed ? 0.9f : (discarded ? 0.5f : 0.1f);
  sphere.color.b = discarded ? 0.5f : 0.1f;
  visualization_msgs::Marker text = sphere;
  text.ns = "victim_ids";
  text.type = visualization_msgs::Marker::TEXT_VIEW_FACING;
  text.text = label;
  text.pose.position.z += 0.4;
  text.scale.x = text.scale.y = 0.0;
  text.scale.z = 0.35;
  text.color.r = text.color.g = text.color.b = 1.0f;
  markers->markers.push_back(sphere);
  markers->markers.push_back(text);
}

std::string imageProblem(const sensor_msgs::Image& m) {
  if (m.width == 0 || m.height == 0 || m.data.empty()) return "empty image";
  int channels = 0, depth = 0;
  try {
    channels = enc::numChannels(m.encoding);
    depth = enc::bitDepth(m.encoding);
  } catch (const std::exception&) {
    return "unknown encoding '" + m.encoding + "'";
  }
  const std::size_t row = static_cast<std::size_t>(m.width) * channels * depth / 8;
  if (m.step < row) return "step " + std::to_string(m.step) + " is shorter than a row of " + std::to_string(row) + " bytes";
  if (m.data.size() != static_cast<std::size_t>(m.step) * m.height)
    return std::to_string(m.data.size()) + " bytes for " + std::to_string(m.height) + " rows of " + std::to_string(m.step);
  return "";
}

cv::Mat toMat(const sensor_msgs::ImageConstPtr& msg, bool thermal) {
  if (thermal) {
    if (msg->encoding != enc::TYPE_32FC1) throw std::invalid_argument("thermal images must be 32FC1 (deg C), not " + msg->encoding);
    return cv_bridge::toCvShare(msg)->image;
  }
  const bool grey = enc::numChannels(msg->encoding) == 1;
  if (!grey && !enc::isColor(msg->encoding)) throw std::invalid_argument("camera images must be colour or mono8, not " + msg->encoding);
  return cv_bridge::toCvShare(msg, grey ? enc::MONO8 : enc::BGR8)->image;
}

void DepthCloud::set(const sensor_msgs::PointCloud2ConstPtr& cloud) {
  std::lock_guard<std::mutex> lock(mutex_);
  cloud_ = cloud;
}

bool DepthCloud::pointsIn(const std::string& frame, const ros::Time& stamp, double max_age,
                          std::vector<Eigen::Vector3f>* points, std::string* error) const {
  sensor_msgs::PointCloud2ConstPtr cloud;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    cloud = cloud_;
  }
  if (!cloud) {
    *error = "no depth cloud yet";
    return false;
  }
  if (std::abs((stamp - cloud->header.stamp).toSec()) > max_age) {
    *error = "the depth cloud is " + std::to_string((stamp - cloud->header.stamp).toSec()) + " s from the image";
    return false;
  }
  Eigen::Isometry3f into;
  try {
    // The sensors are fixed to the robot: the latest transform between them is the one.
    into = tf2::transformToEigen(tf_.lookupTransform(frame, cloud->header.frame_id, ros::Time(0))).cast<float>();
  } catch (const tf2::TransformException& e) {
    *error = e.what();
    return false;
  }
  if (cloud->data.size() < static_cast<std::size_t>(cloud->row_step) * cloud->height ||
      static_cast<std::size_t>(cloud->point_step) * cloud->width > cloud->row_step) {
    *error = "the depth cloud's sizes do not add up";
    return false;
  }
  try {
    sensor_msgs::PointCloud2ConstIterator<float> x(*cloud, "x"), y(*cloud, "y"), z(*cloud, "z");
    points->clear();
    points->reserve(static_cast<std::size_t>(cloud->width) * cloud->height);
    for (; x != x.end(); ++x, ++y, ++z)
      if (std::isfinite(*x) && std::isfinite(*y) && std::isfinite(*z)) points->push_back(into * Eigen::Vector3f(*x, *y, *z));
  } catch (const std::exception& e) {
    *error = std::string("unreadable depth cloud: ") + e.what();
    return false;
  }
  return true;
}

}  // namespace rugbot_victims

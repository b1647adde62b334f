// SPDX-License-Identifier: BSD-3-Clause
// Warm blobs in the thermal camera -> located victim detections (source THERMAL).
#include <memory>

#include <nodelet/nodelet.h>
#include <ros/ros.h>
#include <rugbot_common/guarded_callback.h>

#include "detection_publisher.h"
#include "rugbot_victims/thermal_detector.h"

namespace rugbot_victims {

using rugbot_common::guarded;

class ThermalDetectorNodelet : public nodelet::Nodelet {
 private:
  void onInit() override;
  void imageCb(const sensor_msgs::ImageConstPtr& msg);

  double horizontal_fov_ = 0.785;  // [rad] of the thermal camera
  double max_cloud_age_ = 0.3;     // [s]
  LocateParams locate_;  // where a blob is, from the depth behind it
  float confidence_ = 0.8f;
  ros::Subscriber image_sub_;
  ros::Publisher detection_pub_;
  std::unique_ptr<DepthSource> depth_;
  std::unique_ptr<ThermalDetector> detector_;
};

void ThermalDetectorNodelet::onInit() {
  ros::NodeHandle& nh = getNodeHandle();
  ros::NodeHandle& pnh = getPrivateNodeHandle();
  locate_ = locateParams(pnh);
  ThermalParams p;
  pnh.param("min_temperature", p.min_temperature, p.min_temperature);
  pnh.param("max_temperature", p.max_temperature, p.max_temperature);
  pnh.param("decoy_temperature", p.decoy_temperature, p.decoy_temperature);
  pnh.param("min_area", p.min_area, p.min_area);
  pnh.param("decoy_margin", p.decoy_margin, p.decoy_margin);
  pnh.param("horizontal_fov", horizontal_fov_, horizontal_fov_);
  try {
    detector_ = std::make_unique<ThermalDetector>(p);
    locate_.validate();
    if (!(horizontal_fov_ > 0.0 && horizontal_fov_ < M_PI)) throw std::invalid_argument("horizontal_fov must be in (0, pi)");
  } catch (const std::exception& e) {
    NODELET_FATAL("thermal_detector: bad parameter in %s: %s", pnh.getNamespace().c_str(), e.what());
    return;
  }
  depth_ = std::make_unique<DepthSource>(nh);
  detection_pub_ = nh.advertise<rugbot_msgs::VictimDetection>("victim_detections", 10);
  image_sub_ = nh.subscribe<sensor_msgs::Image>(
      "thermal/image_raw", 2, guarded("thermal_detector: thermal/image_raw", &ThermalDetectorNodelet::imageCb, this));
}

void ThermalDetectorNodelet::imageCb(const sensor_msgs::ImageConstPtr& msg) {
  std::string problem = imageProblem(*msg);
  std::vector<Blob> blobs;
  if (problem.empty()) {
    try {
      blobs = detector_->detect(toMat(msg, true));
    } catch (const std::exception& e) {
      problem = e.what();
    }
  }
  if (!problem.empty()) {
    NODELET_WARN_THROTTLE(10.0, "thermal_detector: thermal/image_raw refused: %s", problem.c_str());
    return;
  }
  const Pinhole camera = Pinhole::fromFov(static_cast<int>(msg->width), static_cast<int>(msg->height), horizontal_fov_);
  for (const Blob& b : blobs) {
    std::string why;
    if (!publishLocated(detection_pub_, depth_->depth, max_cloud_age_, msg, camera, b, rugbot_msgs::VictimDetection::THERMAL,
                        confidence_, static_cast<float>(b.temperature), locate_, &why))
      NODELET_WARN_THROTTLE(5.0, "thermal_detector: a warm blob (%.1f deg C) not placed: %s", b.temperature, why.c_str());
  }
}

}  // namespace rugbot_victims

#include <pluginlib/class_list_macros.hpp>
PLUGINLIB_EXPORT_CLASS(rugbot_victims::ThermalDetectorNodelet, nodelet::Nodelet)

// SPDX-License-Identifier: BSD-3-Clause
// Webcam motion while the robot stands still -> located victim detections (source MOTION).
#include <cmath>
#include <memory>
#include <mutex>

#include <nav_msgs/Odometry.h>
#include <nodelet/nodelet.h>
#include <ros/ros.h>
#include <rugbot_common/guarded_callback.h>
#include <std_msgs/Float64.h>

#include "detection_publisher.h"
#include "rugbot_victims/motion_detector.h"

namespace rugbot_victims {

using rugbot_common::guarded;

class MotionDetectorNodelet : public nodelet::Nodelet {
 private:
  void onInit() override;
  void imageCb(const sensor_msgs::ImageConstPtr& msg);
  void odomCb(const nav_msgs::Odometry::ConstPtr& msg);

  double horizontal_fov_ = 1.047;  // [rad] of the webcam (the simulator's; a CameraInfo would be better)
  double still_speed_ = 0.02, still_turn_ = 0.03;  // [m/s], [rad/s] below these the robot stands
  double max_cloud_age_ = 0.3;  // [s]
  LocateParams locate_;  // where a blob is, from the depth behind it
  float confidence_ = 0.7f;
  ros::Subscriber image_sub_, odom_sub_;
  ros::Publisher detection_pub_, still_time_pub_;
  std::unique_ptr<DepthSource> depth_;
  std::mutex mutex_;
  std::unique_ptr<MotionDetector> detector_;
  bool still_ = false;
};

void MotionDetectorNodelet::onInit() {
  ros::NodeHandle& nh = getNodeHandle();
  ros::NodeHandle& pnh = getPrivateNodeHandle();
  locate_ = locateParams(pnh);
  MotionParams p;
  double rate = 5.0;
  pnh.param("work_width", p.work_width, p.work_width);
  pnh.param("calibration_frames", p.calibration_frames, p.calibration_frames);
  pnh.param("k_sigma", p.k_sigma, p.k_sigma);
  pnh.param("min_threshold", p.min_threshold, p.min_threshold);
  pnh.param("min_area", p.min_area, p.min_area);
  pnh.param("confirm_frames", p.confirm_frames, p.confirm_frames);
  pnh.param("max_jump", p.max_jump, p.max_jump);
  pnh.param("max_gap", p.max_gap, p.max_gap);
  pnh.param("horizontal_fov", horizontal_fov_, horizontal_fov_);
  pnh.param("still_speed", still_speed_, still_speed_);
  pnh.param("still_turn", still_turn_, still_turn_);
  pnh.param("frame_rate", rate, rate);
  try {
    detector_ = std::make_unique<MotionDetector>(p);
    locate_.validate();
    if (!(horizontal_fov_ > 0.0 && horizontal_fov_ < M_PI)) throw std::invalid_argument("horizontal_fov must be in (0, pi)");
    if (!(rate > 0.0)) throw std::invalid_argument("frame_rate must be > 0");
  } catch (const std::exception& e) {
    NODELET_FATAL("motion_detector: bad parameter in %s: %s", pnh.getNamespace().c_str(), e.what());
    return;
  }
  depth_ = std::make_unique<DepthSource>(nh);
  detection_pub_ = nh.advertise<rugbot_msgs::VictimDetection>("victim_detections", 10);
  // How long autonomy must keep the robot still for the detector to see a victim.
  still_time_pub_ = nh.advertise<std_msgs::Float64>("victims/motion_still_time", 1, /*latch=*/true);
  std_msgs::Float64 t;
  t.data = detector_->stillTimeNeeded(rate);
  still_time_pub_.publish(t);
  odom_sub_ = nh.subscribe<nav_msgs::Odometry>(
      "odom", 10, guarded("motion_detector: odom", &MotionDetectorNodelet::odomCb, this));
  image_sub_ = nh.subscribe<sensor_msgs::Image>(
      "camera/image_raw", 2, guarded("motion_detector: camera/image_raw", &MotionDetectorNodelet::imageCb, this));
}

void MotionDetectorNodelet::odomCb(const nav_msgs::Odometry::ConstPtr& msg) {
  const bool still = std::abs(msg->twist.twist.linear.x) < still_speed_ && std::abs(msg->twist.twist.angular.z) < still_turn_;
  std::lock_guard<std::mutex> lock(mutex_);
  if (!still) detector_->reset();  // the scene moves with the robot: start over once it stops
  still_ = still;
}

void MotionDetectorNodelet::imageCb(const sensor_msgs::ImageConstPtr& msg) {
  const std::string problem = imageProblem(*msg);
  if (!problem.empty()) {
    NODELET_WARN_THROTTLE(10.0, "motion_detector: camera/image_raw refused: %s", problem.c_str());
    return;
  }
  MotionResult r;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (!still_) return;
    try {
      r = detector_->process(toMat(msg, false));
    } catch (const std::exception& e) {
      NODELET_WARN_THROTTLE(10.0, "motion_detector: camera/image_raw refused: %s", e.what());
      return;
    }
  }
  if (!r.victim) return;
  std::string why;
  const Pinhole camera = Pinhole::fromFov(static_cast<int>(msg->width), static_cast<int>(msg->height), horizontal_fov_);
  if (!publishLocated(detection_pub_, depth_->depth, max_cloud_age_, msg, camera, r.victim_blob,
                      rugbot_msgs::VictimDetection::MOTION, confidence_, NAN, locate_, &why))
    NODELET_WARN_THROTTLE(5.0, "motion_detector: motion seen but not placed: %s", why.c_str());
}

}  // namespace rugbot_victims

#include <pluginlib/class_list_macros.hpp>
PLUGINLIB_EXPORT_CLASS(rugbot_victims::MotionDetectorNodelet, nodelet::Nodelet)

// SPDX-License-Identifier: BSD-3-Clause
// Analyses the sensors into the Situation, published at the front laser's rate: front-laser
// obstacles, Stuck from odometry, RollPitch from the gyro, MotorsStalling from motor_status.
#include <cmath>
#include <memory>
#include <mutex>

#include <nav_msgs/Odometry.h>
#include <nodelet/nodelet.h>
#include <ros/ros.h>
#include <rugbot_msgs/MotorStatus.h>
#include <rugbot_msgs/Situation.h>
#include <rugbot_msgs/TrackCommand.h>
#include <sensor_msgs/Imu.h>
#include <sensor_msgs/LaserScan.h>
#include <tf2/LinearMath/Matrix3x3.h>
#include <tf2/LinearMath/Quaternion.h>

#include "rugbot_perception/conversions.h"
#include "rugbot_perception/front_laser_severity.h"
#include "rugbot_perception/situation_builder.h"
#include "rugbot_perception/stuck_detector.h"

namespace rugbot_perception {

class SituationNodelet : public nodelet::Nodelet {
 private:
  void onInit() override;
  void frontScanCb(const sensor_msgs::LaserScan::ConstPtr& msg);
  void odomCb(const nav_msgs::Odometry::ConstPtr& msg);
  void imuCb(const sensor_msgs::Imu::ConstPtr& msg);
  void motorCb(const rugbot_msgs::MotorStatus::ConstPtr& msg);
  void trackCmdCb(const rugbot_msgs::TrackCommand::ConstPtr& msg);

  double min_drive_speed_ = 0.05;  // [m/s] below this command the robot is not trying to move

  ros::Subscriber front_sub_, odom_sub_, imu_sub_, motor_sub_, cmd_sub_;
  ros::Publisher situation_pub_;
  std::unique_ptr<FrontLaserSeverity> front_;
  std::unique_ptr<SituationBuilder> builder_;
  std::unique_ptr<AttitudeMonitor> attitude_monitor_;

  std::mutex mutex_;  // guards what the sensor callbacks leave for the scan callback
  std::unique_ptr<StuckDetector> stuck_;
  bool driving_ = false;
  AttitudeSeverity attitude_;
  bool stall_left_ = false, stall_right_ = false, stall_flipper_ = false;
};

namespace {
FrontLaserParams loadFrontLaserParams(const ros::NodeHandle& nh) {
  FrontLaserParams p;
  nh.param("f_right_min", p.f_right_min, p.f_right_min);
  nh.param("f_right_max", p.f_right_max, p.f_right_max);
  nh.param("f_front_min", p.f_front_min, p.f_front_min);
  nh.param("f_front_max", p.f_front_max, p.f_front_max);
  nh.param("f_left_min", p.f_left_min, p.f_left_min);
  nh.param("f_left_max", p.f_left_max, p.f_left_max);
  nh.param("d_min", p.d_min, p.d_min);
  nh.param("d_max", p.d_max, p.d_max);
  nh.param("d_ignore_side", p.d_ignore_side, p.d_ignore_side);
  nh.param("d_sd", p.d_sd, p.d_sd);
  nh.param("d_shd", p.d_shd, p.d_shd);
  nh.param("d_side_max", p.d_side_max, p.d_side_max);
  return p;
}

StuckParams loadStuckParams(const ros::NodeHandle& nh) {
  StuckParams p;
  int window = static_cast<int>(p.window);
  nh.param("sample_period", p.sample_period, p.sample_period);
  nh.param("window", window, window);
  nh.param("min_translation", p.min_translation, p.min_translation);
  nh.param("min_rotation", p.min_rotation, p.min_rotation);
  if (window < 0) throw std::invalid_argument("stuck/window must be >= 2");
  p.window = static_cast<std::size_t>(window);
  return p;
}

AttitudeParams loadAttitudeParams(const ros::NodeHandle& nh) {
  AttitudeParams p;
  nh.param("roll_warn", p.roll_warn, p.roll_warn);
  nh.param("roll_max", p.roll_max, p.roll_max);
  nh.param("pitch_warn", p.pitch_warn, p.pitch_warn);
  nh.param("pitch_max", p.pitch_max, p.pitch_max);
  return p;
}

/** Yaw of an orientation, and roll and pitch where wanted [rad]. */
double rollPitchYaw(const geometry_msgs::Quaternion& q, double* roll = nullptr, double* pitch = nullptr) {
  double r, p, y;
  tf2::Matrix3x3(tf2::Quaternion(q.x, q.y, q.z, q.w)).getRPY(r, p, y);
  if (roll) *roll = r;
  if (pitch) *pitch = p;
  return y;
}

SituationParams loadSituationParams(const ros::NodeHandle& nh) {
  SituationParams p;
  for (std::size_t i = 0; i < kNumFlags; ++i)
    nh.param(flagName(static_cast<Flag>(i)), p.priorities[i], p.priorities[i]);
  return p;
}
}  // namespace

void SituationNodelet::onInit() {
  ros::NodeHandle& nh = getNodeHandle();
  ros::NodeHandle& pnh = getPrivateNodeHandle();
  try {
    front_ = std::make_unique<FrontLaserSeverity>(
        loadFrontLaserParams(ros::NodeHandle(pnh, "front_laser")));
    builder_ = std::make_unique<SituationBuilder>(
        loadSituationParams(ros::NodeHandle(pnh, "priorities")));
    stuck_ = std::make_unique<StuckDetector>(loadStuckParams(ros::NodeHandle(pnh, "stuck")));
    attitude_monitor_ =
        std::make_unique<AttitudeMonitor>(loadAttitudeParams(ros::NodeHandle(pnh, "attitude")));
    pnh.param("stuck/min_drive_speed", min_drive_speed_, min_drive_speed_);
  } catch (const std::exception& e) {
    NODELET_FATAL("situation: bad parameter in %s: %s; no situation will be published",
                  pnh.getNamespace().c_str(), e.what());
    return;
  }
  situation_pub_ = nh.advertise<rugbot_msgs::Situation>("situation", 10);
  front_sub_ = nh.subscribe("scan_front", 5, &SituationNodelet::frontScanCb, this);
  odom_sub_ = nh.subscribe("odom", 10, &SituationNodelet::odomCb, this);
  imu_sub_ = nh.subscribe("imu/data", 10, &SituationNodelet::imuCb, this);
  motor_sub_ = nh.subscribe("motor_status", 10, &SituationNodelet::motorCb, this);
  cmd_sub_ = nh.subscribe("track_cmd", 10, &SituationNodelet::trackCmdCb, this);
}

void SituationNodelet::trackCmdCb(const rugbot_msgs::TrackCommand::ConstPtr& msg) {
  std::lock_guard<std::mutex> lock(mutex_);
  // A robot that is not asked to move is standing, not stuck: restart the window.
  driving_ = std::abs(msg->left) >= min_drive_speed_ || std::abs(msg->right) >= min_drive_speed_;
  if (!driving_) stuck_->reset();
}

void SituationNodelet::odomCb(const nav_msgs::Odometry::ConstPtr& msg) {
  const double yaw = rollPitchYaw(msg->pose.pose.orientation);
  std::lock_guard<std::mutex> lock(mutex_);
  if (driving_)
    stuck_->addOdometry(msg->header.stamp.toSec(), msg->pose.pose.position.x,
                        msg->pose.pose.position.y, yaw);
}

void SituationNodelet::imuCb(const sensor_msgs::Imu::ConstPtr& msg) {
  double roll, pitch;
  rollPitchYaw(msg->orientation, &roll, &pitch);
  const AttitudeSeverity a = attitude_monitor_->evaluate(roll, pitch);
  std::lock_guard<std::mutex> lock(mutex_);
  attitude_ = a;
}

void SituationNodelet::motorCb(const rugbot_msgs::MotorStatus::ConstPtr& msg) {
  std::lock_guard<std::mutex> lock(mutex_);
  stall_left_ = msg->left_stalled;
  stall_right_ = msg->right_stalled;
  stall_flipper_ = msg->flipper_stalled;
}

void SituationNodelet::frontScanCb(const sensor_msgs::LaserScan::ConstPtr& msg) {
  const FrontSeverities front = front_->compute(fromMsg(*msg));
  if (front.error)
    NODELET_WARN_THROTTLE(10.0, "situation: scan_front has a sector without valid beams (%zu beams); "
                          "treating it as blocked", msg->ranges.size());
  Situation s = builder_->empty();
  SituationBuilder::applyFrontLaser(front, &s);
  {
    std::lock_guard<std::mutex> lock(mutex_);
    SituationBuilder::applyStuck(stuck_->stuck(), &s);
    SituationBuilder::applyAttitude(attitude_, &s);
    SituationBuilder::applyStall(stall_left_, stall_right_, stall_flipper_, &s);
  }
  std_msgs::Header header = msg->header;
  header.frame_id = "base_link";
  situation_pub_.publish(toMsg(s, header));
}

}  // namespace rugbot_perception

#include <pluginlib/class_list_macros.hpp>
PLUGINLIB_EXPORT_CLASS(rugbot_perception::SituationNodelet, nodelet::Nodelet)

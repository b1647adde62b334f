// SPDX-License-Identifier: BSD-3-Clause
// A tracked base without physics: takes track_cmd / cmd_vel, publishes odom, tf odom->base_link
// and the flipper joint states. With publish_clock it also owns /clock and steps simulated time
// itself, which makes it a deterministic stand-in robot for tests.
#include <atomic>
#include <chrono>
#include <memory>
#include <mutex>
#include <thread>

#include <geometry_msgs/TransformStamped.h>
#include <geometry_msgs/Twist.h>
#include <nav_msgs/Odometry.h>
#include <nodelet/nodelet.h>
#include <ros/ros.h>
#include <rosgraph_msgs/Clock.h>
#include <rugbot_common/guarded_callback.h>
#include <sensor_msgs/JointState.h>
#include <tf2/LinearMath/Quaternion.h>
#include <tf2_ros/transform_broadcaster.h>

#include "rugbot_driver/kinematic_base.h"
#include "rugbot_msgs/TrackCommand.h"

namespace rugbot_driver {

using rugbot_common::guarded;

class KinematicBaseNodelet : public nodelet::Nodelet {
 public:
  ~KinematicBaseNodelet() override {
    running_ = false;
    if (clock_thread_.joinable()) clock_thread_.join();
  }

 private:
  void onInit() override;
  void trackCmdCb(const rugbot_msgs::TrackCommand::ConstPtr& msg);
  void cmdVelCb(const geometry_msgs::Twist::ConstPtr& msg);
  void setTarget(const TrackSpeeds& target);
  void update(const ros::Time& now, double dt);
  void clockLoop();

  // Parameters
  std::string odom_frame_ = "odom";
  std::string base_frame_ = "base_link";
  double rate_ = 50.0;             // [Hz] odometry and tf
  double cmd_timeout_ = 0.5;       // [s] without a command, the tracks stop
  bool publish_clock_ = false;
  double real_time_factor_ = 1.0;  // with publish_clock; 0 = as fast as possible

  // ROS communication
  ros::Subscriber track_cmd_sub_, cmd_vel_sub_;
  ros::Publisher odom_pub_, joint_pub_, clock_pub_;
  std::unique_ptr<tf2_ros::TransformBroadcaster> tf_pub_;
  ros::Timer timer_;

  // Processing state, guarded by mutex_ (callbacks and the clock thread)
  std::mutex mutex_;
  std::unique_ptr<KinematicBase> base_;
  ros::Time last_cmd_;
  bool have_cmd_ = false;

  std::thread clock_thread_;
  std::atomic<bool> running_{false};
};

void KinematicBaseNodelet::onInit() {
  ros::NodeHandle& nh = getNodeHandle();
  ros::NodeHandle& pnh = getPrivateNodeHandle();
  KinematicBaseParams p;
  pnh.param("odom_frame", odom_frame_, odom_frame_);
  pnh.param("base_frame", base_frame_, base_frame_);
  pnh.param("rate", rate_, rate_);
  pnh.param("cmd_timeout", cmd_timeout_, cmd_timeout_);
  pnh.param("publish_clock", publish_clock_, publish_clock_);
  pnh.param("real_time_factor", real_time_factor_, real_time_factor_);
  pnh.param("track_separation", p.drive.track_separation, p.drive.track_separation);
  pnh.param("max_track_speed", p.drive.max_track_speed, p.drive.max_track_speed);
  pnh.param("max_track_accel", p.max_track_accel, p.max_track_accel);
  pnh.param("flipper_speed", p.flipper_speed, p.flipper_speed);
  try {
    if (!(rate_ > 0.0 && rate_ <= 1000.0)) throw std::invalid_argument("rate must be in (0, 1000] Hz");
    if (!(real_time_factor_ >= 0.0)) throw std::invalid_argument("real_time_factor must be >= 0");
    base_ = std::make_unique<KinematicBase>(p);
  } catch (const std::exception& e) {
    NODELET_FATAL("kinematic_base: bad parameter: %s; the base stays unpowered", e.what());
    return;
  }

  odom_pub_ = nh.advertise<nav_msgs::Odometry>("odom", 10);
  joint_pub_ = nh.advertise<sensor_msgs::JointState>("joint_states", 10);
  tf_pub_ = std::make_unique<tf2_ros::TransformBroadcaster>();
  track_cmd_sub_ = nh.subscribe<rugbot_msgs::TrackCommand>(
      "track_cmd", 1, guarded("base: track_cmd", &KinematicBaseNodelet::trackCmdCb, this));
  cmd_vel_sub_ = nh.subscribe<geometry_msgs::Twist>(
      "cmd_vel", 1, guarded("base: cmd_vel", &KinematicBaseNodelet::cmdVelCb, this));

  if (publish_clock_) {
    clock_pub_ = nh.advertise<rosgraph_msgs::Clock>("/clock", 10);
    running_ = true;
    clock_thread_ = std::thread(&KinematicBaseNodelet::clockLoop, this);
  } else {
    timer_ = nh.createTimer(ros::Duration(1.0 / rate_), guarded("base: step", [this](const ros::TimerEvent& e) {
      const double dt = e.last_real.isZero() ? 0.0 : (e.current_real - e.last_real).toSec();
      update(e.current_real, dt);
    }));
  }
}

void KinematicBaseNodelet::setTarget(const TrackSpeeds& target) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (!base_) return;
  if (base_->command(target))
    NODELET_WARN_THROTTLE(5.0, "kinematic_base: command (%g, %g, %g) clamped to the base's limits",
                          target.left, target.right, target.flipper);
  last_cmd_ = ros::Time::now();
  have_cmd_ = true;
}

void KinematicBaseNodelet::trackCmdCb(const rugbot_msgs::TrackCommand::ConstPtr& msg) {
  setTarget(TrackSpeeds{msg->left, msg->right, msg->flipper});
}

void KinematicBaseNodelet::cmdVelCb(const geometry_msgs::Twist::ConstPtr& msg) {
  double flipper;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (!base_) return;
    flipper = base_->speeds().flipper;
  }
  setTarget(base_->drive().fromTwist(BodyTwist{msg->linear.x, msg->angular.z}, flipper));
}

void KinematicBaseNodelet::update(const ros::Time& now, double dt) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (!base_) return;
  if (have_cmd_ && (now - last_cmd_).toSec() > cmd_timeout_) {
    // Deadman: a silent commander must not leave the robot driving.
    base_->command(TrackSpeeds{0.0, 0.0, base_->speeds().flipper});
    have_cmd_ = false;
  }
  base_->step(dt);
  const Pose2D& pose = base_->pose();
  const BodyTwist twist = base_->twist();
  tf2::Quaternion q;
  q.setRPY(0.0, 0.0, pose.yaw);

  geometry_msgs::TransformStamped tf;
  tf.header.stamp = now;
  tf.header.frame_id = odom_frame_;
  tf.child_frame_id = base_frame_;
  tf.transform.translation.x = pose.x;
  tf.transform.translation.y = pose.y;
  tf.transform.rotation.x = q.x();
  tf.transform.rotation.y = q.y();
  tf.transform.rotation.z = q.z();
  tf.transform.rotation.w = q.w();
  tf_pub_->sendTransform(tf);

  nav_msgs::Odometry odom;
  odom.header = tf.header;
  odom.child_frame_id = base_frame_;
  odom.pose.pose.position.x = pose.x;
  odom.pose.pose.position.y = pose.y;
  odom.pose.pose.orientation = tf.transform.rotation;
  odom.twist.twist.linear.x = twist.linear;
  odom.twist.twist.angular.z = twist.angular;
  odom_pub_.publish(odom);

  sensor_msgs::JointState js;
  js.header.stamp = now;
  js.name = {"flipper_left_joint", "flipper_right_joint"};
  js.position = {base_->speeds().flipper, base_->speeds().flipper};
  joint_pub_.publish(js);
}

void KinematicBaseNodelet::clockLoop() {
  // Simulated time advances in fixed steps; commands arrive between steps, so a run is
  // reproducible for a given command sequence.
  const double step = 1.0 / rate_;
  ros::Time now(1.0);  // start at t = 1 s: ros::Time(0) means "no time yet" to many nodes
  auto next = std::chrono::steady_clock::now();
  bool first = true;
  const auto step_once = guarded("base: step", [this](const ros::Time& t, double dt) { update(t, dt); });
  while (running_ && ros::ok()) {
    rosgraph_msgs::Clock clock;
    clock.clock = now;
    clock_pub_.publish(clock);
    step_once(now, first ? 0.0 : step);
    first = false;
    now += ros::Duration(step);
    if (real_time_factor_ > 0.0) {
      next += std::chrono::microseconds(static_cast<int64_t>(1e6 * step / real_time_factor_));
      std::this_thread::sleep_until(next);
    } else {
      std::this_thread::yield();
    }
  }
}

}  // namespace rugbot_driver

#include <pluginlib/class_list_macros.hpp>
PLUGINLIB_EXPORT_CLASS(rugbot_driver::KinematicBaseNodelet, nodelet::Nodelet)

// SPDX-License-Identifier: BSD-3-Clause
// The CubeSystem base driver: track_cmd / cmd_vel down the serial line at a fixed rate (zero
// after 0.5 s without a command, on a steady clock), odometry from the belt encoders with the
// gyro's heading, motor_status and diagnostics up. The port is reopened with backoff when lost.
#include <cmath>
#include <memory>
#include <mutex>

#include <diagnostic_msgs/DiagnosticArray.h>
#include <geometry_msgs/TransformStamped.h>
#include <geometry_msgs/Twist.h>
#include <nav_msgs/Odometry.h>
#include <nodelet/nodelet.h>
#include <ros/ros.h>
#include <rugbot_common/guarded_callback.h>
#include <rugbot_msgs/MotorStatus.h>
#include <rugbot_msgs/TrackCommand.h>
#include <sensor_msgs/Imu.h>
#include <sensor_msgs/JointState.h>
#include <tf2/LinearMath/Matrix3x3.h>
#include <tf2/LinearMath/Quaternion.h>
#include <tf2_ros/transform_broadcaster.h>

#include "rugbot_driver/cube/cube_link.h"
#include "rugbot_driver/cube/serial_port.h"
#include "rugbot_driver/cube/tick_odometry.h"
#include "rugbot_driver/track_drive.h"
#include "rugbot_driver/track_odometry.h"

namespace rugbot_driver {

using rugbot_common::guarded;

class CubeDriverNodelet : public nodelet::Nodelet {
 public:
  ~CubeDriverNodelet() override { link_.reset(); }  // stop the link's thread before the publishers go

 private:
  void onInit() override;
  void setCommand(TrackSpeeds speeds);
  void onOdometry(const cube::Odometry& m);
  void onStatus(const cube::Status& m);
  void onLink(bool connected, const std::string& why);
  void publishDiagnostics();

  std::string port_, odom_frame_ = "odom", base_frame_ = "base_link";
  int baud_ = 115200;
  bool publish_tf_ = true;
  double imu_timeout_ = 0.5;  // [s] an older gyro heading is not used: the tracks' own is

  ros::Subscriber track_cmd_sub_, cmd_vel_sub_, imu_sub_;
  ros::Publisher odom_pub_, joint_pub_, motor_pub_, diag_pub_;
  std::unique_ptr<tf2_ros::TransformBroadcaster> tf_pub_;
  ros::WallTimer diag_timer_;
  std::unique_ptr<TrackDrive> drive_;

  std::mutex mutex_;  // the link's thread (odometry, status) against the ROS callbacks
  double flipper_ = 0.0;
  ros::Time imu_stamp_;
  double imu_yaw_ = 0.0, imu_pitch_ = 0.0, track_yaw_ = 0.0;
  cube::TickOdometry ticks_;
  TrackOdometry odometry_;
  cube::Status status_;
  std::unique_ptr<cube::CubeLink> link_;
};

void CubeDriverNodelet::onInit() {
  ros::NodeHandle& nh = getNodeHandle();
  ros::NodeHandle& pnh = getPrivateNodeHandle();
  cube::CubeLinkParams lp;
  TrackDriveParams dp;
  try {
    if (!pnh.getParam("port", port_) || port_.empty())
      throw std::invalid_argument("~port is required: the Cube's serial device, e.g. /dev/ttyUSB0");
    pnh.param("baud", baud_, baud_);
    const auto& bauds = cube::SerialPort::supportedBauds();
    if (std::find(bauds.begin(), bauds.end(), baud_) == bauds.end())
      throw std::invalid_argument("~baud " + std::to_string(baud_) + " is not a serial speed (115200, 230400, ...)");
    pnh.param("send_rate", lp.send_rate, lp.send_rate);
    pnh.param("deadman", lp.deadman, lp.deadman);
    pnh.param("silence_timeout", lp.silence_timeout, lp.silence_timeout);
    pnh.param("odom_frame", odom_frame_, odom_frame_);
    pnh.param("base_frame", base_frame_, base_frame_);
    pnh.param("publish_tf", publish_tf_, publish_tf_);
    pnh.param("track_separation", dp.track_separation, dp.track_separation);
    pnh.param("max_track_speed", dp.max_track_speed, dp.max_track_speed);
    lp.validate();
    drive_ = std::make_unique<TrackDrive>(dp);
  } catch (const std::exception& e) {
    NODELET_FATAL("cube: bad parameter in %s: %s; the base is not driven", pnh.getNamespace().c_str(), e.what());
    return;
  }
  tf_pub_ = std::make_unique<tf2_ros::TransformBroadcaster>();
  odom_pub_ = nh.advertise<nav_msgs::Odometry>("odom", 20);
  joint_pub_ = nh.advertise<sensor_msgs::JointState>("joint_states", 20);
  motor_pub_ = nh.advertise<rugbot_msgs::MotorStatus>("motor_status", 10);
  diag_pub_ = nh.advertise<diagnostic_msgs::DiagnosticArray>("/diagnostics", 5);
  track_cmd_sub_ = nh.subscribe<rugbot_msgs::TrackCommand>("track_cmd", 1, guarded("cube: track_cmd", [this](const auto& m) {
    setCommand(TrackSpeeds{m->left, m->right, m->flipper});
  }));
  cmd_vel_sub_ = nh.subscribe<geometry_msgs::Twist>("cmd_vel", 1, guarded("cube: cmd_vel", [this](const auto& m) {
    double flipper;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      flipper = flipper_;
    }
    setCommand(drive_->fromTwist(BodyTwist{m->linear.x, m->angular.z}, flipper));  // flippers stay
  }));
  imu_sub_ = nh.subscribe<sensor_msgs::Imu>("imu/data", 10, guarded("cube: imu/data", [this](const auto& m) {
    double roll, pitch, yaw;
    tf2::Matrix3x3(tf2::Quaternion(m->orientation.x, m->orientation.y, m->orientation.z, m->orientation.w))
        .getRPY(roll, pitch, yaw);
    std::lock_guard<std::mutex> lock(mutex_);
    imu_yaw_ = yaw;
    imu_pitch_ = pitch;
    imu_stamp_ = ros::Time::now();
  }));
  cube::CubeLink::Callbacks callbacks;
  // These run on the link's own thread, where an escaping exception would end the process.
  callbacks.odometry = guarded("cube: odometry", [this](const cube::Odometry& m) { onOdometry(m); });
  callbacks.status = guarded("cube: status", [this](const cube::Status& m) { onStatus(m); });
  callbacks.error = guarded("cube: error reply", [this](const cube::ErrorReply& e) {
    NODELET_WARN_THROTTLE(5.0, "cube: the Cube refused a frame (type 0x%02x, sequence %u): error %u", e.type,
                          e.sequence, static_cast<unsigned>(e.code));
  });
  callbacks.link = guarded("cube: link", [this](bool up, const std::string& why) { onLink(up, why); });
  const std::string port = port_;
  const int baud = baud_;
  link_ = std::make_unique<cube::CubeLink>(
      lp, [port, baud] { return std::make_unique<cube::SerialPort>(port, baud); }, callbacks);
  diag_timer_ = nh.createWallTimer(ros::WallDuration(1.0),
                                   guarded("cube: diagnostics", [this](const ros::WallTimerEvent&) { publishDiagnostics(); }));
}

void CubeDriverNodelet::setCommand(TrackSpeeds speeds) {
  double flipper;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    flipper = flipper_;
  }
  if (drive_->clamp(&speeds, flipper))
    NODELET_WARN_THROTTLE(5.0, "cube: command clamped to the base's limits (%.2f, %.2f m/s, flipper %.2f rad)",
                          speeds.left, speeds.right, speeds.flipper);
  link_->command(speeds);
}

void CubeDriverNodelet::onLink(bool connected, const std::string& why) {
  if (connected) {
    NODELET_INFO("cube: connected to %s at %d baud", port_.c_str(), baud_);
  } else {
    NODELET_ERROR("cube: no Cube on %s: %s; reopening with backoff", port_.c_str(), why.c_str());
  }
  std::lock_guard<std::mutex> lock(mutex_);
  ticks_.reset();  // the Cube may have restarted: its counters are not comparable
}

void CubeDriverNodelet::onOdometry(const cube::Odometry& m) {
  const ros::Time now = ros::Time::now();
  cube::BeltSpeeds v;
  std::lock_guard<std::mutex> lock(mutex_);
  flipper_ = m.flipper_mrad / 1000.0;
  if (!ticks_.update(m, &v)) return;
  // Heading from the gyro as the paper's Rugbot does; without a recent gyro, from the tracks.
  track_yaw_ += (v.right - v.left) / drive_->params().track_separation * v.dt;
  const bool gyro = !imu_stamp_.isZero() && (now - imu_stamp_).toSec() < imu_timeout_;
  if (!gyro) NODELET_WARN_THROTTLE(10.0, "cube: no imu/data: heading from the tracks, which slip when turning");
  odometry_.update(v.left, v.right, gyro ? imu_yaw_ : track_yaw_, gyro ? imu_pitch_ : 0.0, v.dt);

  tf2::Quaternion q;
  q.setRPY(0.0, 0.0, odometry_.yaw());
  geometry_msgs::TransformStamped tf;
  tf.header.stamp = now;
  tf.header.frame_id = odom_frame_;
  tf.child_frame_id = base_frame_;
  tf.transform.translation.x = odometry_.x();
  tf.transform.translation.y = odometry_.y();
  tf.transform.rotation.x = q.x(), tf.transform.rotation.y = q.y();
  tf.transform.rotation.z = q.z(), tf.transform.rotation.w = q.w();
  if (publish_tf_) tf_pub_->sendTransform(tf);
  nav_msgs::Odometry odom;
  odom.header = tf.header;
  odom.child_frame_id = base_frame_;
  odom.pose.pose.position.x = odometry_.x();
  odom.pose.pose.position.y = odometry_.y();
  odom.pose.pose.orientation = tf.transform.rotation;
  odom.twist.twist.linear.x = odometry_.linear();
  odom.twist.twist.angular.z = odometry_.angular();
  odom_pub_.publish(odom);
  sensor_msgs::JointState js;
  js.header.stamp = now;
  js.name = {"flipper_left_joint", "flipper_right_joint"};
  js.position = {flipper_, flipper_};
  joint_pub_.publish(js);
}

void CubeDriverNodelet::onStatus(const cube::Status& s) {
  namespace f = cube::status_flags;
  rugbot_msgs::MotorStatus m;
  m.header.stamp = ros::Time::now();
  m.left_current = s.left_ma / 1000.0f;
  m.right_current = s.right_ma / 1000.0f;
  m.flipper_current = s.flipper_ma / 1000.0f;
  m.left_stalled = s.flags & f::kLeftStalled;
  m.right_stalled = s.flags & f::kRightStalled;
  m.flipper_stalled = s.flags & f::kFlipperStalled;
  m.battery_voltage = s.battery_mv / 1000.0f;
  m.emergency_stop = s.flags & f::kEmergencyStop;
  m.error_code = static_cast<uint16_t>(s.error);
  motor_pub_.publish(m);
  std::lock_guard<std::mutex> lock(mutex_);
  status_ = s;
}

void CubeDriverNodelet::publishDiagnostics() {
  const cube::LinkStats st = link_->stats();
  cube::Status status;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    status = status_;
  }
  diagnostic_msgs::DiagnosticStatus d;
  d.name = getName() + ": CubeSystem base";
  d.hardware_id = port_;
  if (!st.connected) {
    d.level = diagnostic_msgs::DiagnosticStatus::ERROR;
    d.message = "no Cube: " + st.last_error;
  } else if (status.flags & cube::status_flags::kEmergencyStop) {
    d.level = diagnostic_msgs::DiagnosticStatus::WARN;
    d.message = "emergency stop pressed";
  } else {
    d.level = diagnostic_msgs::DiagnosticStatus::OK;
    d.message = "connected";
  }
  auto kv = [&d](const std::string& k, const std::string& v) {
    diagnostic_msgs::KeyValue x;
    x.key = k;
    x.value = v;
    d.values.push_back(x);
  };
  kv("port", port_);
  kv("connects", std::to_string(st.connects));
  kv("losses", std::to_string(st.losses));
  kv("frames received", std::to_string(st.decoder.frames));
  kv("frames sent", std::to_string(st.frames_sent));
  kv("bad CRC", std::to_string(st.decoder.bad_crc));
  kv("bad length", std::to_string(st.decoder.bad_length));
  kv("bad version", std::to_string(st.decoder.bad_version));
  kv("unknown type", std::to_string(st.decoder.unknown_type));
  kv("bytes skipped", std::to_string(st.decoder.skipped_bytes));
  kv("battery [V]", std::to_string(status.battery_mv / 1000.0));
  kv("last error", st.last_error);
  diagnostic_msgs::DiagnosticArray a;
  a.header.stamp = ros::Time::now();
  a.status.push_back(d);
  diag_pub_.publish(a);
}

}  // namespace rugbot_driver

#include <pluginlib/class_list_macros.hpp>
PLUGINLIB_EXPORT_CLASS(rugbot_driver::CubeDriverNodelet, nodelet::Nodelet)

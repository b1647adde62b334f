// SPDX-License-Identifier: BSD-3-Clause
// The front laser's returns that are the ground: `scan` and `imu/data` -> `scan_level`, the same
// scan with every return that lies below the robot's ground plane (a ramp's foot seen from the
// ramp, the floor seen over a crest) replaced by +Inf (GroundReturns). The Situation and the
// autonomy read `scan_level`; the SLAM keeps the raw scan and skips tilted ones itself. Without
// an attitude or the laser's mount the scan passes unchanged, with a throttled warning.
#include <memory>
#include <mutex>
#include <string>

#include <nodelet/nodelet.h>
#include <ros/ros.h>
#include <rugbot_common/guarded_callback.h>
#include <sensor_msgs/Imu.h>
#include <sensor_msgs/LaserScan.h>
#include <tf2/LinearMath/Matrix3x3.h>
#include <tf2/LinearMath/Quaternion.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/transform_listener.h>

#include "rugbot_perception/conversions.h"
#include "rugbot_perception/ground_returns.h"

namespace rugbot_perception {

using rugbot_common::guarded;

class GroundFilterNodelet : public nodelet::Nodelet {
 private:
  void onInit() override;
  void imuCb(const sensor_msgs::Imu::ConstPtr& msg);
  void scanCb(const sensor_msgs::LaserScan::ConstPtr& msg);

  GroundReturnParams params_;
  std::string base_frame_ = "base_link";
  double imu_max_age_ = 0.5;  // [s] an older attitude is none
  std::unique_ptr<GroundReturns> ground_;  // once the laser's mount is known
  std::mutex mutex_;                       // the attitude, from the imu callback
  double roll_ = 0.0, pitch_ = 0.0;
  ros::Time imu_stamp_;
  std::unique_ptr<tf2_ros::Buffer> tf_buffer_;
  std::unique_ptr<tf2_ros::TransformListener> tf_listener_;
  ros::Subscriber scan_sub_, imu_sub_;
  ros::Publisher pub_;
};

void GroundFilterNodelet::onInit() {
  ros::NodeHandle& nh = getNodeHandle();
  ros::NodeHandle& pnh = getPrivateNodeHandle();
  pnh.param("margin", params_.margin, params_.margin);
  pnh.param("base_frame", base_frame_, base_frame_);
  pnh.param("imu_max_age", imu_max_age_, imu_max_age_);
  try {
    params_.validate();
    if (!(imu_max_age_ > 0.0)) throw std::invalid_argument("imu_max_age must be > 0");
  } catch (const std::exception& e) {
    NODELET_FATAL("ground_filter: bad parameter in %s: %s", pnh.getNamespace().c_str(), e.what());
    return;
  }
  tf_buffer_ = std::make_unique<tf2_ros::Buffer>();
  tf_listener_ = std::make_unique<tf2_ros::TransformListener>(*tf_buffer_, nh);
  pub_ = nh.advertise<sensor_msgs::LaserScan>("scan_level", 5);
  imu_sub_ = nh.subscribe<sensor_msgs::Imu>("imu/data", 10, guarded("ground_filter: imu/data", &GroundFilterNodelet::imuCb, this));
  scan_sub_ = nh.subscribe<sensor_msgs::LaserScan>("scan", 5, guarded("ground_filter: scan", &GroundFilterNodelet::scanCb, this));
}

void GroundFilterNodelet::imuCb(const sensor_msgs::Imu::ConstPtr& msg) {
  const auto& q = msg->orientation;
  double roll, pitch, yaw;
  tf2::Matrix3x3(tf2::Quaternion(q.x, q.y, q.z, q.w)).getRPY(roll, pitch, yaw);
  if (!std::isfinite(roll) || !std::isfinite(pitch)) return;
  std::lock_guard<std::mutex> lock(mutex_);
  roll_ = roll;
  pitch_ = pitch;
  imu_stamp_ = msg->header.stamp;
}

void GroundFilterNodelet::scanCb(const sensor_msgs::LaserScan::ConstPtr& msg) {
  if (!ground_) {
    try {
      const auto t = tf_buffer_->lookupTransform(base_frame_, msg->header.frame_id, ros::Time(0)).transform.translation;
      ground_ = std::make_unique<GroundReturns>(params_, PlanarLaserMount{t.x, t.z});
      NODELET_INFO("ground_filter: %s at %.2f m ahead, %.2f m up (from tf)", msg->header.frame_id.c_str(), t.x, t.z);
    } catch (const std::exception& e) {
      NODELET_WARN_THROTTLE(10.0, "ground_filter: no mount of %s in %s yet, the scan passes unchanged: %s",
                            msg->header.frame_id.c_str(), base_frame_.c_str(), e.what());
      pub_.publish(msg);
      return;
    }
  }
  double roll, pitch;
  ros::Time stamp;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    roll = roll_, pitch = pitch_, stamp = imu_stamp_;
  }
  if (stamp.isZero() || std::abs((msg->header.stamp - stamp).toSec()) > imu_max_age_) {
    NODELET_WARN_THROTTLE(10.0, "ground_filter: no attitude within %.1f s of the scan, it passes unchanged", imu_max_age_);
    pub_.publish(msg);
    return;
  }
  LaserScan scan = fromMsg(*msg);
  if (ground_->clear(&scan, roll, pitch) == 0) {
    pub_.publish(msg);
    return;
  }
  sensor_msgs::LaserScanPtr out(new sensor_msgs::LaserScan(*msg));
  out->ranges = scan.ranges;
  pub_.publish(out);
}

}  // namespace rugbot_perception

#include <pluginlib/class_list_macros.hpp>
PLUGINLIB_EXPORT_CLASS(rugbot_perception::GroundFilterNodelet, nodelet::Nodelet)

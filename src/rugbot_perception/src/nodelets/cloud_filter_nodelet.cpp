// SPDX-License-Identifier: BSD-3-Clause
// One depth sensor's filter chain: `points` (organised, sensor frame) -> `points_filtered` in the
// target frame (odom), moved with tf at the cloud's stamp. Bad clouds are refused with a
// throttled message; the next one is processed as usual.
#include <memory>
#include <string>

#include <nodelet/nodelet.h>
#include <pcl_conversions/pcl_conversions.h>
#include <ros/ros.h>
#include <rugbot_common/guarded_callback.h>
#include <sensor_msgs/PointCloud2.h>
#include <tf2_eigen/tf2_eigen.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/transform_listener.h>

#include "rugbot_perception/cloud_conversions.h"
#include "rugbot_perception/cloud_filter.h"

namespace rugbot_perception {

using rugbot_common::guarded;

class CloudFilterNodelet : public nodelet::Nodelet {
 private:
  void onInit() override;
  void cloudCb(const sensor_msgs::PointCloud2::ConstPtr& msg);

  std::string target_frame_ = "odom", base_frame_ = "base_link";
  double tf_timeout_ = 0.1;  // [s] to wait for the transform at the cloud's stamp
  std::unique_ptr<CloudFilter> filter_;
  std::unique_ptr<tf2_ros::Buffer> tf_buffer_;
  std::unique_ptr<tf2_ros::TransformListener> tf_listener_;
  ros::Subscriber sub_;
  ros::Publisher pub_;
};

void CloudFilterNodelet::onInit() {
  ros::NodeHandle& nh = getNodeHandle();
  ros::NodeHandle& pnh = getPrivateNodeHandle();
  CloudFilterParams p;
  pnh.param("min_range", p.min_range, p.min_range);
  pnh.param("max_range", p.max_range, p.max_range);
  pnh.param("jump_abs", p.jump_abs, p.jump_abs);
  pnh.param("jump_rel", p.jump_rel, p.jump_rel);
  pnh.param("min_support", p.min_support, p.min_support);
  pnh.param("voxel", p.voxel, p.voxel);
  std::vector<double> body_min, body_max;
  pnh.param("target_frame", target_frame_, target_frame_);
  pnh.param("base_frame", base_frame_, base_frame_);
  pnh.param("tf_timeout", tf_timeout_, tf_timeout_);
  try {
    if (pnh.getParam("body_min", body_min) && pnh.getParam("body_max", body_max)) {
      if (body_min.size() != 3 || body_max.size() != 3) throw std::invalid_argument("body_min and body_max need 3 values [m]");
      p.body = Eigen::AlignedBox3f(Eigen::Vector3f(body_min[0], body_min[1], body_min[2]),
                                   Eigen::Vector3f(body_max[0], body_max[1], body_max[2]));
    }
    filter_ = std::make_unique<CloudFilter>(p);
  } catch (const std::exception& e) {
    NODELET_FATAL("cloud_filter: bad parameter in %s: %s", pnh.getNamespace().c_str(), e.what());
    return;
  }
  tf_buffer_ = std::make_unique<tf2_ros::Buffer>();
  tf_listener_ = std::make_unique<tf2_ros::TransformListener>(*tf_buffer_, nh);
  pub_ = nh.advertise<sensor_msgs::PointCloud2>("points_filtered", 2);
  sub_ = nh.subscribe<sensor_msgs::PointCloud2>(
      "points", 2, guarded("cloud_filter: points", &CloudFilterNodelet::cloudCb, this));
}

void CloudFilterNodelet::cloudCb(const sensor_msgs::PointCloud2::ConstPtr& msg) {
  const std::string problem = cloudProblem(*msg);
  if (!problem.empty()) {
    NODELET_WARN_THROTTLE(10.0, "cloud_filter: %s refused: %s", sub_.getTopic().c_str(), problem.c_str());
    return;
  }
  Eigen::Isometry3f to_base, to_target;
  try {
    to_base = tf2::transformToEigen(tf_buffer_->lookupTransform(base_frame_, msg->header.frame_id, ros::Time(0))).cast<float>();
    to_target = tf2::transformToEigen(tf_buffer_->lookupTransform(target_frame_, msg->header.frame_id, msg->header.stamp,
                                                                  ros::Duration(tf_timeout_)))
                    .cast<float>();
  } catch (const tf2::TransformException& e) {
    NODELET_WARN_THROTTLE(10.0, "cloud_filter: %s refused: no transform to %s at its stamp: %s", sub_.getTopic().c_str(),
                          target_frame_.c_str(), e.what());
    return;
  }
  pcl::PointCloud<pcl::PointXYZ> in, out;
  pcl::fromROSMsg(*msg, in);
  try {
    filter_->filter(in, to_base, to_target, &out);
  } catch (const std::exception& e) {
    NODELET_WARN_THROTTLE(10.0, "cloud_filter: %s refused: %s", sub_.getTopic().c_str(), e.what());
    return;
  }
  sensor_msgs::PointCloud2Ptr filtered(new sensor_msgs::PointCloud2);
  pcl::toROSMsg(out, *filtered);
  filtered->header.stamp = msg->header.stamp;
  filtered->header.frame_id = target_frame_;
  pub_.publish(filtered);
}

}  // namespace rugbot_perception

#include <pluginlib/class_list_macros.hpp>
PLUGINLIB_EXPORT_CLASS(rugbot_perception::CloudFilterNodelet, nodelet::Nodelet)

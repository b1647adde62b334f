// SPDX-License-Identifier: BSD-3-Clause
// Analyses the front laser into the Situation at the laser's rate.
#include <memory>

#include <nodelet/nodelet.h>
#include <ros/ros.h>
#include <rugbot_msgs/Situation.h>
#include <sensor_msgs/LaserScan.h>

#include "rugbot_perception/conversions.h"
#include "rugbot_perception/front_laser_severity.h"
#include "rugbot_perception/situation_builder.h"

namespace rugbot_perception {

class SituationNodelet : public nodelet::Nodelet {
 private:
  void onInit() override;
  void frontScanCb(const sensor_msgs::LaserScan::ConstPtr& msg);

  ros::Subscriber front_sub_;
  ros::Publisher situation_pub_;
  std::unique_ptr<FrontLaserSeverity> front_;
  std::unique_ptr<SituationBuilder> builder_;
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
  } catch (const std::exception& e) {
    NODELET_FATAL("situation: bad parameter in %s: %s; no situation will be published",
                  pnh.getNamespace().c_str(), e.what());
    return;
  }
  situation_pub_ = nh.advertise<rugbot_msgs::Situation>("situation", 10);
  front_sub_ = nh.subscribe("scan_front", 5, &SituationNodelet::frontScanCb, this);
}

void SituationNodelet::frontScanCb(const sensor_msgs::LaserScan::ConstPtr& msg) {
  const FrontSeverities front = front_->compute(fromMsg(*msg));
  if (front.error)
    NODELET_WARN_THROTTLE(10.0, "situation: scan_front has a sector without valid beams (%zu beams); "
                          "treating it as blocked", msg->ranges.size());
  Situation s = builder_->empty();
  SituationBuilder::applyFrontLaser(front, &s);
  std_msgs::Header header = msg->header;
  header.frame_id = "base_link";
  situation_pub_.publish(toMsg(s, header));
}

}  // namespace rugbot_perception

#include <pluginlib/class_list_macros.hpp>
PLUGINLIB_EXPORT_CLASS(rugbot_perception::SituationNodelet, nodelet::Nodelet)

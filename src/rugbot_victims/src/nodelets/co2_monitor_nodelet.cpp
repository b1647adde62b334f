// SPDX-License-Identifier: BSD-3-Clause
// CO2 above the background -> supporting evidence at the robot (source CO2, no position of its own).
#include <memory>

#include <nodelet/nodelet.h>
#include <ros/ros.h>
#include <rugbot_common/guarded_callback.h>
#include <rugbot_msgs/Co2.h>
#include <rugbot_msgs/VictimDetection.h>

#include "rugbot_victims/co2_monitor.h"

namespace rugbot_victims {

using rugbot_common::guarded;

class Co2MonitorNodelet : public nodelet::Nodelet {
 private:
  void onInit() override {
    ros::NodeHandle& nh = getNodeHandle();
    ros::NodeHandle& pnh = getPrivateNodeHandle();
    Co2Params p;
    pnh.param("rise", p.rise, p.rise);
    pnh.param("full_evidence", p.full_evidence, p.full_evidence);
    pnh.param("background_rate", p.background_rate, p.background_rate);
    pnh.param("fresh_air", p.fresh_air, p.fresh_air);
    pnh.param("base_frame", base_frame_, base_frame_);
    try {
      monitor_ = std::make_unique<Co2Monitor>(p);
    } catch (const std::exception& e) {
      NODELET_FATAL("co2_monitor: bad parameter in %s: %s", pnh.getNamespace().c_str(), e.what());
      return;
    }
    pub_ = nh.advertise<rugbot_msgs::VictimDetection>("victim_detections", 10);
    sub_ = nh.subscribe<rugbot_msgs::Co2>("co2", 5, guarded("co2_monitor: co2", [this](const rugbot_msgs::Co2::ConstPtr& m) {
      const double confidence = monitor_->update(m->ppm, m->header.stamp.toSec());
      if (confidence <= 0.0) return;
      rugbot_msgs::VictimDetection d;
      d.header.stamp = m->header.stamp;
      d.header.frame_id = base_frame_;  // where the robot is: the tracker strengthens victims near it
      d.source = rugbot_msgs::VictimDetection::CO2;
      d.has_position = false;
      d.confidence = static_cast<float>(confidence);
      d.temperature = NAN;
      pub_.publish(d);
    }));
  }

  std::string base_frame_ = "base_link";
  ros::Subscriber sub_;
  ros::Publisher pub_;
  std::unique_ptr<Co2Monitor> monitor_;
};

}  // namespace rugbot_victims

#include <pluginlib/class_list_macros.hpp>
PLUGINLIB_EXPORT_CLASS(rugbot_victims::Co2MonitorNodelet, nodelet::Nodelet)

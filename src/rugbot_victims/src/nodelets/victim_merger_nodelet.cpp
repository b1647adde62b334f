// SPDX-License-Identifier: BSD-3-Clause
// Several robots' victim lists as one (VictimMerger), in a frame they share: each list is moved
// there with tf, merged, and published with markers labelled by the robots that saw each victim.
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include <nodelet/nodelet.h>
#include <ros/ros.h>
#include <rugbot_common/guarded_callback.h>
#include <rugbot_msgs/ConfirmVictim.h>
#include <rugbot_msgs/VictimArray.h>
#include <tf2_geometry_msgs/tf2_geometry_msgs.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/transform_listener.h>
#include <visualization_msgs/MarkerArray.h>

#include "rugbot_victims/ros_conversions.h"
#include "rugbot_victims/victim_merger.h"
#include "rugbot_victims/victims_report.h"

namespace rugbot_victims {

using rugbot_common::guarded;

class VictimMergerNodelet : public nodelet::Nodelet {
 private:
  void onInit() override;
  void listCb(std::size_t robot, const rugbot_msgs::VictimArray::ConstPtr& msg);
  /** Moves each robot's latest unmerged list into frame_ and merges it (a list waits while tf lacks its frame). */
  void merge();  // caller holds mutex_
  void publish();  // caller holds mutex_
  /** The operator's answer about a merged victim, passed to each robot that reported it. */
  bool confirmCb(rugbot_msgs::ConfirmVictim::Request& req, rugbot_msgs::ConfirmVictim::Response& res);

  std::string frame_ = "world";
  std::vector<std::string> robots_;
  std::vector<ros::Subscriber> subs_;
  std::vector<rugbot_msgs::VictimArray::ConstPtr> latest_;
  std::vector<bool> placed_;  // the robot's latest list has been merged
  ros::Publisher victims_pub_, markers_pub_;
  ros::Timer retry_timer_;
  ros::ServiceServer confirm_srv_;
  std::unique_ptr<tf2_ros::Buffer> tf_buffer_;
  std::unique_ptr<tf2_ros::TransformListener> tf_listener_;
  std::mutex mutex_;
  std::unique_ptr<VictimMerger> merger_;
  std::unique_ptr<VictimsReport> report_;
};

void VictimMergerNodelet::onInit() {
  ros::NodeHandle& nh = getNodeHandle();
  ros::NodeHandle& pnh = getPrivateNodeHandle();
  TrackerParams p;
  pnh.param("robots", robots_, robots_);
  pnh.param("frame", frame_, frame_);
  pnh.param("merge_distance", p.merge_distance, p.merge_distance);
  std::string report_dir;
  pnh.param<std::string>("report_directory", report_dir, "");
  try {
    if (robots_.empty()) throw std::invalid_argument("~robots: the robots' namespaces, e.g. [robot1, robot2]");
    merger_ = std::make_unique<VictimMerger>(robots_.size(), p);
  } catch (const std::exception& e) {
    NODELET_FATAL("victim_merger: bad parameter in %s: %s", pnh.getNamespace().c_str(), e.what());
    return;
  }
  if (!report_dir.empty()) {
    try {
      report_ = std::make_unique<VictimsReport>(report_dir, frame_);
      report_->write({});
    } catch (const std::exception& e) {
      NODELET_ERROR("victim_merger: no merged report: %s", e.what());
    }
  }
  latest_.resize(robots_.size());
  placed_.assign(robots_.size(), false);
  tf_buffer_ = std::make_unique<tf2_ros::Buffer>();
  tf_listener_ = std::make_unique<tf2_ros::TransformListener>(*tf_buffer_, nh);
  victims_pub_ = nh.advertise<rugbot_msgs::VictimArray>("victims", 1, /*latch=*/true);
  markers_pub_ = nh.advertise<visualization_msgs::MarkerArray>("victims/markers", 1, /*latch=*/true);
  for (std::size_t r = 0; r < robots_.size(); ++r)
    subs_.push_back(nh.subscribe<rugbot_msgs::VictimArray>(
        robots_[r] + "/victims", 5,
        guarded("victim_merger: " + robots_[r] + "/victims",
                [this, r](const rugbot_msgs::VictimArray::ConstPtr& m) { listCb(r, m); })));
  // A list that came before tf knew its frame is merged once tf does.
  retry_timer_ = nh.createTimer(ros::Duration(1.0), guarded("victim_merger: retry", [this](const ros::TimerEvent&) {
    std::lock_guard<std::mutex> lock(mutex_);
    merge();
  }));
  confirm_srv_ = nh.advertiseService("victims/confirm", &VictimMergerNodelet::confirmCb, this);
  NODELET_INFO("victim_merger: merging the victims of %zu robots in %s", robots_.size(), frame_.c_str());
}

void VictimMergerNodelet::listCb(std::size_t robot, const rugbot_msgs::VictimArray::ConstPtr& msg) {
  std::lock_guard<std::mutex> lock(mutex_);
  latest_[robot] = msg;
  placed_[robot] = false;
  merge();
}

void VictimMergerNodelet::merge() {
  bool changed = false;
  for (std::size_t r = 0; r < robots_.size(); ++r) {
    if (!latest_[r] || placed_[r]) continue;
    const rugbot_msgs::VictimArray& msg = *latest_[r];
    geometry_msgs::TransformStamped t;
    try {
      t = tf_buffer_->lookupTransform(frame_, msg.header.frame_id, ros::Time(0));
    } catch (const tf2::TransformException& e) {
      NODELET_WARN_THROTTLE(10.0, "victim_merger: %s's victims wait for tf %s <- %s: %s", robots_[r].c_str(),
                            frame_.c_str(), msg.header.frame_id.c_str(), e.what());
      continue;
    }
    std::vector<Victim> list;
    for (const rugbot_msgs::Victim& m : msg.victims) {
      Victim v = fromMsg(m);
      geometry_msgs::Point p;
      tf2::doTransform(m.position, p, t);
      v.x = p.x, v.y = p.y, v.z = p.z;
      list.push_back(v);
    }
    merger_->update(r, list);
    placed_[r] = true;
    changed = true;
  }
  if (changed) publish();
}

bool VictimMergerNodelet::confirmCb(rugbot_msgs::ConfirmVictim::Request& req,
                                    rugbot_msgs::ConfirmVictim::Response& res) {
  std::vector<VictimMerger::Report> reports;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    reports = merger_->reportsOf(req.id);
  }
  if (reports.empty()) {
    res.message = "no merged victim " + std::to_string(req.id);
    return true;
  }
  // Each robot's tracker keeps the state; its next list brings the answer into the merged one.
  // The trackers run in other processes, so these calls never wait on this nodelet's queue; the
  // lists they send meanwhile are merged once this callback returns.
  std::string done, failed;
  for (const VictimMerger::Report& r : reports) {
    rugbot_msgs::ConfirmVictim c;
    c.request.id = r.id;
    c.request.accept = req.accept;
    ros::ServiceClient client =
        getNodeHandle().serviceClient<rugbot_msgs::ConfirmVictim>(robots_[r.robot] + "/victims/confirm");
    const std::string what = robots_[r.robot] + "'s " + std::to_string(r.id);
    if (!client.call(c))
      failed += (failed.empty() ? "" : "; ") + what + ": no answer from " + client.getService();
    else if (!c.response.success)
      failed += (failed.empty() ? "" : "; ") + what + ": " + c.response.message;
    else
      done += (done.empty() ? "" : ", ") + what;
  }
  res.success = failed.empty();
  // e.g. "merged victim 1 confirmed (robot1's 1, robot2's 2)"
  res.message = "merged victim " + std::to_string(req.id) + (req.accept ? " confirmed" : " rejected") +
                (done.empty() ? "" : " (" + done + ")") + (failed.empty() ? "" : "; not by " + failed);
  NODELET_INFO("victim_merger: %s", res.message.c_str());
  return true;
}

void VictimMergerNodelet::publish() {
  rugbot_msgs::VictimArray array;
  array.header.stamp = ros::Time::now();
  array.header.frame_id = frame_;
  visualization_msgs::MarkerArray markers;
  // Two merged victims can become one, so the last list's markers go before this one's.
  visualization_msgs::Marker clear;
  clear.header = array.header;
  clear.action = visualization_msgs::Marker::DELETEALL;
  markers.markers.push_back(clear);
  std::vector<Victim> report;
  for (const MergedVictim& m : merger_->victims()) {
    Victim v = m.best;
    v.id = m.id;
    v.state = m.state;
    v.x = m.x, v.y = m.y, v.z = m.z;
    report.push_back(v);
    array.victims.push_back(toMsg(v));
    std::string seen_by;
    for (std::size_t r : m.robots) seen_by += (seen_by.empty() ? "" : "+") + robots_[r];
    appendMarkers(array.victims.back(), std::to_string(m.id) + " (" + seen_by + ")", array.header, &markers);
  }
  victims_pub_.publish(array);
  markers_pub_.publish(markers);
  if (report_) {
    try {
      report_->write(report);
    } catch (const std::exception& e) {
      NODELET_WARN_THROTTLE(10.0, "victim_merger: the merged report: %s", e.what());
    }
  }
}

}  // namespace rugbot_victims

#include <pluginlib/class_list_macros.hpp>
PLUGINLIB_EXPORT_CLASS(rugbot_victims::VictimMergerNodelet, nodelet::Nodelet)

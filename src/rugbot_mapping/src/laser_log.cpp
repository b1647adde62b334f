// SPDX-License-Identifier: BSD-3-Clause
#include "rugbot_mapping/laser_log.h"

#include <stdexcept>

#include <nav_msgs/Odometry.h>
#include <rosbag/bag.h>
#include <rosbag/view.h>
#include <sensor_msgs/LaserScan.h>
#include <tf2/buffer_core.h>
#include <tf2/exceptions.h>
#include <tf2_msgs/TFMessage.h>

#include "rugbot_mapping/odometry_buffer.h"
#include "rugbot_mapping/ros_conversions.h"

namespace rugbot_mapping {

LaserLog readLaserLog(const std::string& bag_path, const LogTopics& topics) {
  rosbag::Bag bag(bag_path, rosbag::bagmode::Read);
  LaserLog log;
  // The mount: every static transform of the bag, looked up once the frames are known.
  tf2::BufferCore statics;
  for (const rosbag::MessageInstance& m : rosbag::View(bag, rosbag::TopicQuery(std::string("/tf_static"))))
    if (auto tf = m.instantiate<tf2_msgs::TFMessage>())
      for (const auto& t : tf->transforms) statics.setTransform(t, "bag", /*is_static=*/true);

  OdometryBuffer odometry;
  OdometryBuffer tilts;  // the tilt rides in a pose's x, interpolated like the rest
  std::vector<LogScan> waiting;  // scans read before the odometry that covers their stamps
  bool mount_known = false;
  std::size_t scans_seen = 0;
  auto resolveMount = [&]() {
    // Once the frames of both are known (a log may start with either message).
    mount_known = true;
    const std::string& base = log.base_frame;
    const std::string& laser = log.laser_frame;
    if (base.empty() || laser.empty() || base == laser) return;
    try {
      log.mount = planar(statics.lookupTransform(base, laser, ros::Time(0)).transform);
    } catch (const tf2::TransformException&) {
      // No static transform between them: the laser is taken to sit at the odometry's frame.
    }
  };
  auto release = [&](bool at_end) {
    // Scans whose odometry is now known, in order; at the end of the log the last sample is used
    // for scans up to one scan period past it.
    std::size_t k = 0;
    for (; k < waiting.size(); ++k) {
      LogScan& s = waiting[k];
      if (!at_end && !odometry.covers(s.time)) break;
      if (!mount_known) resolveMount();
      Pose2D base, tilt;
      if (!odometry.at(s.time, &base, at_end ? 1.0 : 0.0) || !tilts.at(s.time, &tilt, 1.0)) {
        ++log.without_odometry;
        continue;
      }
      s.odometry = base * log.mount;
      s.tilt = tilt.x;
      if (log.scans.size() < topics.limit) log.scans.push_back(std::move(s));
    }
    waiting.erase(waiting.begin(), waiting.begin() + k);
  };
  for (const rosbag::MessageInstance& m : rosbag::View(bag, rosbag::TopicQuery(std::vector<std::string>{topics.scan, topics.odom}))) {
    if (log.scans.size() >= topics.limit) break;
    if (m.getTopic() == topics.odom) {
      auto o = m.instantiate<nav_msgs::Odometry>();
      if (!o) continue;
      const double t = o->header.stamp.toSec();
      odometry.add(t, planar(*o));
      tilts.add(t, Pose2D{tiltOf(o->pose.pose.orientation), 0.0, 0.0});
      if (log.base_frame.empty()) log.base_frame = o->child_frame_id;
      release(false);
      continue;
    }
    auto s = m.instantiate<sensor_msgs::LaserScan>();
    if (!s) continue;
    ++scans_seen;
    const double t = s->header.stamp.toSec();
    if (t < topics.first || t > topics.last) continue;
    if (log.laser_frame.empty()) log.laser_frame = s->header.frame_id;
    if (!waiting.empty() && t < waiting.back().time) continue;  // out of time order: dropped
    LogScan in;
    in.scan = planarScan(*s);
    in.time = t;
    waiting.push_back(std::move(in));
    release(false);
  }
  release(true);
  if (scans_seen == 0) throw std::runtime_error("no LaserScan on " + topics.scan + " in " + bag_path);
  if (log.scans.empty())
    throw std::runtime_error("no scan of " + bag_path + " has odometry on " + topics.odom + " at its stamp");
  return log;
}

std::vector<StampedPose> odometryTrajectory(const LaserLog& log) {
  std::vector<StampedPose> out;
  out.reserve(log.scans.size());
  for (const LogScan& s : log.scans) out.push_back({s.time, s.odometry});
  return out;
}

}  // namespace rugbot_mapping

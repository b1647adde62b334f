// SPDX-License-Identifier: BSD-3-Clause
// Messages <-> this package's core types, for its nodelets: grids, planar poses, paths and point
// lists, and the planar poses of frames through tf.
#pragma once

#include <geometry_msgs/TransformStamped.h>
#include <nav_msgs/OccupancyGrid.h>
#include <nav_msgs/Path.h>
#include <ros/console.h>
#include <sensor_msgs/PointCloud2.h>
#include <sensor_msgs/point_cloud2_iterator.h>
#include <tf2/utils.h>
#include <tf2_ros/buffer.h>

#include <string>
#include <vector>

#include "rugbot_autonomy/grid_map.h"
#include "rugbot_autonomy/pose2d.h"
#include "rugbot_perception/steep_obstacles.h"

namespace rugbot_autonomy {

/** The grid's cells and geometry; SLAM grids are axis-aligned in their frame (no origin yaw). */
inline GridMap gridOf(const nav_msgs::OccupancyGrid& m) {
  GridMap g;
  g.width = static_cast<int>(m.info.width);
  g.height = static_cast<int>(m.info.height);
  g.resolution = m.info.resolution;
  g.origin_x = m.info.origin.position.x;
  g.origin_y = m.info.origin.position.y;
  g.cells = m.data;
  return g;
}

inline nav_msgs::OccupancyGrid gridMsg(const GridMap& g, const std_msgs::Header& header) {
  nav_msgs::OccupancyGrid m;
  m.header = header;
  m.info.map_load_time = header.stamp;
  m.info.resolution = static_cast<float>(g.resolution);
  m.info.width = static_cast<uint32_t>(g.width);
  m.info.height = static_cast<uint32_t>(g.height);
  m.info.origin.position.x = g.origin_x;
  m.info.origin.position.y = g.origin_y;
  m.info.origin.orientation.w = 1.0;
  m.data = g.cells;
  return m;
}

/** A tf transform as the planar pose of its child frame in its parent frame. */
inline Pose2D poseOf(const geometry_msgs::TransformStamped& t) {
  return Pose2D{t.transform.translation.x, t.transform.translation.y, tf2::getYaw(t.transform.rotation)};
}

/** Poses as a path in `frame` (positions only: the planner's cells have no heading). */
inline nav_msgs::Path pathMsg(const std::vector<Pose2D>& poses, const std::string& frame, const ros::Time& stamp) {
  nav_msgs::Path path;
  path.header.stamp = stamp;
  path.header.frame_id = frame;
  for (const Pose2D& p : poses) {
    geometry_msgs::PoseStamped ps;
    ps.header = path.header;
    ps.pose.position.x = p.x;
    ps.pose.position.y = p.y;
    ps.pose.orientation.w = 1.0;
    path.poses.push_back(ps);
  }
  return path;
}

/** The planar poses in `target` of those `frames` tf places now (the others are left out, logged). */
inline std::vector<Pose2D> lookupPoses(const tf2_ros::Buffer& tf, const std::vector<std::string>& frames,
                                       const std::string& target) {
  std::vector<Pose2D> poses;
  for (const std::string& f : frames) {
    try {
      poses.push_back(poseOf(tf.lookupTransform(target, f, ros::Time(0))));
    } catch (const tf2::TransformException& e) {
      ROS_WARN_THROTTLE(10.0, "autonomy: %s not placed in %s (%s)", f.c_str(), target.c_str(), e.what());
    }
  }
  return poses;
}

/** Points as an unorganised xyz cloud in `frame`. */
inline sensor_msgs::PointCloud2 cloudOf(const std::vector<rugbot_perception::Point3>& pts, const std::string& frame,
                                        const ros::Time& stamp) {
  sensor_msgs::PointCloud2 m;
  m.header.frame_id = frame;
  m.header.stamp = stamp;
  sensor_msgs::PointCloud2Modifier mod(m);
  mod.setPointCloud2FieldsByString(1, "xyz");
  mod.resize(pts.size());
  sensor_msgs::PointCloud2Iterator<float> x(m, "x"), y(m, "y"), z(m, "z");
  for (const rugbot_perception::Point3& p : pts) {
    *x = static_cast<float>(p.x);
    *y = static_cast<float>(p.y);
    *z = static_cast<float>(p.z);
    ++x, ++y, ++z;
  }
  return m;
}

}  // namespace rugbot_autonomy

// SPDX-License-Identifier: BSD-3-Clause
// Messages <-> this package's core types, for its nodelets: grids and planar poses.
#pragma once

#include <geometry_msgs/TransformStamped.h>
#include <nav_msgs/OccupancyGrid.h>
#include <tf2/utils.h>

#include "rugbot_autonomy/grid_map.h"
#include "rugbot_autonomy/pose2d.h"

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

}  // namespace rugbot_autonomy

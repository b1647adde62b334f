// SPDX-License-Identifier: BSD-3-Clause
// The OctoMap in the simulator's orange arena: the robot drives a little towards a feature (the
// 15 deg ramp, or the 10 cm step), the map is saved as .bt over ~save, loaded back with
// octomap's own API, and the feature's surface is occupied where the world file puts it, with
// free space above it.
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <cstdio>
#include <string>

#include <octomap/OcTree.h>
#include <ros/ros.h>
#include <rugbot_msgs/SaveMap.h>
#include <rugbot_msgs/TrackCommand.h>
#include <sensor_msgs/PointCloud2.h>
#include <std_srvs/Trigger.h>

namespace {

/** Drives at `speed` for `seconds` of sim time, commanding at 20 Hz (wall). */
void drive(double speed, double seconds) {
  ros::NodeHandle nh;
  ros::Publisher pub = nh.advertise<rugbot_msgs::TrackCommand>("track_cmd", 1);
  const ros::WallTime give_up = ros::WallTime::now() + ros::WallDuration(60.0);
  while (ros::Time::now().isZero() && ros::WallTime::now() < give_up) ros::WallDuration(0.05).sleep();
  const ros::Time end = ros::Time::now() + ros::Duration(seconds);
  while (ros::Time::now() < end && ros::WallTime::now() < give_up) {
    rugbot_msgs::TrackCommand c;
    c.left = c.right = speed;
    pub.publish(c);
    ros::WallDuration(0.05).sleep();
  }
}

/** Waits (wall time) until both filtered clouds have come once: the map is fed before the drive.
 *  Without it, a manager that loads the filters late (a loaded CI machine) maps only the last
 *  place, from where the floor just ahead of the robot is out of view. */
bool waitForClouds(double wall_seconds) {
  ros::NodeHandle nh;
  std::atomic<int> seen{0};
  auto sub = [&](const char* topic, int bit) {
    return nh.subscribe<sensor_msgs::PointCloud2>(topic, 1, [&seen, bit](const sensor_msgs::PointCloud2::ConstPtr&) { seen |= bit; });
  };
  ros::Subscriber a = sub("swissranger/points_filtered", 1), b = sub("stereo/points_filtered", 2);
  const ros::WallTime give_up = ros::WallTime::now() + ros::WallDuration(wall_seconds);
  while (seen != 3 && ros::WallTime::now() < give_up) ros::WallDuration(0.05).sleep();
  return seen == 3;
}

/** Whether a voxel within +-`dz` of (x, y, z) is occupied, and the one `above` higher is known free. */
void expectSurface(const octomap::OcTree& t, double x, double y, double z, double dz, double above, const char* what) {
  bool occupied = false;
  for (double zz = z - dz; zz <= z + dz + 1e-9; zz += t.getResolution()) {
    const octomap::OcTreeNode* n = t.search(x, y, zz);
    occupied |= n && t.isNodeOccupied(n);
  }
  EXPECT_TRUE(occupied) << what << ": nothing occupied near (" << x << ", " << y << ", " << z << ")";
  const octomap::OcTreeNode* free = t.search(x, y, z + above);
  ASSERT_NE(free, nullptr) << what << ": unknown above the surface";
  EXPECT_FALSE(t.isNodeOccupied(free)) << what << ": occupied " << above << " m above the surface";
}

TEST(OctomapInTheSimulator, TheFeatureAppearsAndTheSavedMapLoadsBack) {
  ros::NodeHandle pnh("~");
  std::string scenario;
  double start_x = 0, start_y = 0;
  pnh.getParam("scenario", scenario);
  pnh.getParam("start_x", start_x);
  pnh.getParam("start_y", start_y);
  ASSERT_TRUE(ros::service::waitForService("octomap/save", ros::Duration(30.0)));
  ASSERT_TRUE(waitForClouds(60.0)) << "no filtered cloud from both cameras";
  drive(0.2, 3.0);
  drive(0.0, 1.5);  // standing: the last frames go in
  rugbot_msgs::SaveMap save;
  save.request.path = std::string(std::getenv("ROS_LOG_DIR") ? std::getenv("ROS_LOG_DIR") : "/tmp") + "/octomap_sim_" + scenario + ".bt";
  ASSERT_TRUE(ros::service::call("octomap/save", save));
  ASSERT_TRUE(save.response.success) << save.response.message;

  octomap::OcTree tree(save.response.message);  // octomap's own reader of .bt files
  ASSERT_GT(tree.size(), 1000u) << "an empty map was saved";
  EXPECT_DOUBLE_EQ(tree.getResolution(), 0.05);
  // odom starts at the robot's start pose, facing +x as the world does: world = odom + start.
  auto odom = [&](double wx, double wy) { return std::make_pair(wx - start_x, wy - start_y); };
  if (scenario == "ramp") {
    // ramp_up: centre (-2.414, -3, 0.131), pitched 15 deg, 0.05 thick: its top face rises along x.
    for (double wx : {-2.7, -2.5, -2.3}) {
      const double z = 0.131 + (wx + 2.414) * std::tan(15 * M_PI / 180) + 0.025 / std::cos(15 * M_PI / 180);
      const auto [x, y] = odom(wx, -3.0);
      expectSurface(tree, x, y, z, 0.06, 0.2, "ramp");
    }
  } else {
    // step_1: a 10 cm step, x -3.2 .. -2.8 at y 0..2; the floor before it is free above z = 0.
    const auto [x, y] = odom(-3.0, 1.0);
    expectSurface(tree, x, y, 0.10, 0.05, 0.2, "step top");
    const auto [fx, fy] = odom(-3.5, 1.0);
    expectSurface(tree, fx, fy, 0.0, 0.05, 0.15, "floor before the step");
  }
  // ~reset empties the map: saved again right after, it holds at most the cloud that may have
  // come in between (seen from one place), well under the map of the whole drive; without the
  // reset it would hold the drive's map give or take a cloud's changes (a few percent).
  std::size_t before = 0;
  for (auto it = tree.begin_leafs(), end = tree.end_leafs(); it != end; ++it) before += tree.isNodeOccupied(*it);
  std_srvs::Trigger reset;
  ASSERT_TRUE(ros::service::call("octomap/reset", reset));
  ASSERT_TRUE(reset.response.success);
  save.request.path += ".reset.bt";
  ASSERT_TRUE(ros::service::call("octomap/save", save));
  octomap::OcTree after(save.response.message);
  std::size_t occupied = 0;
  for (auto it = after.begin_leafs(), end = after.end_leafs(); it != end; ++it) occupied += after.isNodeOccupied(*it);
  EXPECT_LT(occupied, before * 9 / 10) << "the map was not reset: " << occupied << " occupied voxels of " << before;
  std::printf("octomap: %zu occupied voxels before ~reset, %zu after\n", before, occupied);
}

}  // namespace

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "octomap_sim_rostest");
  ros::AsyncSpinner spinner(1);
  spinner.start();
  return RUN_ALL_TESTS();
}

// SPDX-License-Identifier: BSD-3-Clause
// What the OctoMap nodelet publishes: the occupied set follows the tree and says which chunks
// changed; the 2D projection blocks obstacles and drop-offs, frees the floor, ignores overhangs;
// malformed clouds are named before anything reads them.
#include <gtest/gtest.h>

#include <sensor_msgs/point_cloud2_iterator.h>

#include "rugbot_perception/cloud_conversions.h"
#include "rugbot_perception/occupied_voxels.h"
#include "rugbot_perception/octomap_inserter.h"

namespace rugbot_perception {
namespace {

TEST(OccupiedVoxels, FollowsTheTreeAndNamesTheChangedChunks) {
  octomap::OcTree tree(0.05);
  OctomapInserter inserter(&tree, 5.0);
  OccupiedVoxels occupied(16);
  std::vector<Eigen::Vector3f> wall;
  for (float y = -0.2f; y <= 0.2f; y += 0.01f) wall.emplace_back(2.0f, y, 0.0f);
  inserter.insert(wall, Eigen::Vector3f::Zero());
  const auto changed = occupied.update(tree, inserter.touched());
  EXPECT_EQ(occupied.size(), inserter.lastOccupied());
  EXPECT_GE(changed.size(), 1u);
  EXPECT_LE(changed.size(), 4u) << "a 0.4 m strip spans at most a few 0.8 m chunks";
  // The same again changes nothing: nothing to send.
  inserter.insert(wall, Eigen::Vector3f::Zero());
  EXPECT_TRUE(occupied.update(tree, inserter.touched()).empty());
  // Many free rays through the wall's place clear it.
  std::vector<Eigen::Vector3f> beyond(wall.size(), Eigen::Vector3f(4.0f, 0.0f, 0.0f));
  for (std::size_t i = 0; i < wall.size(); ++i) beyond[i] = Eigen::Vector3f(4.0f, wall[i].y() * 2.0f, 0.0f);
  for (int i = 0; i < 10; ++i) occupied.update(tree, (inserter.insert(beyond, Eigen::Vector3f::Zero()), inserter.touched()));
  std::size_t at_two = 0;
  for (auto c : occupied.chunks())
    for (const auto& k : occupied.keys(c)) at_two += std::abs(tree.keyToCoord(k).x() - 2.0) < 0.05;
  EXPECT_LT(at_two, 5u) << "the wall's voxels stayed occupied after being seen through";
}

TEST(OccupiedVoxels, ProjectionBlocksObstaclesAndDropOffsFreesFloorIgnoresOverhangs) {
  octomap::OcTree tree(0.05);
  OccupiedVoxels occupied(16);
  std::vector<octomap::OcTreeKey> touched;
  auto put = [&](double x, double y, double z) {
    const octomap::OcTreeKey k = tree.coordToKey(x, y, z);
    for (int i = 0; i < 5; ++i) tree.updateNode(k, true);
    touched.push_back(k);
  };
  put(0.0, 0.0, 0.0);    // floor
  put(0.5, 0.0, 0.25);   // a box the front laser (0.40 m) cannot see
  put(1.0, 0.0, 1.20);   // an overhang above the robot
  put(1.5, 0.0, -0.30);  // the bottom of a ditch
  occupied.update(tree, touched);
  const auto p = occupied.project(tree, 0.05, 0.10, 0.50, 0.10);
  auto cell = [&](double x, double y) {
    const int u = static_cast<int>((x - p.origin_x) / p.resolution), v = static_cast<int>((y - p.origin_y) / p.resolution);
    return p.cells[static_cast<std::size_t>(v) * p.width + u];
  };
  EXPECT_EQ(cell(0.0, 0.0), 0);
  EXPECT_EQ(cell(0.5, 0.0), 100);
  EXPECT_EQ(cell(1.0, 0.0), -1) << "an overhang does not block";
  EXPECT_EQ(cell(1.5, 0.0), 100) << "a drop-off blocks";
  EXPECT_EQ(cell(0.25, 0.0), -1);
}

sensor_msgs::PointCloud2 xyzCloud(int n) {
  sensor_msgs::PointCloud2 c;
  sensor_msgs::PointCloud2Modifier m(c);
  m.setPointCloud2FieldsByString(1, "xyz");
  m.resize(n);
  return c;
}

TEST(CloudProblem, MalformedCloudsAreNamed) {
  EXPECT_EQ(cloudProblem(xyzCloud(10)), "");
  auto c = xyzCloud(10);
  c.data.resize(c.data.size() - 4);
  EXPECT_NE(cloudProblem(c).find("bytes"), std::string::npos);
  c = xyzCloud(10);
  c.fields[2].name = "intensity";
  EXPECT_EQ(cloudProblem(c), "no field z");
  c = xyzCloud(10);
  c.fields[0].datatype = sensor_msgs::PointField::FLOAT64;
  EXPECT_NE(cloudProblem(c).find("float32"), std::string::npos);
  c = xyzCloud(10);
  c.row_step = 8;
  EXPECT_NE(cloudProblem(c).find("row_step"), std::string::npos);
}

}  // namespace
}  // namespace rugbot_perception

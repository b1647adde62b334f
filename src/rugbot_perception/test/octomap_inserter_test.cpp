// SPDX-License-Identifier: BSD-3-Clause
// The fast OctoMap inserter: a wall is occupied where it is and free before it; rays past the
// range mark only free space; over a sequence of frames it agrees with
// OcTree::insertPointCloud on >= 99 % of the voxels.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "rugbot_perception/octomap_inserter.h"

namespace rugbot_perception {
namespace {

/** A SwissRanger-like frame (176 x 144, 47.5 x 39.6 deg) from `origin` facing `yaw`, in a
 *  6 x 4 x 2 m room with a 0.6 m box in it; 1 cm noise, seeded. */
std::vector<Eigen::Vector3f> roomFrame(const Eigen::Vector3f& origin, float yaw, std::mt19937* rng) {
  std::normal_distribution<float> noise(0.0f, 0.01f);
  const Eigen::Vector3f room_lo(-3, -2, 0), room_hi(3, 2, 2), box_lo(1.0f, -0.5f, 0), box_hi(1.6f, 0.1f, 0.6f);
  std::vector<Eigen::Vector3f> points;
  for (int r = 0; r < 144; ++r)
    for (int c = 0; c < 176; ++c) {
      const float a = yaw + 0.4145f * (1.0f - c / 87.5f), e = 0.3455f * (1.0f - r / 71.5f);
      const Eigen::Vector3f d(std::cos(a) * std::cos(e), std::sin(a) * std::cos(e), std::sin(e));
      float t = 1e9f;
      for (int i = 0; i < 3; ++i) {  // leaving the room
        if (d[i] > 0) t = std::min(t, (room_hi[i] - origin[i]) / d[i]);
        if (d[i] < 0) t = std::min(t, (room_lo[i] - origin[i]) / d[i]);
      }
      float t0 = 0.0f, t1 = 1e9f;  // entering the box (slabs)
      for (int i = 0; i < 3; ++i) {
        if (std::abs(d[i]) < 1e-9f) {
          if (origin[i] < box_lo[i] || origin[i] > box_hi[i]) t0 = 1e9f;
          continue;
        }
        float u = (box_lo[i] - origin[i]) / d[i], v = (box_hi[i] - origin[i]) / d[i];
        if (u > v) std::swap(u, v);
        t0 = std::max(t0, u);
        t1 = std::min(t1, v);
      }
      if (t0 <= t1 && t0 > 0) t = std::min(t, t0);
      points.push_back(origin + d * (t + noise(*rng)));
    }
  return points;
}

octomap::Pointcloud toOctomap(const std::vector<Eigen::Vector3f>& points) {
  octomap::Pointcloud pc;
  for (const auto& p : points) pc.push_back(p.x(), p.y(), p.z());
  return pc;
}

TEST(OctomapInserter, AWallIsOccupiedWhereItIsAndFreeBeforeIt) {
  octomap::OcTree tree(0.05);
  OctomapInserter inserter(&tree, 5.0);
  std::vector<Eigen::Vector3f> wall;
  for (float y = -0.5f; y <= 0.5f; y += 0.01f)
    for (float z = -0.3f; z <= 0.3f; z += 0.01f) wall.emplace_back(2.0f, y, z);
  inserter.insert(wall, Eigen::Vector3f::Zero());
  auto state = [&](float x, float y, float z) {
    const octomap::OcTreeNode* n = tree.search(x, y, z);
    return n ? (tree.isNodeOccupied(n) ? 'o' : 'f') : 'u';
  };
  EXPECT_EQ(state(2.0f, 0.0f, 0.0f), 'o');
  EXPECT_EQ(state(2.01f, 0.3f, -0.2f), 'o');
  EXPECT_EQ(state(1.0f, 0.0f, 0.0f), 'f');
  EXPECT_EQ(state(0.3f, 0.05f, 0.0f), 'f');
  EXPECT_EQ(state(1.9f, 0.0f, 0.0f), 'f');
  EXPECT_EQ(state(2.3f, 0.0f, 0.0f), 'u') << "behind the wall nothing is known";
  EXPECT_EQ(state(1.0f, 0.0f, 1.0f), 'u') << "outside the rays nothing is known";
  EXPECT_GT(inserter.lastOccupied(), 100u);
  // Inner nodes follow their children at once (no updateInnerOccupancy() needed).
  const octomap::OcTreeNode* root = tree.getRoot();
  ASSERT_NE(root, nullptr);
  EXPECT_TRUE(tree.isNodeOccupied(root));
}

TEST(OctomapInserter, BeyondTheRangeOnlyFreeSpaceUpToIt) {
  octomap::OcTree tree(0.05);
  OctomapInserter inserter(&tree, 3.0);
  inserter.insert({Eigen::Vector3f(6.0f, 0.0f, 0.0f)}, Eigen::Vector3f::Zero());
  EXPECT_EQ(inserter.lastOccupied(), 0u);
  const octomap::OcTreeNode* n = tree.search(2.5, 0.0, 0.0);
  ASSERT_NE(n, nullptr);
  EXPECT_FALSE(tree.isNodeOccupied(n));
  EXPECT_EQ(tree.search(3.5, 0.0, 0.0), nullptr);
  EXPECT_EQ(tree.search(6.0, 0.0, 0.0), nullptr);
}

TEST(OctomapInserter, AgreesWithStockInsertPointCloudOnASequence) {
  std::mt19937 rng(6);
  octomap::OcTree ours(0.05), stock(0.05);
  OctomapInserter inserter(&ours, 5.0);
  for (int i = 0; i < 12; ++i) {
    const Eigen::Vector3f origin(-1.5f + 0.15f * i, -0.2f + 0.05f * i, 0.3f);
    const float yaw = -0.6f + 0.1f * i;
    const auto frame = roomFrame(origin, yaw, &rng);
    inserter.insert(frame, origin);
    stock.insertPointCloud(toOctomap(frame), octomap::point3d(origin.x(), origin.y(), origin.z()), 5.0);
  }
  const double agreement = voxelAgreement(stock, ours);
  EXPECT_GE(agreement, 0.99) << "agreement " << agreement;
  // The box's near face is occupied in both.
  for (const octomap::OcTree* t : {&ours, &stock}) {
    const octomap::OcTreeNode* n = t->search(1.0, -0.2, 0.3);
    ASSERT_NE(n, nullptr);
    EXPECT_TRUE(t->isNodeOccupied(n));
  }
  std::printf("agreement with OcTree::insertPointCloud over 12 frames: %.4f\n", agreement);
}

}  // namespace
}  // namespace rugbot_perception

// SPDX-License-Identifier: BSD-3-Clause
// The depth filter chain on organised clouds built by hand: flying pixels at a depth edge and
// speckle go, surfaces and their edges stay; range, body and voxel grid.
#include <gtest/gtest.h>

#include <cmath>

#include "rugbot_perception/cloud_filter.h"

namespace rugbot_perception {
namespace {

/** 40 x 30 pixels of a camera looking along x: depth(u, v) in metres, NaN for none. */
template <class Depth>
pcl::PointCloud<pcl::PointXYZ> organised(Depth depth) {
  pcl::PointCloud<pcl::PointXYZ> c(40, 30);
  for (int v = 0; v < 30; ++v)
    for (int u = 0; u < 40; ++u) {
      const float d = depth(u, v);
      c.at(u, v) = pcl::PointXYZ(d, d * (20 - u) * 0.02f, d * (15 - v) * 0.02f);
    }
  return c;
}

const Eigen::Isometry3f kIdentity = Eigen::Isometry3f::Identity();
const Eigen::Isometry3f kFarFromBody(Eigen::Translation3f(-10.0f, 0.0f, 0.0f));  // no body in view

TEST(CloudFilter, FlyingPixelsAtADepthEdgeGoSurfacesAndTheirEdgesStay) {
  // A box 1 m away on the left, a wall 3 m away on the right, and between them one column of
  // time-of-flight pixels that mixed both returns (2 m).
  const auto cloud = organised([](int u, int) { return u < 20 ? 1.0f : (u == 20 ? 2.0f : 3.0f); });
  CloudFilter f{CloudFilterParams()};
  pcl::PointCloud<pcl::PointXYZ> out;
  CloudFilterStats s;
  f.filter(cloud, kFarFromBody, kIdentity, &out, &s);
  EXPECT_EQ(s.unsupported, 30u) << "exactly the flying column";
  EXPECT_EQ(out.size(), 40u * 30u - 30u);
  for (const auto& p : out) EXPECT_GT(std::abs(p.x - 2.0f), 0.5f) << "a flying pixel survived";
}

TEST(CloudFilter, AnOrganisedOutputKeepsEveryPixelInPlaceAndTheRemovedOnesNaN) {
  const auto cloud = organised([](int u, int) { return u < 20 ? 1.0f : (u == 20 ? 2.0f : 3.0f); });
  CloudFilterParams p;
  p.keep_organised = true;
  pcl::PointCloud<pcl::PointXYZ> out;
  CloudFilterStats s;
  CloudFilter(p).filter(cloud, kFarFromBody, kIdentity, &out, &s);
  ASSERT_EQ(out.width, 40u);
  ASSERT_EQ(out.height, 30u);
  EXPECT_EQ(s.output, 40u * 30u - 30u);
  for (int v = 0; v < 30; ++v)
    for (int u = 0; u < 40; ++u) {
      if (u == 20) {
        EXPECT_TRUE(std::isnan(out.at(u, v).x)) << "the flying column is removed in place";
      } else {
        EXPECT_FLOAT_EQ(out.at(u, v).x, cloud.at(u, v).x);
        EXPECT_FLOAT_EQ(out.at(u, v).y, cloud.at(u, v).y);
      }
    }
  p.voxel = 0.1;
  EXPECT_THROW(CloudFilter{p}, std::invalid_argument) << "a voxel grid has no pixels to keep";
}

TEST(CloudFilter, SpeckleRangeAndInvalidPoints) {
  const auto cloud = organised([](int u, int v) {
    if (u == 10 && v == 10) return 0.7f;        // stereo speckle: a lone depth in a wall
    if (u == 30 && v == 5) return NAN;          // no return
    if (v == 29) return 9.0f;                   // beyond max_range: a row
    return 2.5f;
  });
  CloudFilter f{CloudFilterParams()};
  pcl::PointCloud<pcl::PointXYZ> out;
  CloudFilterStats s;
  f.filter(cloud, kFarFromBody, kIdentity, &out, &s);
  EXPECT_EQ(s.invalid, 1u);
  EXPECT_EQ(s.range, 40u);
  EXPECT_EQ(s.unsupported, 1u) << "the speckle";
  EXPECT_EQ(s.output, 40u * 30u - 42u);
  EXPECT_EQ(out.width, out.size());
  EXPECT_EQ(out.height, 1u);
}

TEST(CloudFilter, TheRobotsBodyIsCutAndTheRestMovesToTheTargetFrame) {
  // The camera 0.27 m up on the front; the lowest rows look down at a flipper 0.3 m ahead.
  const Eigen::Isometry3f mount(Eigen::Translation3f(0.24f, 0.0f, 0.27f));
  const auto cloud = organised([](int, int v) { return v >= 25 ? 0.3f : 2.0f; });
  CloudFilter f{CloudFilterParams()};
  pcl::PointCloud<pcl::PointXYZ> out;
  CloudFilterStats s;
  const Eigen::Isometry3f pose(Eigen::Translation3f(5.0f, 1.0f, 0.0f) * mount);  // the robot at (5, 1)
  f.filter(cloud, mount, pose, &out, &s);
  EXPECT_GT(s.body, 100u);
  for (const auto& p : out) {
    EXPECT_GT(p.x, 5.0f + 0.56f) << "a body point survived";
    EXPECT_NEAR(p.x, 5.0f + 0.24f + 2.0f, 1e-4);
  }
}

TEST(CloudFilter, VoxelGridAndRefusals) {
  const auto cloud = organised([](int, int) { return 2.0f; });
  CloudFilterParams p;
  p.voxel = 0.2;
  pcl::PointCloud<pcl::PointXYZ> out;
  CloudFilter(p).filter(cloud, kFarFromBody, kIdentity, &out);
  EXPECT_LT(out.size(), 200u);  // 1.6 x 1.2 m of wall at 0.2 m: about 8 x 6 cells
  EXPECT_GT(out.size(), 30u);
  pcl::PointCloud<pcl::PointXYZ> unorganised = cloud;
  unorganised.width = 7;
  EXPECT_THROW(CloudFilter(CloudFilterParams()).filter(unorganised, kIdentity, kIdentity, &out), std::invalid_argument);
  p.max_range = 0.1;
  EXPECT_THROW(CloudFilter{p}, std::invalid_argument);
}

}  // namespace
}  // namespace rugbot_perception

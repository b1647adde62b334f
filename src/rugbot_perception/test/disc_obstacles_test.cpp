// SPDX-License-Identifier: BSD-3-Clause
#include "rugbot_perception/disc_obstacles.h"

#include <cmath>

#include <gtest/gtest.h>

using namespace rugbot_perception;

namespace {
LaserScan fan(float range) {
  LaserScan s;
  s.angle_min = -static_cast<float>(M_PI / 2);
  s.angle_increment = static_cast<float>(M_PI / 180.0);
  s.range_min = 0.02f;
  s.range_max = 5.6f;
  s.ranges.assign(181, range);
  return s;
}
}  // namespace

TEST(DiscObstacles, BeamsThroughADiscEndAtItsNearSide) {
  LaserScan s = fan(INFINITY);
  s.ranges[0] = NAN;  // an error beam far from the disc stays an error
  shadeDiscs({Disc{1.0, 0.0, 0.2}}, &s);
  EXPECT_FLOAT_EQ(s.ranges[90], 0.8f) << "straight ahead: 1.0 - 0.2";
  // 10 deg off: the beam misses a disc of 0.2 m at 1 m (sin 10 deg * 1 m = 0.17 < 0.2 hits, 12 deg misses).
  EXPECT_NEAR(s.ranges[100], std::cos(10 * M_PI / 180) - std::sqrt(0.04 - std::pow(std::sin(10 * M_PI / 180), 2)), 1e-5);
  EXPECT_TRUE(std::isinf(s.ranges[102]) && s.ranges[102] > 0);
  EXPECT_TRUE(std::isnan(s.ranges[0]));
}

TEST(DiscObstacles, NearerWallsWinAndADiscAroundTheLaserIsLeftOut) {
  LaserScan s = fan(0.5f);
  shadeDiscs({Disc{1.0, 0.0, 0.2}}, &s);
  EXPECT_FLOAT_EQ(s.ranges[90], 0.5f) << "the wall in front of the disc";
  LaserScan inside = fan(3.0f);
  shadeDiscs({Disc{0.1, 0.0, 0.3}}, &inside);
  EXPECT_FLOAT_EQ(inside.ranges[0], 3.0f);
  EXPECT_FLOAT_EQ(inside.ranges[90], 3.0f);
  LaserScan none = fan(3.0f);
  shadeDiscs({}, &none);
  EXPECT_FLOAT_EQ(none.ranges[90], 3.0f);
}

// SPDX-License-Identifier: BSD-3-Clause
// The front laser's returns that are the ground: pitched down a 15 deg ramp, the floor at its
// foot is one; level, nothing is; a wall ahead of a pitched robot stays a wall.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>

#include "rugbot_perception/ground_returns.h"

using namespace rugbot_perception;

namespace {
constexpr double kDeg = M_PI / 180.0;

/** The Rugbot's front laser: 682 beams over 240 deg, range(bearing). */
LaserScan scanOf(const std::function<float(double)>& range) {
  LaserScan s;
  s.angle_min = static_cast<float>(-120.0 * kDeg);
  s.angle_increment = static_cast<float>(240.0 * kDeg / 681.0);
  s.range_min = 0.02f;
  s.range_max = 5.6f;
  for (int i = 0; i < 682; ++i) s.ranges.push_back(range(s.angle_min + s.angle_increment * i));
  return s;
}

double bearingOf(const LaserScan& s, std::size_t i) { return s.angle_min + s.angle_increment * static_cast<double>(i); }
}  // namespace

TEST(GroundReturns, LevelNoReturnIsTheGround) {
  const GroundReturns g(GroundReturnParams{}, PlanarLaserMount{});
  LaserScan s = scanOf([](double) { return 5.5f; });
  EXPECT_EQ(g.clear(&s, 0.0, 0.0), 0);
  EXPECT_TRUE(std::isinf(g.reach(0.0, 0.0, 0.0)));
  // Pitched up (on a ramp up) the beams ahead rise: none is the ground. Those looking back
  // past 90 deg descend, and far enough they are (the floor behind the ramp's foot).
  g.clear(&s, 0.0, -15 * kDeg);
  for (std::size_t i = 0; i < s.ranges.size(); ++i) {
    if (std::abs(bearingOf(s, i)) <= M_PI / 2) {
      EXPECT_FLOAT_EQ(s.ranges[i], 5.5f) << bearingOf(s, i);
    }
  }
  EXPECT_TRUE(std::isinf(s.ranges.front())) << "looking back down the ramp";
}

TEST(GroundReturns, DownARampTheFloorAtItsFootIsTheGroundAndAWallStaysAWall) {
  // Pitched 15 deg nose down, base_link 0.15 m above the floor at the foot: the laser (0.2 m
  // ahead, 0.4 m up) meets that floor where its beam has come down to it.
  const PlanarLaserMount mount;
  const GroundReturns g(GroundReturnParams{}, mount);
  const double pitch = 15 * kDeg;
  const double laser_z = -std::sin(pitch) * mount.x + std::cos(pitch) * mount.height;
  auto floor_at = [&](double bearing) { return (laser_z + 0.15) / (std::sin(pitch) * std::cos(bearing)); };
  EXPECT_NEAR(g.reach(0.0, 0.0, pitch), (laser_z + 0.1) / std::sin(pitch), 1e-9);
  LaserScan s = scanOf([&](double a) {
    if (std::abs(a) < 10 * kDeg) return 1.0f;  // a wall 1 m ahead, straight on: met 0.08 m up
    const double f = std::cos(a) > 0.05 ? floor_at(a) : INFINITY;
    return static_cast<float>(f < 5.6 ? f : INFINITY);
  });
  const LaserScan before = s;
  const int cleared = g.clear(&s, 0.0, pitch);
  EXPECT_GT(cleared, 0);
  for (std::size_t i = 0; i < s.ranges.size(); ++i) {
    const double a = bearingOf(s, i);
    if (std::abs(a) < 10 * kDeg) {
      EXPECT_FLOAT_EQ(s.ranges[i], 1.0f) << "the wall at " << a;
    } else if (std::isfinite(before.ranges[i])) {
      EXPECT_TRUE(std::isinf(s.ranges[i]) && s.ranges[i] > 0) << "the floor at " << a << " (" << before.ranges[i] << " m)";
    }
  }
}

TEST(GroundReturns, RolledTheLowSideSeesTheGroundTheHighSideDoesNot) {
  const GroundReturns g(GroundReturnParams{}, PlanarLaserMount{});
  const double roll = 20 * kDeg;  // REP 103: left side up
  EXPECT_TRUE(std::isinf(g.reach(M_PI / 2, roll, 0.0)));
  EXPECT_LT(g.reach(-M_PI / 2, roll, 0.0), 1.6);
  LaserScan s = scanOf([](double) { return 1.5f; });
  g.clear(&s, roll, 0.0);
  const std::size_t right = 85, left = 596;  // -90 and +90 deg
  EXPECT_NEAR(bearingOf(s, right), -M_PI / 2, 0.01);
  EXPECT_TRUE(std::isinf(s.ranges[right])) << "the right, low side at 1.5 m is ground";
  EXPECT_FLOAT_EQ(s.ranges[left], 1.5f) << "the left, high side";
}

TEST(GroundReturns, ErrorBeamsStayAndBadParametersAreRefused) {
  const GroundReturns g(GroundReturnParams{}, PlanarLaserMount{});
  LaserScan s = scanOf([](double) { return NAN; });
  s.ranges[0] = -INFINITY;
  s.ranges[1] = 0.01f;  // below range_min: an error code
  EXPECT_EQ(g.clear(&s, 0.0, 40 * kDeg), 0);
  EXPECT_TRUE(std::isnan(s.ranges[5]));
  EXPECT_EQ(s.ranges[0], -INFINITY);
  EXPECT_FLOAT_EQ(s.ranges[1], 0.01f);
  GroundReturnParams off;
  off.margin = 0.0;
  LaserScan floor = scanOf([](double) { return 1.0f; });
  EXPECT_EQ(GroundReturns(off, PlanarLaserMount{}).clear(&floor, 0.0, 40 * kDeg), 0) << "margin 0: off";
  GroundReturnParams bad;
  bad.margin = -1.0;
  EXPECT_THROW(GroundReturns(bad, PlanarLaserMount{}), std::invalid_argument);
  EXPECT_THROW(GroundReturns(GroundReturnParams{}, PlanarLaserMount{0.2, 0.0}), std::invalid_argument);
}

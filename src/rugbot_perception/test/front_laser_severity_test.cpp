// SPDX-License-Identifier: BSD-3-Clause
// Values computed by hand from Algorithms III.1 and III.2 with Table I.
#include "rugbot_perception/front_laser_severity.h"

#include <cmath>
#include <limits>
#include <stdexcept>

#include <gtest/gtest.h>

using namespace rugbot_perception;

namespace {
constexpr std::size_t kBeams = 682;  // right 0..255, front 256..426, left 427..681

LaserScan openScan(float range = 4.0f) {
  LaserScan s;
  s.ranges.assign(kBeams, range);
  s.angle_min = -2.0944f;
  s.angle_increment = 4.1888f / (kBeams - 1);
  s.range_min = 0.02f;
  s.range_max = 5.6f;
  return s;
}
const double kGamma = 0.693 / (0.60 - 0.31);
}  // namespace

TEST(FrontLaserSeverity, SectorsFollowTheBeamCount) {
  std::size_t a, b;
  FrontLaserSeverity::sector(682, 0.0, 3.0 / 8.0, &a, &b);
  EXPECT_EQ(a, 0u);
  EXPECT_EQ(b, 256u);
  FrontLaserSeverity::sector(682, 3.0 / 8.0, 5.0 / 8.0, &a, &b);
  EXPECT_EQ(a, 256u);
  EXPECT_EQ(b, 427u);
  FrontLaserSeverity::sector(180, 5.0 / 8.0, 1.0, &a, &b);
  EXPECT_EQ(a, 113u);
  EXPECT_EQ(b, 180u);
}

TEST(FrontLaserSeverity, OpenSpaceIsFrontPointOneAndNoObstacle) {
  FrontLaserSeverity sev{FrontLaserParams{}};
  const FrontSeverities s = sev.compute(openScan());
  EXPECT_DOUBLE_EQ(s.front, 0.1);
  EXPECT_DOUBLE_EQ(s.left, 0.0);
  EXPECT_DOUBLE_EQ(s.right, 0.0);
  EXPECT_FALSE(s.obstacle);
}

TEST(FrontLaserSeverity, SideExponentialAndDampingBeyondIgnoreSide) {
  FrontLaserSeverity sev{FrontLaserParams{}};
  LaserScan scan = openScan();
  scan.ranges[600] = 0.45f;  // left, front open: exp(-gamma 0.14), then damped by 0.2
  scan.ranges[10] = 0.30f;   // right within d_SD: 1.0, damped to 0.2
  const FrontSeverities s = sev.compute(scan);
  EXPECT_NEAR(s.left, 0.2 * std::exp(-kGamma * (0.45 - 0.31)), 1e-6);
  EXPECT_NEAR(s.right, 0.2, 1e-9);
  EXPECT_DOUBLE_EQ(s.front, 0.1);
  EXPECT_TRUE(s.obstacle);
}

TEST(FrontLaserSeverity, SideBeyondSideMaxIsIgnored) {
  FrontLaserSeverity sev{FrontLaserParams{}};
  LaserScan scan = openScan();
  scan.ranges[500] = 0.71f;
  scan.ranges[300] = 0.5f;  // front in the ramp: sides not damped
  const FrontSeverities s = sev.compute(scan);
  EXPECT_DOUBLE_EQ(s.left, 0.0);
  EXPECT_NEAR(s.front, (0.60 - 0.5) / (0.60 - 0.28), 1e-6);
}

TEST(FrontLaserSeverity, FrontBranches) {
  FrontLaserSeverity sev{FrontLaserParams{}};
  LaserScan scan = openScan();
  scan.ranges[341] = 0.25f;  // d <= d_min
  EXPECT_DOUBLE_EQ(sev.compute(scan).front, 1.0);
  scan.ranges[341] = 0.40f;  // ramp
  EXPECT_NEAR(sev.compute(scan).front, 0.2 / 0.32, 1e-6);
  scan.ranges[341] = 0.5999f;  // just below d_IgnoreSide: near 0 (the paper's jump)
  EXPECT_NEAR(sev.compute(scan).front, 0.0001 / 0.32, 1e-5);
  scan.ranges[341] = 0.60f;  // at d_IgnoreSide: 0.1
  EXPECT_DOUBLE_EQ(sev.compute(scan).front, 0.1);
  // With the front within the ramp, a left obstacle at 0.45 keeps its full severity.
  scan.ranges[341] = 0.40f;
  scan.ranges[600] = 0.45f;
  EXPECT_NEAR(sev.compute(scan).left, std::exp(-kGamma * 0.14), 1e-6);
}

TEST(FrontLaserSeverity, ErrorBeamsAreIgnoredAndMinusInfIsTooClose) {
  FrontLaserSeverity sev{FrontLaserParams{}};
  LaserScan scan = openScan();
  scan.ranges[300] = std::numeric_limits<float>::quiet_NaN();
  scan.ranges[301] = std::numeric_limits<float>::infinity();
  scan.ranges[302] = 0.0f;    // below range_min: an error code
  scan.ranges[303] = 9.0f;    // above range_max
  EXPECT_DOUBLE_EQ(sev.compute(scan).front, 0.1);
  scan.ranges[304] = -std::numeric_limits<float>::infinity();  // REP 117: too close
  EXPECT_DOUBLE_EQ(sev.compute(scan).front, 1.0);
}

TEST(FrontLaserSeverity, BlindSectorIsBlockedNotFree) {
  FrontLaserSeverity sev{FrontLaserParams{}};
  LaserScan scan = openScan(std::numeric_limits<float>::quiet_NaN());
  const FrontSeverities s = sev.compute(scan);
  EXPECT_TRUE(s.error);
  EXPECT_TRUE(s.obstacle);
  EXPECT_DOUBLE_EQ(s.front, 1.0);
  EXPECT_DOUBLE_EQ(s.left, 1.0);
  EXPECT_DOUBLE_EQ(s.right, 1.0);
  EXPECT_TRUE(sev.compute(LaserScan{}).error);  // no beams at all
}

TEST(FrontLaserSeverity, NothingWithinRangeIsFreeNotBlind) {
  // REP 117's +Inf: no return within range_max, as in an open hall. Algorithm III.2's far
  // branch: front 0.1, sides damped from 0.
  FrontLaserSeverity sev{FrontLaserParams{}};
  const FrontSeverities s = sev.compute(openScan(std::numeric_limits<float>::infinity()));
  EXPECT_FALSE(s.error);
  EXPECT_FALSE(s.obstacle);
  EXPECT_DOUBLE_EQ(s.front, 0.1);
  EXPECT_DOUBLE_EQ(s.left, 0.0);
  EXPECT_DOUBLE_EQ(s.right, 0.0);
}

TEST(LaserScan, ScanProblemNamesWhatCannotBeRead) {
  LaserScan ok = openScan();
  EXPECT_EQ(scanProblem(ok), "");
  LaserScan s = ok;
  s.ranges.clear();
  EXPECT_EQ(scanProblem(s), "no beams");
  s = ok;
  s.angle_increment = -s.angle_increment;
  EXPECT_NE(scanProblem(s).find("angle_increment"), std::string::npos);
  s = ok;
  s.range_max = s.range_min;
  EXPECT_NE(scanProblem(s).find("not a range"), std::string::npos);
  s = ok;
  s.range_min = 20.0f;
  s.range_max = 5600.0f;
  EXPECT_NE(scanProblem(s).find("metres"), std::string::npos);
}

TEST(FrontLaserSeverity, RejectsBadParameters) {
  FrontLaserParams p;
  p.d_min = 0.7;
  EXPECT_THROW(FrontLaserSeverity{p}, std::invalid_argument);
  p = FrontLaserParams{};
  p.f_front_max = 1.5;
  EXPECT_THROW(FrontLaserSeverity{p}, std::invalid_argument);
}

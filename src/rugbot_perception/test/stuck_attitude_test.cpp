// SPDX-License-Identifier: BSD-3-Clause
#include <cmath>
#include <limits>
#include <stdexcept>

#include <gtest/gtest.h>

#include "rugbot_perception/attitude_monitor.h"
#include "rugbot_perception/stuck_detector.h"

using namespace rugbot_perception;

TEST(StuckDetector, StuckOnlyAfterAFullWindowWithoutMotion) {
  StuckParams p;  // 0.5 s, 10 samples
  StuckDetector d(p);
  // Odometry at 50 Hz, standing still: sampled every 0.5 s, full after 9 periods (4.5 s).
  int t_ms = 0;
  for (; t_ms < 4500; t_ms += 20) {
    d.addOdometry(t_ms / 1000.0, 1.0, 2.0, 0.3);
    EXPECT_FALSE(d.stuck()) << "at " << t_ms << " ms";
  }
  d.addOdometry(4.5, 1.0, 2.0, 0.3);
  EXPECT_TRUE(d.stuck());
}

TEST(StuckDetector, MotionOverTheWindowIsNotStuck) {
  StuckDetector d{StuckParams{}};
  for (int i = 0; i < 10; ++i) d.addOdometry(0.5 * i, 0.006 * i, 0.0, 0.0);  // 5.4 cm in 4.5 s
  EXPECT_FALSE(d.stuck());
  StuckDetector turning{StuckParams{}};
  for (int i = 0; i < 10; ++i) turning.addOdometry(0.5 * i, 0.0, 0.0, 0.012 * i);  // 0.108 rad
  EXPECT_FALSE(turning.stuck());
  StuckDetector wrap{StuckParams{}};  // yaw across +-pi is a small rotation
  for (int i = 0; i < 10; ++i) wrap.addOdometry(0.5 * i, 0.0, 0.0, i % 2 ? M_PI - 0.01 : -M_PI + 0.01);
  EXPECT_TRUE(wrap.stuck());
}

TEST(StuckDetector, TimeGoingBackwardsRestartsTheWindow) {
  StuckDetector d{StuckParams{}};
  for (int i = 0; i < 10; ++i) d.addOdometry(10.0 + 0.5 * i, 0.0, 0.0, 0.0);
  EXPECT_TRUE(d.stuck());
  d.addOdometry(1.0, 0.0, 0.0, 0.0);
  EXPECT_FALSE(d.stuck());
}

TEST(StuckDetector, RejectsBadParameters) {
  StuckParams p;
  p.window = 1;
  EXPECT_THROW(StuckDetector{p}, std::invalid_argument);
}

TEST(AttitudeMonitor, RampsFromWarnToMaxTowardsTheLowSide) {
  AttitudeMonitor m{AttitudeParams{}};
  EXPECT_FALSE(m.evaluate(0.2, -0.3).set);
  const AttitudeSeverity s = m.evaluate(0.48, 0.0);  // halfway from 0.35 to 0.61
  EXPECT_TRUE(s.set);
  EXPECT_NEAR(s.right, 0.5, 1e-9);
  EXPECT_DOUBLE_EQ(s.left, 0.0);
  EXPECT_NEAR(s.severity, 0.5, 1e-9);
  EXPECT_DOUBLE_EQ(m.evaluate(0.0, -1.0).back, 1.0);  // nose far up: danger of tipping backwards
  EXPECT_TRUE(m.evaluate(std::numeric_limits<double>::quiet_NaN(), 0.0).set);
}

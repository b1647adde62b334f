// SPDX-License-Identifier: BSD-3-Clause
#include <limits>
#include <stdexcept>

#include <gtest/gtest.h>

#include "rugbot_perception/stall_monitor.h"

using namespace rugbot_perception;

TEST(StallMonitor, AStallStallsOnlyOnceItHasLastedMinStallTime) {
  StallMonitor m(StallParams{0.3});
  // Reports at 20 Hz, the left track at its limit from 1.0 s on.
  for (int k = 0; k <= 20; ++k) m.add(0.05 * k, false, false, false);
  EXPECT_FALSE(m.left());
  for (int k = 0; k < 6; ++k) {
    m.add(1.0 + 0.05 * k, true, false, false);
    EXPECT_FALSE(m.left()) << "after " << 0.05 * k << " s";
  }
  m.add(1.3, true, false, false);
  EXPECT_TRUE(m.left());
  EXPECT_FALSE(m.right());
  EXPECT_FALSE(m.flipper());
  m.add(1.35, false, false, false);
  EXPECT_FALSE(m.left()) << "a free report ends the stall at once";
}

TEST(StallMonitor, BlipsAtTurnStartsNeverAddUp) {
  StallMonitor m(StallParams{0.3});
  // One stalled report in three, for 5 s: each a moment at the current limit, none lasting.
  for (int k = 0; k < 100; ++k) {
    m.add(0.05 * k, k % 3 == 0, k % 3 == 0, false);
    EXPECT_FALSE(m.left() || m.right()) << "at " << 0.05 * k << " s";
  }
}

TEST(StallMonitor, EachMotorIsTimedOnItsOwn) {
  StallMonitor m(StallParams{0.3});
  m.add(0.0, true, false, false);
  m.add(0.2, true, false, true);
  m.add(0.35, true, true, true);
  EXPECT_TRUE(m.left());
  EXPECT_FALSE(m.right()) << "stalled since 0.35 s only";
  EXPECT_FALSE(m.flipper()) << "stalled since 0.2 s only";
  m.add(0.55, true, true, true);
  EXPECT_TRUE(m.flipper());
  EXPECT_FALSE(m.right());
}

TEST(StallMonitor, ZeroMinStallTimeIsEveryReportAsItComes) {
  StallMonitor m(StallParams{0.0});
  m.add(2.0, false, true, false);
  EXPECT_TRUE(m.right());
  EXPECT_FALSE(m.left());
}

TEST(StallMonitor, TimeGoingBackwardsForgetsTheStall) {
  StallMonitor m(StallParams{0.3});
  for (int k = 0; k <= 10; ++k) m.add(10.0 + 0.05 * k, true, false, false);
  EXPECT_TRUE(m.left());
  m.add(0.0, true, false, false);  // a bag looped
  EXPECT_FALSE(m.left());
  m.add(0.3, true, false, false);
  EXPECT_TRUE(m.left());
}

TEST(StallMonitor, RejectsABadMinStallTime) {
  EXPECT_THROW(StallMonitor(StallParams{-0.1}), std::invalid_argument);
  EXPECT_THROW(StallMonitor(StallParams{std::numeric_limits<double>::quiet_NaN()}), std::invalid_argument);
}

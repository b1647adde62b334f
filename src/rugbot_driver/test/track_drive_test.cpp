// SPDX-License-Identifier: BSD-3-Clause
#include "rugbot_driver/track_drive.h"

#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>

#include <gtest/gtest.h>

using rugbot_driver::BodyTwist;
using rugbot_driver::TrackDrive;
using rugbot_driver::TrackDriveParams;
using rugbot_driver::TrackSpeeds;

TEST(TrackDrive, TwistRoundTrip) {
  TrackDrive drive{TrackDriveParams{}};
  const TrackSpeeds s = drive.fromTwist(BodyTwist{0.5, 1.0});
  EXPECT_DOUBLE_EQ(s.left, 0.5 - 0.21);
  EXPECT_DOUBLE_EQ(s.right, 0.5 + 0.21);
  const BodyTwist t = drive.toTwist(s);
  EXPECT_DOUBLE_EQ(t.linear, 0.5);
  EXPECT_DOUBLE_EQ(t.angular, 1.0);
}

TEST(TrackDrive, ClampsNonFiniteAndOutOfRange) {
  TrackDrive drive{TrackDriveParams{}};
  TrackSpeeds s{std::numeric_limits<double>::quiet_NaN(), 9.0,
                std::numeric_limits<double>::quiet_NaN()};
  EXPECT_TRUE(drive.clamp(&s, 0.3));
  EXPECT_EQ(s.left, 0.0);
  EXPECT_EQ(s.right, 0.0) << "a non-finite track stops both: no pivot on the other";
  EXPECT_EQ(s.flipper, 0.3);  // a NaN flipper command keeps the current angle

  TrackSpeeds inf{-std::numeric_limits<double>::infinity(), -2.0, 5.0};
  EXPECT_TRUE(drive.clamp(&inf, 0.0));
  EXPECT_EQ(inf.left, 0.0);
  EXPECT_EQ(inf.right, 0.0);
  EXPECT_EQ(inf.flipper, 1.57);

  TrackSpeeds fast{2.5, -9.0, 0.0};  // finite and beyond the limit: cut to it, per track
  EXPECT_TRUE(drive.clamp(&fast, 0.0));
  EXPECT_EQ(fast.left, 1.75);
  EXPECT_EQ(fast.right, -1.75);

  // Every command with a non-finite speed, 10^4 of them, puts zero speed out (issue 40).
  std::mt19937 rng(40);
  const double bad[] = {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity(),
                        -std::numeric_limits<double>::infinity()};
  std::uniform_real_distribution<double> speed(-1e9, 1e9);
  for (int k = 0; k < 10000; ++k) {
    TrackSpeeds c{speed(rng), speed(rng), 0.0};
    (k % 2 ? c.left : c.right) = bad[k % 3];
    ASSERT_TRUE(drive.clamp(&c, 0.0));
    ASSERT_EQ(c.left, 0.0);
    ASSERT_EQ(c.right, 0.0);
  }

  TrackSpeeds ok{0.4, -0.4, 0.1};
  EXPECT_FALSE(drive.clamp(&ok, 0.0));
  EXPECT_EQ(ok.left, 0.4);
}

TEST(TrackDrive, RejectsBadParameters) {
  TrackDriveParams p;
  p.track_separation = 0.0;
  EXPECT_THROW(TrackDrive{p}, std::invalid_argument);
  p = TrackDriveParams{};
  p.max_track_speed = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(TrackDrive{p}, std::invalid_argument);
  p = TrackDriveParams{};
  p.min_flipper = 2.0;
  EXPECT_THROW(TrackDrive{p}, std::invalid_argument);
}

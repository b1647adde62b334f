// SPDX-License-Identifier: BSD-3-Clause
#include "rugbot_driver/kinematic_base.h"

#include <cmath>

#include <gtest/gtest.h>

using rugbot_driver::KinematicBase;
using rugbot_driver::KinematicBaseParams;
using rugbot_driver::TrackSpeeds;

namespace {
void run(KinematicBase* base, double seconds, double dt = 0.01) {
  for (int i = 0; i < static_cast<int>(std::lround(seconds / dt)); ++i) base->step(dt);
}
}  // namespace

TEST(KinematicBase, DrivesStraightWithAccelerationRamp) {
  KinematicBaseParams p;
  p.max_track_accel = 1.0;
  KinematicBase base(p);
  base.command(TrackSpeeds{0.5, 0.5, 0.0});
  run(&base, 0.5);  // the ramp to 0.5 m/s takes 0.5 s and covers 0.125 m
  EXPECT_NEAR(base.speeds().left, 0.5, 1e-9);
  EXPECT_NEAR(base.pose().x, 0.125, 1e-9);
  run(&base, 2.0);
  EXPECT_NEAR(base.pose().x, 1.125, 1e-9);
  EXPECT_NEAR(base.pose().y, 0.0, 1e-12);
  EXPECT_NEAR(base.pose().yaw, 0.0, 1e-12);
}

TEST(KinematicBase, TurnsInPlace) {
  KinematicBaseParams p;
  p.max_track_accel = 1e6;  // instant
  KinematicBase base(p);
  const double v = 0.21;  // with 0.42 m separation: 1 rad/s
  base.command(TrackSpeeds{-v, v, 0.0});
  const double dt = M_PI / 2000.0;
  run(&base, M_PI / 2.0, dt);
  // The first step ramps from standstill, so it turns half as far: 0.5 dt [rad] behind.
  EXPECT_NEAR(base.pose().yaw, M_PI / 2.0 - 0.5 * dt, 1e-9);
  EXPECT_NEAR(base.pose().x, 0.0, 1e-9);
}

TEST(KinematicBase, ConstantArcEndsOnTheCircle) {
  KinematicBaseParams p;
  p.max_track_accel = 1e6;
  KinematicBase base(p);
  base.command(base.drive().fromTwist({0.5, 0.5}));  // radius 1 m
  run(&base, 2.0 * M_PI, 0.001);                      // half a circle at 0.5 rad/s
  EXPECT_NEAR(base.pose().x, 0.0, 1e-3);
  EXPECT_NEAR(base.pose().y, 2.0, 1e-3);
}

TEST(KinematicBase, FlipperSlewsAtItsSpeed) {
  KinematicBaseParams p;
  p.flipper_speed = 0.5;
  KinematicBase base(p);
  base.command(TrackSpeeds{0.0, 0.0, 1.0});
  run(&base, 1.0);
  EXPECT_NEAR(base.speeds().flipper, 0.5, 1e-9);
  run(&base, 2.0);
  EXPECT_NEAR(base.speeds().flipper, 1.0, 1e-9);
}

TEST(KinematicBase, ClampedCommandIsReported) {
  KinematicBase base{KinematicBaseParams{}};
  EXPECT_TRUE(base.command(TrackSpeeds{3.0, 0.0, 0.0}));
  EXPECT_FALSE(base.command(TrackSpeeds{1.0, 0.0, 0.0}));
}

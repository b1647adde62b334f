// SPDX-License-Identifier: BSD-3-Clause
#include "rugbot_autonomy/supervisor.h"

#include <stdexcept>

#include <gtest/gtest.h>

using rugbot_autonomy::Supervisor;
using Mode = Supervisor::Mode;

TEST(Supervisor, StoppedAtLaunchRunsOnStartAndGoesStaleWithoutData) {
  Supervisor s(0.5);
  EXPECT_EQ(s.update(0.0), Mode::kStopped);
  s.sensorData(1.0);
  s.start();
  EXPECT_EQ(s.update(1.4), Mode::kRunning);
  EXPECT_EQ(s.update(1.6), Mode::kStale);  // 0.6 s since the last Situation
  s.sensorData(1.7);
  EXPECT_EQ(s.update(1.7), Mode::kRunning);
}

TEST(Supervisor, TeleopTakesOverAndAutonomyResumesOnlyOnStart) {
  Supervisor s(0.5);
  s.start();
  s.teleop();
  s.sensorData(2.0);
  EXPECT_EQ(s.update(2.0), Mode::kTeleop);
  EXPECT_EQ(s.update(9.0), Mode::kTeleop);  // never falls back to autonomy by itself
  s.start();
  s.sensorData(9.0);
  EXPECT_EQ(s.update(9.0), Mode::kRunning);
  s.stop();
  EXPECT_EQ(s.update(9.0), Mode::kStopped);
}

TEST(Supervisor, RejectsBadTimeout) { EXPECT_THROW(Supervisor(0.0), std::invalid_argument); }

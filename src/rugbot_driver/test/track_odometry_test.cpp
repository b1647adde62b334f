// SPDX-License-Identifier: BSD-3-Clause
#include "rugbot_driver/track_odometry.h"

#include <cmath>
#include <stdexcept>

#include <gtest/gtest.h>

using rugbot_driver::TrackOdometry;
using rugbot_driver::TrackOdometryParams;

namespace {

constexpr double kDt = 0.01;

/** A gyro whose heading is the true one plus its bias, integrated: what the XSens reports. */
struct DriftingGyro {
  double bias = 0.0;  // [rad/s]
  double heading = 0.0;
  double advance(double true_rate) { return heading += (true_rate + bias) * kDt; }
};

/** Feeds `seconds` of belt speeds, the body turning at `rate`, into the odometry. */
void run(TrackOdometry* odo, DriftingGyro* gyro, double left, double right, double rate, double seconds) {
  for (int i = 0; i < static_cast<int>(std::lround(seconds / kDt)); ++i)
    odo->update(left, right, gyro->advance(rate), 0.0, kDt);
}

}  // namespace

TEST(TrackOdometry, StandingItHoldsItsHeadingWhileTheGyroDrifts) {
  TrackOdometry odo;
  DriftingGyro gyro{0.01};  // 0.57 deg/s, as the simulated gyro drifted in a mission
  run(&odo, &gyro, 0.0, 0.0, 0.0, 60.0);
  EXPECT_NEAR(gyro.heading, 0.6, 1e-9) << "the gyro itself drifted 34 deg";
  // Only the settle time before the hold integrates the drift, less the bias not yet known.
  EXPECT_NEAR(odo.yaw(), 0.0, 0.01 * 0.32);
  EXPECT_EQ(odo.angular(), 0.0);
  EXPECT_TRUE(odo.standing());
  EXPECT_NEAR(odo.gyroBias(), 0.01, 1e-9);
}

TEST(TrackOdometry, TheBiasMeasuredStandingIsTakenOffWhileItDrives) {
  DriftingGyro gyro{0.01};
  TrackOdometry odo;
  run(&odo, &gyro, 0.0, 0.0, 0.0, 5.0);
  const double held = odo.yaw();
  run(&odo, &gyro, 0.3, 0.3, 0.0, 10.0);  // 3 m straight on
  EXPECT_FALSE(odo.standing());
  EXPECT_NEAR(odo.yaw(), held, 1e-9) << "driving straight, the bias alone turned the gyro 6 deg";
  EXPECT_NEAR(odo.x(), 3.0 * std::cos(held), 1e-6);
  EXPECT_NEAR(odo.linear(), 0.3, 1e-12);
  EXPECT_NEAR(odo.angular(), 0.0, 1e-9);

  // A turn in place is measured in full: its belts run, so nothing of it is held.
  run(&odo, &gyro, -0.21, 0.21, 0.5, 3.14);
  EXPECT_NEAR(std::remainder(odo.yaw() - held, 2 * M_PI), 1.57, 1e-6);
  EXPECT_NEAR(odo.angular(), 0.5, 1e-6);
}

TEST(TrackOdometry, AStopTooShortToMeasureKeepsTheLastBias) {
  DriftingGyro gyro{0.01};
  TrackOdometry odo;
  run(&odo, &gyro, 0.0, 0.0, 0.0, 3.0);
  ASSERT_NEAR(odo.gyroBias(), 0.01, 1e-9);
  gyro.bias = 0.02;  // the bias walked, but the next stop is too short to tell
  run(&odo, &gyro, 0.2, 0.2, 0.0, 1.0);
  run(&odo, &gyro, 0.0, 0.0, 0.0, 0.8);
  EXPECT_NEAR(odo.gyroBias(), 0.01, 1e-9);
  run(&odo, &gyro, 0.0, 0.0, 0.0, 1.0);
  EXPECT_NEAR(odo.gyroBias(), 0.02, 1e-9) << "held 1.5 s: measured again";
}

TEST(TrackOdometry, TheStartIsYawZeroWhereverTheGyroPoints) {
  TrackOdometry odo;
  odo.update(0.0, 0.0, 3.0, 0.0, kDt);
  odo.update(0.2, 0.2, 3.0 + 0.002, 0.0, kDt);
  EXPECT_NEAR(odo.yaw(), 0.002, 1e-12);
  // Across the gyro's +-pi seam the heading keeps on turning.
  TrackOdometry seam;
  seam.update(0.1, -0.1, M_PI - 0.01, 0.0, kDt);
  seam.update(0.1, -0.1, -M_PI + 0.01, 0.0, kDt);
  EXPECT_NEAR(seam.yaw(), 0.02, 1e-9);
}

TEST(TrackOdometry, RejectsBadParameters) {
  TrackOdometryParams p;
  p.bias_window = 0.0;
  EXPECT_THROW(TrackOdometry{p}, std::invalid_argument);
  p = TrackOdometryParams();
  p.settle = -1.0;
  EXPECT_THROW(TrackOdometry{p}, std::invalid_argument);
  p = TrackOdometryParams();
  p.standstill_speed = std::nan("");
  EXPECT_THROW(TrackOdometry{p}, std::invalid_argument);
}

// SPDX-License-Identifier: BSD-3-Clause
// The robot's dynamics against what the Rugbot does: drives straight, climbs what its wheels and
// flippers reach, cannot climb 25 cm, survives an 18 cm drop, tips on a steep side slope, stalls
// against a wall, and reads the ramp's pitch through the gyro.
#include <gtest/gtest.h>

#include <cmath>

#include "sim_test_worlds.h"

namespace rugbot_driver {
namespace sim {
namespace {

using testing::quietParams;

double pitchOf(const Eigen::Isometry3d& pose) {
  return std::asin(std::clamp(-pose.linear()(2, 0), -1.0, 1.0));
}

/** Drives with a constant command for `seconds`, refreshing it as a commander would. */
void drive(Simulator* sim, double left, double right, double flipper, double seconds) {
  const int steps = static_cast<int>(std::lround(seconds * sim->params().physics_rate));
  for (int i = 0; i < steps; ++i) {
    if (i % 10 == 0) sim->command(TrackSpeeds{left, right, flipper});
    sim->step();
  }
}

TEST(Physics, SettlesOnFlatGroundAtRest) {
  Simulator sim(testing::flatWorld(), quietParams());
  sim.run(1.0);
  const RobotState& s = sim.output().robot;
  EXPECT_NEAR(s.pose.translation().z(), 0.0, 0.01);
  EXPECT_NEAR(s.pose.translation().x(), 0.0, 0.005);
  EXPECT_LT(s.linear_velocity.norm(), 0.01);
}

TEST(Physics, DrivesOneMetreWithinTwoPercent) {
  Simulator sim(testing::flatWorld(), quietParams());
  sim.run(0.5);
  // Drive at 0.5 m/s and brake (at the belts' 3 m/s^2) so that the belts turn 1 m in all: the
  // robot, and its odometry, must cover 1 m within 2 percent.
  const double v = 0.5, braking = v * v / (2 * sim.params().robot.max_track_accel);
  for (int i = 0; i < 2000 && sim.output().odometry.x < 1.0 - braking; ++i) {
    sim.command(TrackSpeeds{v, v, 0.0});
    sim.step();
  }
  drive(&sim, 0.0, 0.0, 0.0, 1.0);
  const Eigen::Vector3d p = sim.output().robot.pose.translation();
  EXPECT_NEAR(p.x(), 1.0, 0.02);
  EXPECT_NEAR(p.y(), 0.0, 0.02);
  EXPECT_NEAR(sim.output().odometry.x, p.x(), 0.02);
}

TEST(Physics, TurnsOnTheSpotAndOdometryFollowsTheGyro) {
  Simulator sim(testing::flatWorld(), quietParams());
  drive(&sim, -0.2, 0.2, 0.0, 1.5);
  drive(&sim, 0.0, 0.0, 0.0, 0.5);
  const Eigen::Matrix3d r = sim.output().robot.pose.linear();
  const double yaw = std::atan2(r(1, 0), r(0, 0));
  // Kinematically 0.4 m/s / 0.42 m * 1.5 s = 1.43 rad; the tracks' lateral skid costs some.
  EXPECT_GT(yaw, 0.8) << "a skid-steer turn in place must turn left";
  EXPECT_LT(yaw, 1.5);
  EXPECT_NEAR(std::remainder(sim.output().odometry.yaw - yaw, 2 * M_PI), 0.0, 0.02);
  EXPECT_LT(sim.output().robot.pose.translation().head<2>().norm(), 0.1);
}

TEST(Physics, ClimbsATenCentimetreStepWithFlippers) {
  Simulator sim(testing::stepWorld(0.10), quietParams());
  drive(&sim, 0.4, 0.4, 0.35, 8.0);
  const Eigen::Vector3d p = sim.output().robot.pose.translation();
  EXPECT_NEAR(p.z(), 0.10, 0.02) << "x = " << p.x();
  EXPECT_GT(p.x(), 1.0);
}

TEST(Physics, CannotClimbATwentyFiveCentimetreStep) {
  for (double flipper : {0.0, 0.35, 0.7}) {
    SCOPED_TRACE(flipper);
    Simulator sim(testing::stepWorld(0.25), quietParams());
    drive(&sim, 0.4, 0.4, flipper, 8.0);
    const Eigen::Isometry3d& pose = sim.output().robot.pose;
    const Eigen::Vector3d centre = pose * Eigen::Vector3d(0, 0, 0.15);
    const bool on_top = centre.x() > 0.7 && pose.linear()(2, 2) > 0.9 && pose.translation().z() > 0.2;
    EXPECT_FALSE(on_top) << "x " << centre.x() << " z " << pose.translation().z();
  }
}

TEST(Physics, DropsEighteenCentimetresUnharmed) {
  Simulator sim(testing::ledgeWorld(0.18), quietParams());
  std::vector<SimEvent> events;
  for (int i = 0; i < 6 * 200; ++i) {
    if (i % 10 == 0) sim.command(TrackSpeeds{0.4, 0.4, 0.0});
    sim.step();
    events.insert(events.end(), sim.output().events.begin(), sim.output().events.end());
  }
  const RobotState& s = sim.output().robot;
  EXPECT_NEAR(s.pose.translation().z(), 0.0, 0.02);
  EXPECT_GT(s.pose.linear()(2, 2), std::cos(0.2)) << "upright after the drop";
  double fall = 0.0;
  for (const auto& e : events) {
    EXPECT_NE(e.type, SimEvent::Type::TipOver);
    if (e.type == SimEvent::Type::Fall) fall = std::max(fall, e.height);
  }
  EXPECT_GT(fall, 0.08) << "the drop is reported as a fall with its height";
  EXPECT_LT(fall, 0.20);
}

TEST(Physics, TipsOverOnASteepSideSlopeButNotOnAGentleOne) {
  auto tipped = [](double angle) {
    Simulator sim(testing::sideSlopeWorld(angle), quietParams());
    for (int i = 0; i < 3 * 200; ++i)
      for (const auto& e : sim.step().events)
        if (e.type == SimEvent::Type::TipOver) return true;
    return false;
  };
  EXPECT_FALSE(tipped(25 * M_PI / 180));
  EXPECT_TRUE(tipped(65 * M_PI / 180));
}

TEST(Physics, ReadsRampPitchThroughTheGyroWithinOneDegree) {
  const double angle = 15 * M_PI / 180;
  Simulator sim(testing::rampWorld(angle), quietParams());
  drive(&sim, 0.3, 0.3, 0.0, 2.0);
  ASSERT_GT(sim.output().robot.pose.translation().z(), 0.3) << "climbed the ramp";
  const Eigen::Quaterniond q = sim.output().imu_sample.orientation;
  const double pitch = pitchOf(Eigen::Isometry3d(q));
  EXPECT_NEAR(pitch, -angle, 1.0 * M_PI / 180) << "nose up is negative pitch (REP 103)";
}

TEST(Physics, TrackPushingAWallStallsItsMotor) {
  World w = testing::flatWorld();
  w.bodies.push_back(testing::box("wall", Eigen::Vector3d(1.0, 0, 0.5), Eigen::Vector3d(0.2, 3, 1)));
  Simulator sim(w, quietParams());
  drive(&sim, 0.5, 0.5, 0.0, 3.0);
  const MotorSample& m = sim.output().motors;
  EXPECT_TRUE(m.left.stalled);
  EXPECT_TRUE(m.right.stalled);
  EXPECT_GT(m.left.current, 5.0);
  EXPECT_LT(sim.output().robot.pose.translation().x(), 0.5);
  bool collision = false;
  drive(&sim, 0.0, 0.0, 0.0, 0.1);
  Simulator again(w, quietParams());
  for (int i = 0; i < 600 && !collision; ++i) {
    if (i % 10 == 0) again.command(TrackSpeeds{0.5, 0.5, 0.0});
    for (const auto& e : again.step().events) collision |= e.type == SimEvent::Type::Collision && e.what == "wall";
  }
  EXPECT_TRUE(collision);
}

TEST(Physics, FreeTracksDoNotStall) {
  Simulator sim(testing::flatWorld(), quietParams());
  drive(&sim, 0.5, 0.5, 0.0, 2.0);
  EXPECT_FALSE(sim.output().motors.left.stalled);
  EXPECT_LT(sim.output().motors.left.current, 3.0);
}

TEST(Physics, ClampsBadCommands) {
  Simulator sim(testing::flatWorld(), quietParams());
  EXPECT_TRUE(sim.command(TrackSpeeds{std::nan(""), 99.0, std::numeric_limits<double>::infinity()}));
  EXPECT_FALSE(sim.command(TrackSpeeds{0.1, 0.1, 0.0}));
  EXPECT_TRUE(sim.command(TrackSpeeds{std::nan(""), 99.0, 0.0}));
  sim.run(1.0);
  EXPECT_LE(sim.output().robot.right.target, sim.params().robot.max_track_speed);
  EXPECT_EQ(sim.output().robot.left.target, 0.0);
}

TEST(Physics, DeadmanStopsTheTracks) {
  Simulator sim(testing::flatWorld(), quietParams());
  sim.command(TrackSpeeds{0.5, 0.5, 0.0});
  sim.run(2.0);
  EXPECT_EQ(sim.output().robot.left.target, 0.0);
  EXPECT_LT(sim.output().robot.linear_velocity.norm(), 0.02);
  EXPECT_NEAR(sim.output().robot.pose.translation().x(), 0.5 * 0.5, 0.08);
}

}  // namespace
}  // namespace sim
}  // namespace rugbot_driver

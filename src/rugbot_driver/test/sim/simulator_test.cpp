// SPDX-License-Identifier: BSD-3-Clause
#include <cmath>

#include <gtest/gtest.h>

#include "rugbot_driver/sim/world_loader.h"
#include "sim_test_worlds.h"

namespace rugbot_driver {
namespace sim {
namespace {

World arena(const std::string& name) {
  std::vector<std::string> warnings;
  return loadWorld(std::string(RUGBOT_WORLDS_DIR) + "/" + name, &warnings);
}

/** Runs a short scripted drive and folds every output into a digest of exact bits. */
std::vector<float> runScript(uint32_t seed) {
  SimulatorParams p = testing::quietParams(true);
  p.seed = seed;
  Simulator sim(arena("orange_arena.world"), p);
  std::vector<float> digest;
  for (int i = 0; i < 400; ++i) {
    if (i % 20 == 0) sim.command(TrackSpeeds{0.4 + 0.001 * i, 0.3, 0.1});
    const SimOutput& o = sim.step();
    if (o.front_scan) digest.insert(digest.end(), o.front_ranges.begin(), o.front_ranges.end());
    if (o.down_scan) digest.insert(digest.end(), o.down_ranges.begin(), o.down_ranges.end());
    if (o.imu) digest.push_back(static_cast<float>(o.imu_sample.angular_velocity.z()));
    if (o.swissranger) digest.push_back(o.swissranger_frame.points[176 * 72 + 88].x());
    if (o.stereo) digest.push_back(o.stereo_frame.points[160 * 60 + 80].x());
    if (o.webcam) digest.push_back(o.webcam_frame.rgb[3 * (160 * 60 + 80)]);
    if (o.thermal) digest.push_back(o.thermal_frame.celsius[160 * 60 + 80]);
    if (o.co2) digest.push_back(static_cast<float>(o.co2_ppm));
    digest.push_back(static_cast<float>(o.robot.pose.translation().x()));
  }
  return digest;
}

TEST(Simulator, SameSeedSameOutputsBitForBit) {
  const std::vector<float> a = runScript(42), b = runScript(42), c = runScript(43);
  ASSERT_EQ(a.size(), b.size());
  EXPECT_EQ(0, std::memcmp(a.data(), b.data(), a.size() * sizeof(float)));
  EXPECT_NE(a, c);
}

TEST(Simulator, EverySensorAtItsRate) {
  Simulator sim(arena("yellow_arena.world"), testing::quietParams(true));
  int front = 0, down = 0, imu = 0, odom = 0, motor = 0, sr = 0, stereo = 0, cam = 0, thermal = 0, co2 = 0;
  for (int i = 0; i < 400; ++i) {  // 2 s
    const SimOutput& o = sim.step();
    front += o.front_scan;
    down += o.down_scan;
    imu += o.imu;
    odom += o.odom;
    motor += o.motor;
    sr += o.swissranger;
    stereo += o.stereo;
    cam += o.webcam;
    thermal += o.thermal;
    co2 += o.co2;
  }
  EXPECT_EQ(front, 20);
  EXPECT_EQ(down, 20);
  EXPECT_EQ(imu, 200);
  EXPECT_EQ(odom, 100);
  EXPECT_EQ(motor, 40);
  EXPECT_EQ(sr, 10);
  EXPECT_EQ(stereo, 10);
  EXPECT_EQ(cam, 10);
  EXPECT_EQ(thermal, 10);
  EXPECT_EQ(co2, 4);
  EXPECT_NEAR(sim.time(), 2.0, 1e-12);
}

TEST(Simulator, OdometryStartsAtTheStartPoseWhateverItsHeading) {
  // Put down facing west, the robot's odometry starts at yaw 0 (the Cube integrates its gyro
  // from power-on); the first physics step comes before the first gyro reading.
  const Eigen::Isometry3d west = Eigen::Translation3d(0.0, 0.0, 0.0) * Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitZ());
  Simulator sim(arena("yellow_arena.world"), testing::quietParams(true), {Eigen::Translation3d(-3.3, -2.3, 0.0) * west});
  for (int i = 0; i < 100; ++i) sim.step();
  EXPECT_NEAR(sim.output(0).odometry.yaw, 0.0, 0.02);
  EXPECT_NEAR(sim.output(0).odometry.x, 0.0, 0.01);
}

TEST(Simulator, StandingStillTheOdometryHoldsItsHeadingWhileTheGyroDrifts) {
  // A gyro whose bias walks 5 times as fast as the default: 0.2-0.6 deg/s within half a minute.
  SimulatorParams p = testing::quietParams();
  p.imu.gyro_bias_walk = 1e-3;
  Simulator sim(arena("yellow_arena.world"), p);
  auto trueYaw = [&] {
    const Eigen::Matrix3d r = sim.output(0).robot.pose.rotation();
    return std::atan2(r(1, 0), r(0, 0));
  };
  auto gyroYaw = [&] {
    const Eigen::Matrix3d r = sim.output(0).imu_sample.orientation.toRotationMatrix();
    return std::atan2(r(1, 0), r(0, 0));
  };
  for (int i = 0; i < 200; ++i) sim.step();  // settle on the floor
  const double yaw0 = trueYaw(), gyro0 = gyroYaw(), odom0 = sim.output(0).odometry.yaw;
  for (int i = 0; i < 200 * 30; ++i) sim.step();
  const double gyro_drift = std::remainder(gyroYaw() - gyro0 - (trueYaw() - yaw0), 2 * M_PI);
  EXPECT_GT(std::abs(gyro_drift), 0.03) << "the gyro drifted this much in 30 s";
  EXPECT_NEAR(sim.output(0).odometry.yaw, odom0, 1e-6) << "standing, odometry held its heading";

  // Driving straight on for 5 s, odometry takes off the bias it measured standing.
  const double odom_before = sim.output(0).odometry.yaw, yaw_before = trueYaw(), gyro_before = gyroYaw();
  sim.command(TrackSpeeds{0.2, 0.2, 0.0});
  for (int i = 0; i < 200 * 5; ++i) sim.step();
  const double turned = std::remainder(trueYaw() - yaw_before, 2 * M_PI);
  const double gyro_error = std::remainder(gyroYaw() - gyro_before - turned, 2 * M_PI);
  const double odom_error = std::remainder(sim.output(0).odometry.yaw - odom_before - turned, 2 * M_PI);
  EXPECT_LT(std::abs(odom_error), 0.25 * std::abs(gyro_error)) << "gyro " << gyro_error << " odom " << odom_error;
}

TEST(Simulator, RefusesBadParameters) {
  SimulatorParams p = testing::quietParams();
  p.front_laser.beams = 0;
  EXPECT_THROW(Simulator(testing::flatWorld(), p), std::invalid_argument);
  p = testing::quietParams();
  p.physics_rate = -1;
  EXPECT_THROW(Simulator(testing::flatWorld(), p), std::invalid_argument);
  p = testing::quietParams();
  p.robot.mass = std::nan("");
  EXPECT_THROW(Simulator(testing::flatWorld(), p), std::invalid_argument);
}

}  // namespace
}  // namespace sim
}  // namespace rugbot_driver

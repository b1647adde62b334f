// SPDX-License-Identifier: BSD-3-Clause
// Two Rugbots in one world: they see each other, not themselves, and collide; robot 0 of a
// two-robot simulator is the one-robot simulator's robot (to rounding) while the other is out of
// its sight.
#include <gtest/gtest.h>

#include <cmath>
#include <algorithm>

#include "sim_test_worlds.h"

namespace rugbot_driver {
namespace sim {
namespace {

using testing::quietParams;

Eigen::Isometry3d at(double x, double y, double yaw) {
  return Eigen::Translation3d(x, y, 0.0) * Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ());
}

/** A flat floor with a wall ahead, so the front laser has something to see besides robots. */
World walledWorld() {
  World w = testing::flatWorld();
  w.bodies.push_back(testing::box("wall", Eigen::Vector3d(4.0, 0, 0.5), Eigen::Vector3d(0.2, 6.0, 1.0)));
  return w;
}

/** The range of the front laser's beam nearest straight ahead. */
float aheadRange(const Simulator& sim, size_t robot) {
  const LaserParams& lp = sim.params().front_laser;
  const int i = static_cast<int>(std::lround(-lp.angle_min / lp.increment()));
  return sim.output(robot).front_ranges.at(i);
}

void stepUntilScan(Simulator* sim) {
  for (int i = 0; i < 100; ++i)
    if (sim->step(), sim->output(0).front_scan) return;
}

TEST(MultiRobot, EachSeesTheOtherAndNotItself) {
  SimulatorParams p = quietParams(true);
  p.front_laser.noise_floor = p.front_laser.noise_fraction = 0.0;
  // Robot 0 at the origin facing +x; robot 1 2 m ahead of it, facing it.
  Simulator sim(walledWorld(), p, {at(0, 0, 0), at(2.0, 0, M_PI)});
  ASSERT_EQ(sim.robots(), 2u);
  stepUntilScan(&sim);
  const double laser_x = p.mounts.laser_front.translation().x();
  const double half = 0.5 * p.robot.track_length;
  // Each one's laser meets the other's box (its near face 2 m - half a length away), not the wall.
  EXPECT_NEAR(aheadRange(sim, 0), 2.0 - half - laser_x, 0.02);
  EXPECT_NEAR(aheadRange(sim, 1), 2.0 - half - laser_x, 0.02);

  // Alone, robot 0 sees the wall 4 m ahead (less its half thickness).
  Simulator alone(walledWorld(), p, {at(0, 0, 0)});
  stepUntilScan(&alone);
  EXPECT_NEAR(aheadRange(alone, 0), 3.9 - laser_x, 0.02);

  // The thermal camera sees the other robot at ambient, not as a victim.
  for (int i = 0; i < 200 && !sim.output(0).thermal; ++i) sim.step();
  ASSERT_TRUE(sim.output(0).thermal);
  const auto& c = sim.output(0).thermal_frame.celsius;
  EXPECT_NEAR(c[c.size() / 2 + sim.output(0).thermal_frame.width / 2], 20.0, 0.5);
}

TEST(MultiRobot, RobotZeroIsTheOneRobotSimulatorsWhileTheOtherIsOutOfSight) {
  // Robot 1 stands 1.5 m behind robot 0, in the 120 deg its lasers and cameras do not cover.
  auto run = [](bool two) {
    SimulatorParams p = quietParams(true);
    p.seed = 7;
    std::vector<Eigen::Isometry3d> starts{at(0, 0, 0)};
    if (two) starts.push_back(at(-1.5, 0, 0));
    Simulator sim(walledWorld(), p, starts);
    std::vector<float> digest;
    for (int i = 0; i < 300; ++i) {
      if (i % 20 == 0) sim.command(0, TrackSpeeds{0.3, 0.3, 0.0});
      const SimOutput& o = sim.step();
      if (o.front_scan) digest.insert(digest.end(), o.front_ranges.begin(), o.front_ranges.end());
      if (o.imu) digest.push_back(static_cast<float>(o.imu_sample.angular_velocity.z()));
      if (o.thermal) digest.push_back(o.thermal_frame.celsius[160 * 60 + 80]);
      digest.push_back(static_cast<float>(o.robot.pose.translation().x()));
      digest.push_back(static_cast<float>(o.odometry.x));
    }
    return digest;
  };
  const std::vector<float> alone = run(false), with_other = run(true);
  ASSERT_EQ(alone.size(), with_other.size());
  // Not bit for bit: the other robot's contacts change the order of Bullet's (seeded, randomised)
  // constraint solver, which moves robot 0 by rounding errors. Its noise streams are the same
  // (a different stream would differ by centimetres).
  float worst = 0.0f;
  for (size_t i = 0; i < alone.size(); ++i) {
    ASSERT_EQ(std::isfinite(alone[i]), std::isfinite(with_other[i])) << i;
    if (std::isfinite(alone[i])) worst = std::max(worst, std::abs(alone[i] - with_other[i]));
  }
  EXPECT_LT(worst, 1e-5f);
}

TEST(MultiRobot, DrivingIntoTheOtherIsACollisionForBoth) {
  Simulator sim(testing::flatWorld(), quietParams(), {at(0, 0, 0), at(1.2, 0, 0)});
  bool seen[2] = {false, false};
  for (int i = 0; i < 800; ++i) {  // 4 s at 0.5 m/s: robot 0 reaches robot 1 after about 1.4 s
    if (i % 10 == 0) sim.command(0, TrackSpeeds{0.5, 0.5, 0.0});
    sim.step();
    for (size_t r = 0; r < 2; ++r)
      for (const auto& e : sim.output(r).events)
        if (e.type == SimEvent::Type::Collision) {
          seen[r] = true;
          EXPECT_EQ(e.what, r == 0 ? "robot 2" : "robot 1");
        }
  }
  EXPECT_TRUE(seen[0]) << "robot 0 never reported hitting robot 1";
  EXPECT_TRUE(seen[1]) << "robot 1 never reported being hit";
  // Robot 1 was pushed, and nothing passed through anything.
  const double gap = sim.output(1).robot.pose.translation().x() - sim.output(0).robot.pose.translation().x();
  EXPECT_GT(gap, quietParams().robot.track_length - 0.02);
  EXPECT_GT(sim.output(1).robot.pose.translation().x(), 1.25);
}

TEST(MultiRobot, RefusesNoRobots) {
  EXPECT_THROW(Simulator(testing::flatWorld(), quietParams(), std::vector<Eigen::Isometry3d>{}), std::invalid_argument);
}

}  // namespace
}  // namespace sim
}  // namespace rugbot_driver

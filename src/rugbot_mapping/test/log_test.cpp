// SPDX-License-Identifier: BSD-3-Clause
// The SLAM's failure modes found on real logs, each on a recorded piece of the log where it
// happened (test/data/, cut from the Freiburg benchmark's bags with their relations), and the one
// parameter set that every tool reads.
#include <cmath>
#include <cstdio>
#include <fstream>
#include <stdexcept>
#include <string>

#include <map>

#include <gtest/gtest.h>
#include <nav_msgs/Odometry.h>
#include <rosbag/bag.h>
#include <rosbag/view.h>

#include "rugbot_mapping/graph_slam.h"
#include "rugbot_mapping/laser_log.h"
#include "rugbot_mapping/odometry_buffer.h"
#include "rugbot_mapping/relation_metric.h"
#include "rugbot_mapping/ros_conversions.h"
#include "rugbot_mapping/slam_config.h"
#include "rugbot_mapping/slam_params.h"

using namespace rugbot_mapping;

namespace {

const std::string kData = RUGBOT_MAPPING_TEST_DATA;

std::string writeTemp(const std::string& name, const std::string& text) {
  const std::string path = ::testing::TempDir() + name;
  std::ofstream(path) << text;
  return path;
}

}  // namespace

// config/rugbot.yaml's slam: section names every parameter, at the compiled default: the live
// nodelet (which may run without the file, in a test) and the offline tools map with one set.
TEST(SlamConfig, TheProjectsFileIsTheDefaults) {
  GraphSlamParams from_file = loadSlamConfig(RUGBOT_CONFIG);
  GraphSlamParams defaults;
  std::ifstream in(RUGBOT_CONFIG);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  for (const SlamParam& p : slamParams(defaults)) {
    EXPECT_NE(text.find("\n  " + p.name + ":"), std::string::npos) << p.name << " is not in config/rugbot.yaml";
    EXPECT_DOUBLE_EQ(slamParam(from_file, p.name), slamParam(defaults, p.name)) << p.name;
  }
}

TEST(SlamConfig, BadFilesAreRefusedByName) {
  const auto refusal = [](const std::string& yaml) -> std::string {
    try {
      loadSlamConfig(writeTemp("slam_config.yaml", yaml));
    } catch (const std::runtime_error& e) {
      return e.what();
    }
    return "";
  };
  EXPECT_NE(refusal("slam:\n  loop_radios: 3.0\n").find("loop_radios"), std::string::npos);
  EXPECT_NE(refusal("slam:\n  loop_candidates: 2.5\n").find("whole number"), std::string::npos);
  EXPECT_NE(refusal("slam:\n  matching: maybe\n").find("matching"), std::string::npos);
  EXPECT_NE(refusal("slam:\n  loop_sigma: -1\n").find("loop_sigma"), std::string::npos);
  EXPECT_NE(refusal("other:\n  a: 1\n").find("no 'slam:' section"), std::string::npos);
  EXPECT_EQ(refusal("slam:\n  map_rate: 2.0\n  loop_candidates: 2\n  matching: false\n"), "");
  EXPECT_THROW(loadSlamConfig("/nonexistent/rugbot.yaml"), std::runtime_error);
}

// The odometry at a scan's stamp lies between two samples: the motion between them, evenly.
TEST(OdometryBuffer, InterpolatesAlongTheMotion) {
  OdometryBuffer b;
  Pose2D p;
  EXPECT_FALSE(b.at(0.5, &p));
  b.add(0.0, Pose2D{0.0, 0.0, 0.0});
  EXPECT_FALSE(b.covers(0.5));
  EXPECT_FALSE(b.at(0.5, &p));
  EXPECT_TRUE(b.at(0.5, &p, 1.0));  // the last sample, within the tolerance
  b.add(1.0, Pose2D{1.0, 0.0, 0.4});
  EXPECT_TRUE(b.covers(0.5));
  ASSERT_TRUE(b.at(0.5, &p));
  EXPECT_NEAR(p.x, 0.5, 1e-12);  // half the motion, in the first sample's frame
  EXPECT_NEAR(p.theta, 0.2, 1e-12);
  ASSERT_TRUE(b.at(1.0, &p));
  EXPECT_NEAR(p.x, 1.0, 1e-12);
  b.add(0.5, Pose2D{9.0, 9.0, 0.0});  // out of order: ignored
  ASSERT_TRUE(b.at(1.0, &p));
  EXPECT_NEAR(p.y, 0.0, 1e-12);
}

namespace {

/** The SLAM with the project's parameter set (or `params`) over a piece of a log, scored. */
RelationErrors runPiece(const std::string& piece, const GraphSlamParams& params, LaserLog* log_out = nullptr,
                        std::size_t* doubtful = nullptr) {
  const LaserLog log = readLaserLog(kData + "/" + piece + ".bag");
  GraphSlam slam{params};
  for (const LogScan& s : log.scans) slam.add(s.scan, s.odometry, s.time, s.tilt);
  if (doubtful) *doubtful = slam.doubtful();
  const RelationErrors e = relationErrors(inFrame(slam.trajectory(), log.mount, RelationFrame::Base), readRelations(kData + "/" + piece + ".relations"));
  if (log_out) *log_out = log;
  return e;
}

}  // namespace

// Freiburg 079, 290-320 s: the robot reverses out of a doorway and the log's odometry reports it
// driving forward at 0.4 m/s. The scans were right and every match jumped 0.2 m from its prior;
// the doubtful scans' priors then drifted off with the odometry until no match fitted, and the
// run was accepted 1.4 m off: the building's two wings joined 40 deg apart (2.47 m on the log).
// A doubtful run now follows its own track, and the piece keeps its shape.
TEST(LogPiece, Fr079ReversingWhileOdometrySaysForward) {
  LaserLog log;
  const RelationErrors e = runPiece("fr079_reversing", loadSlamConfig(RUGBOT_CONFIG), &log);
  EXPECT_NEAR(log.mount.x, 0.04, 1e-6);  // from /tf_static
  EXPECT_EQ(log.base_frame, "base_link");
  ASSERT_GE(e.scored, 20u);
  EXPECT_LT(e.translation_mean, 0.05);
  EXPECT_LT(e.rotation_mean, 1.0);  // [deg]
}

// Freiburg hospital, 500-600 s: a hall whose walls are 10-50 m off, their points 0.3-1 m apart.
// ICP paired a hit only with a reference point within 8 cm, so far walls neither held the match
// nor counted as inliers, and a third of the scans stayed out of the map as "fitting nothing".
// (Odometry's pull on the match, added since, holds the piece as well: within 0.1 m.)
TEST(LogPiece, FrClinicFarWallsHoldTheMatch) {
  GraphSlamParams params = loadSlamConfig(RUGBOT_CONFIG);
  const double with_prior = runPiece("fr-clinic_far_walls", params).translation_mean;
  EXPECT_LT(with_prior, 0.1);
  // The match alone, without odometry's pull (which since holds a poorly pinned match too).
  params.icp.prior_weight = 0.0;
  std::size_t doubtful = 0, doubtful_fixed_gate = 0;
  const RelationErrors e = runPiece("fr-clinic_far_walls", params, nullptr, &doubtful);
  params.icp.gate_per_metre = 0.0;  // the gate that did not grow with range
  const RelationErrors fixed_gate = runPiece("fr-clinic_far_walls", params, nullptr, &doubtful_fixed_gate);
  ASSERT_GE(e.scored, 50u);
  EXPECT_LT(e.translation_mean, 0.105);
  EXPECT_LT(e.translation_mean, 0.85 * fixed_gate.translation_mean);
  EXPECT_LE(doubtful, doubtful_fixed_gate);
}

// Freiburg hospital: each step's odometry is written after its scan, with the scan's stamp, and
// the laser sits 0.22 m ahead of base_link. The old runner gave each scan the latest odometry
// read before it (a step old: 0.2 m and 0.26 rad in a turn) and the robot's pose for the laser's.
TEST(LogPiece, FrClinicOdometryAtTheScansStampAndTheMount) {
  const LaserLog log = readLaserLog(kData + "/fr-clinic_far_walls.bag");
  EXPECT_NEAR(log.mount.x, 0.22, 1e-6);
  EXPECT_NEAR(log.mount.y, 0.0, 1e-6);
  ASSERT_GE(log.scans.size(), 100u);
  EXPECT_EQ(log.without_odometry, 0u);
  // Each scan's odometry is the sample stamped with it (this log has one per scan), times the
  // mount, although the sample comes after the scan in the bag.
  rosbag::Bag bag(kData + "/fr-clinic_far_walls.bag");
  std::map<double, Pose2D> by_stamp;
  for (const rosbag::MessageInstance& m : rosbag::View(bag, rosbag::TopicQuery(std::string("/odom"))))
    if (auto o = m.instantiate<nav_msgs::Odometry>()) by_stamp[o->header.stamp.toSec()] = planar(*o);
  std::size_t same_stamp = 0;
  for (const LogScan& s : log.scans) {
    const auto o = by_stamp.find(s.time);
    if (o == by_stamp.end()) continue;
    ++same_stamp;
    const Pose2D expected = o->second * log.mount;
    EXPECT_NEAR(s.odometry.x, expected.x, 1e-6);
    EXPECT_NEAR(s.odometry.y, expected.y, 1e-6);
    EXPECT_NEAR(s.odometry.theta, expected.theta, 1e-6);
  }
  EXPECT_GE(same_stamp, log.scans.size() * 9 / 10);
  EXPECT_THROW(readLaserLog(kData + "/fr-clinic_far_walls.bag", LogTopics{"/no_scan", "/odom"}), std::runtime_error);
  EXPECT_THROW(readLaserLog(kData + "/fr-clinic_far_walls.bag", LogTopics{"/scan", "/no_odom"}), std::runtime_error);
}

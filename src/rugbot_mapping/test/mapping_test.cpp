// SPDX-License-Identifier: BSD-3-Clause
// The grid marks free and occupied cells; maps survive a save; the grid matcher and ICP recover
// known offsets on synthetic scans of a room; bad scans are skipped with a count; the relation metric
// on hand-made trajectories.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <string>
#include <random>

#include "rugbot_mapping/correlative_search.h"
#include "rugbot_mapping/icp_matcher.h"
#include "rugbot_mapping/occupancy_grid.h"
#include "rugbot_mapping/relation_metric.h"
#include "rugbot_mapping/scan_matcher.h"
#include "rugbot_mapping/scan_slam.h"

namespace rugbot_mapping {
namespace {

/** A scan of 360 beams over 360 deg (or `beams` over `fov`) from `pose` in a 6 x 4 m room with a pillar. */
PlanarScan roomScan(const Pose2D& pose, int beams = 360, double fov = 2 * M_PI, std::mt19937* rng = nullptr) {
  PlanarScan s;
  s.angle_min = -fov / 2;
  s.angle_increment = fov / beams;
  s.range_min = 0.05;
  s.range_max = 20.0;
  std::normal_distribution<double> noise(0.0, 0.01);
  for (int i = 0; i < beams; ++i) {
    const double a = pose.theta + s.angle_min + i * s.angle_increment, dx = std::cos(a), dy = std::sin(a);
    double t = 1e9;
    if (dx > 0) t = std::min(t, (3.0 - pose.x) / dx);
    if (dx < 0) t = std::min(t, (-3.0 - pose.x) / dx);
    if (dy > 0) t = std::min(t, (2.0 - pose.y) / dy);
    if (dy < 0) t = std::min(t, (-2.0 - pose.y) / dy);
    // A 0.4 m square pillar at (1, 0.8).
    double t0 = 0, t1 = 1e9;
    const double lo[2] = {0.8, 0.6}, hi[2] = {1.2, 1.0}, o[2] = {pose.x, pose.y}, d[2] = {dx, dy};
    for (int k = 0; k < 2; ++k) {
      if (std::abs(d[k]) < 1e-12) {
        if (o[k] < lo[k] || o[k] > hi[k]) t0 = 1e9;
        continue;
      }
      double u = (lo[k] - o[k]) / d[k], v = (hi[k] - o[k]) / d[k];
      if (u > v) std::swap(u, v);
      t0 = std::max(t0, u), t1 = std::min(t1, v);
    }
    if (t0 <= t1 && t0 > 0) t = std::min(t, t0);
    s.ranges.push_back(static_cast<float>(t + (rng ? noise(*rng) : 0.0)));
  }
  return s;
}

TEST(OccupancyGrid, MarksFreeAlongTheBeamAndOccupiedAtItsEnd) {
  OccupancyGrid g{GridParams()};
  ScanPoints p;
  p.x = {2.0, 5.0};
  p.y = {0.0, 0.0};
  p.hit = {true, false};  // the second beam had no return: free only
  g.insert(p, Pose2D{0.0, 1.0, 0.0});
  EXPECT_GT(g.probability(2.02, 1.02), 0.7);
  EXPECT_LT(g.probability(1.0, 1.02), 0.45);
  EXPECT_LT(g.probability(4.5, 1.02), 0.5);  // the clipped beam
  EXPECT_DOUBLE_EQ(g.probability(1.0, 3.0), 0.5) << "never seen";
  // Growing keeps what was there.
  p.x = {-30.0};
  p.y = {0.0};
  p.hit = {true};
  g.insert(p, Pose2D{0.0, 1.0, 0.0});
  EXPECT_GT(g.probability(2.02, 1.02), 0.7);
  EXPECT_GT(g.probability(-29.98, 1.02), 0.7);
}

TEST(OccupancyGrid, SavedMapsLoadBack) {
  OccupancyGrid g{GridParams()};
  g.insert(ScanSlam::points(roomScan(Pose2D{}), 20.0, 20.0), Pose2D{});
  const std::string base = ::testing::TempDir() + "rugbot_grid_test";
  g.save(base);
  const OccupancyGrid l = OccupancyGrid::load(base + ".yaml");
  EXPECT_EQ(l.width(), g.width());
  EXPECT_EQ(l.height(), g.height());
  EXPECT_NEAR(l.originX(), g.originX(), 1e-6);
  EXPECT_GT(std::max(l.probability(2.99, 0.52), l.probability(3.01, 0.52)), 0.6);  // the wall at x = 3
  EXPECT_LT(l.probability(0.5, -0.5), 0.4);   // free inside
  EXPECT_DOUBLE_EQ(l.probability(5.0, 5.0), 0.5);
  EXPECT_THROW(OccupancyGrid::load(base + ".missing.yaml"), std::runtime_error);
  // map_server's reading of the pixels by the YAML's thresholds: occupied 0, free 254, unknown 205.
  std::ifstream yaml(base + ".yaml");
  double occupied = -1.0, free = -1.0;
  for (std::string line; std::getline(yaml, line);) {
    if (line.rfind("occupied_thresh:", 0) == 0) occupied = std::stod(line.substr(16));
    if (line.rfind("free_thresh:", 0) == 0) free = std::stod(line.substr(12));
  }
  auto read = [&](int pixel) {
    const double p = (255.0 - pixel) / 255.0;
    return p > occupied ? 100 : (p < free ? 0 : -1);
  };
  EXPECT_EQ(read(0), 100);
  EXPECT_EQ(read(254), 0);
  EXPECT_EQ(read(205), -1) << "unknown stays unknown, free_thresh " << free;
}

TEST(ScanMatcher, RecoversKnownOffsetsInARoom) {
  std::mt19937 rng(3);
  OccupancyGrid map{GridParams()};
  for (int i = 0; i < 5; ++i) map.insert(ScanSlam::points(roomScan(Pose2D{}, 360, 2 * M_PI, &rng), 20.0, 20.0), Pose2D{});
  const ScanMatcher m{MatcherParams()};
  // The robot really is at `truth`; odometry says `prior`.
  const Pose2D truth{0.3, -0.2, 0.15};
  for (const Pose2D& error : {Pose2D{0.10, 0.0, 0.0}, Pose2D{-0.08, 0.12, 0.0}, Pose2D{0.0, 0.0, 0.08}, Pose2D{0.15, -0.1, -0.06}}) {
    const Pose2D prior{truth.x + error.x, truth.y + error.y, truth.theta + error.theta};
    const ScanPoints scan = ScanSlam::points(roomScan(truth, 360, 2 * M_PI, &rng), 20.0, 20.0);
    double score = 0.0;
    const Pose2D got = m.match(map, scan, prior, &score);
    EXPECT_NEAR(got.x, truth.x, 0.02) << "offset " << error.x << ", " << error.y << ", " << error.theta;
    EXPECT_NEAR(got.y, truth.y, 0.02);
    EXPECT_NEAR(got.theta, truth.theta, 0.01);
    EXPECT_GT(score, 0.6);
  }
}

// The loop closer's search: branch and bound must give exactly the exhaustive search's answer,
// ties included (a wall alone scores the same all along it), at the loop's coarse 0.1 m cells.
TEST(CorrelativeSearch, BranchAndBoundGivesExactlyTheExhaustiveAnswer) {
  std::mt19937 rng(7);
  GridParams coarse;
  coarse.resolution = 0.1;
  OccupancyGrid room(coarse);
  room.insertHits(ScanSlam::points(roomScan(Pose2D{}, 360, 2 * M_PI, &rng), 20.0, 20.0), Pose2D{}, 0.3);
  std::uniform_real_distribution<double> off(-0.8, 0.8), turn(-0.3, 0.3);
  for (int k = 0; k < 12; ++k) {
    const Pose2D truth{0.5 * off(rng), 0.5 * off(rng), turn(rng)};
    const Pose2D guess{truth.x + off(rng), truth.y + off(rng), truth.theta + 0.5 * turn(rng)};
    const ScanPoints scan = ScanSlam::points(roomScan(truth, 180, 2 * M_PI, &rng), 20.0, 20.0);
    for (double window : {0.0, 0.3, 1.0}) {
      const CorrelativeSearch search(room, window);
      const CorrelativeMatch fast = search.branchAndBound(scan, guess, 0.4), all = search.exhaustive(scan, guess, 0.4);
      const CorrelativeMatch picked = search.search(scan, guess, 0.4);
      EXPECT_EQ(picked.score, all.score);
      EXPECT_EQ(picked.pose.x, all.pose.x);
      EXPECT_EQ(picked.pose.theta, all.pose.theta);
      EXPECT_EQ(fast.score, all.score) << "case " << k << ", window " << window;
      EXPECT_EQ(fast.pose.x, all.pose.x);
      EXPECT_EQ(fast.pose.y, all.pose.y);
      EXPECT_EQ(fast.pose.theta, all.pose.theta);
      EXPECT_DOUBLE_EQ(fast.share, all.share);
      if (window == 1.0) {
        EXPECT_TRUE(fast.found());
        EXPECT_NEAR(fast.pose.x, truth.x, 0.15) << "case " << k;
        EXPECT_NEAR(fast.pose.y, truth.y, 0.15);
      }
    }
  }
  // A 2 m piece of a 8 m wall: every offset along it scores the same, and the one nearest the guess wins.
  auto wallOf = [](double half_length) {
    ScanPoints w;
    for (double x = -half_length; x <= half_length + 1e-9; x += 0.05) {
      w.x.push_back(x);
      w.y.push_back(1.05);
      w.hit.push_back(true);
    }
    return w;
  };
  const ScanPoints wall = wallOf(1.0);
  OccupancyGrid line(coarse);
  line.insertHits(wallOf(4.0), Pose2D{}, 0.2);
  const CorrelativeSearch search(line, 1.5);
  const Pose2D guess{0.33, -0.12, 0.0};
  const CorrelativeMatch fast = search.branchAndBound(wall, guess, 0.1), all = search.exhaustive(wall, guess, 0.1);
  EXPECT_EQ(fast.score, all.score);
  EXPECT_EQ(fast.pose.x, all.pose.x);
  EXPECT_EQ(fast.pose.y, all.pose.y);
  EXPECT_EQ(fast.pose.theta, all.pose.theta);
  EXPECT_NEAR(fast.pose.x, guess.x, 1e-9) << "along the wall the guess stays";
  EXPECT_NEAR(fast.pose.y, 0.0, 0.1 + 1e-9) << "across it the wall is found, to a cell";
  // Nothing occupied: nothing found, by either.
  OccupancyGrid empty(coarse);
  empty.insert(ScanPoints{{1.0}, {0.0}, {false}}, Pose2D{});
  EXPECT_FALSE(CorrelativeSearch(empty, 1.5).branchAndBound(wall, guess, 0.1).found());
  EXPECT_FALSE(CorrelativeSearch(empty, 0.5).search(wall, guess, 0.1).found());
  EXPECT_FALSE(CorrelativeSearch(empty, 0.5).exhaustive(wall, guess, 0.1).found());
}

TEST(IcpMatcher, RecoversKnownOffsetsInARoomToAMillimetre) {
  std::mt19937 rng(5);
  LineCloud reference;
  reference.add(ScanSlam::points(roomScan(Pose2D{}, 360, 2 * M_PI, &rng), 20.0, 20.0), Pose2D{});
  reference.index();
  ASSERT_GT(reference.size(), 300u) << "walls are lines";
  const IcpMatcher icp{IcpParams()};
  const Pose2D truth{0.3, -0.2, 0.15};
  for (const Pose2D& error : {Pose2D{0.10, 0.0, 0.0}, Pose2D{-0.08, 0.12, 0.0}, Pose2D{0.0, 0.0, 0.08}, Pose2D{0.12, -0.1, -0.06}}) {
    const Pose2D start{truth.x + error.x, truth.y + error.y, truth.theta + error.theta};
    IcpResult r;
    const Pose2D got = icp.match(reference, ScanSlam::points(roomScan(truth, 360, 2 * M_PI, &rng), 20.0, 20.0), start, &r);
    EXPECT_TRUE(r.converged);
    EXPECT_NEAR(got.x, truth.x, 0.003) << "offset " << error.x << ", " << error.y << ", " << error.theta;
    EXPECT_NEAR(got.y, truth.y, 0.003);
    EXPECT_NEAR(got.theta, truth.theta, 0.002);
    EXPECT_GT(r.inliers, 0.9);
    EXPECT_GT(r.conditioning(), 0.2) << "a room pins both directions";
  }
}

TEST(LineCloud, NearestIsTheBruteForceNearestWithinARadiusUpToABlock) {
  std::mt19937 rng(11);
  LineCloud cloud;
  cloud.add(ScanSlam::points(roomScan(Pose2D{0.2, -0.3, 0.4}, 360, 2 * M_PI, &rng), 20.0, 20.0), Pose2D{0.5, 0.1, 0.2});
  cloud.index();
  ASSERT_GT(cloud.size(), 200u);
  std::uniform_real_distribution<double> at(-4.5, 4.5), radius(0.01, 0.3);  // the 0.1 m buckets to a block
  int found = 0;
  for (int n = 0; n < 2000; ++n) {
    const double x = at(rng), y = at(rng), r = radius(rng);
    int best = -1;
    double best_d2 = r * r;
    for (int k = 0; k < static_cast<int>(cloud.size()); ++k) {
      const double d2 = (cloud.x(k) - x) * (cloud.x(k) - x) + (cloud.y(k) - y) * (cloud.y(k) - y);
      if (d2 < best_d2) best_d2 = d2, best = k;
    }
    const int got = cloud.nearest(x, y, r);
    ASSERT_EQ(got < 0, best < 0) << "at (" << x << ", " << y << ") within " << r;
    if (best < 0) continue;
    ++found;
    EXPECT_DOUBLE_EQ(std::hypot(cloud.x(got) - x, cloud.y(got) - y), std::sqrt(best_d2));
  }
  EXPECT_GT(found, 100) << "the test asks near the walls often enough";
}

TEST(IcpMatcher, ACorridorPinsTheMatchAcrossButNotAlong) {
  // Two parallel walls 2 m apart along x, 40 m long: nothing says where along them the scan is.
  ScanPoints wall;
  for (int k = -100; k <= 100; ++k)
    for (double y : {-1.0, 1.0}) {
      wall.x.push_back(0.05 * k);
      wall.y.push_back(y);
      wall.hit.push_back(true);
    }
  LineCloud reference;
  reference.add(wall, Pose2D{});
  reference.index();
  IcpResult r;
  const Pose2D got = IcpMatcher{IcpParams()}.match(reference, wall, Pose2D{0.03, 0.05, 0.02}, &r);
  EXPECT_NEAR(got.y, 0.0, 0.002);
  EXPECT_NEAR(got.theta, 0.0, 0.002);
  EXPECT_LT(r.conditioning(), 0.01);
  EXPECT_GT(r.hessian(1, 1), 100 * r.hessian(0, 0)) << "across the corridor, not along it";
}

TEST(ScanSlam, AnyBeamCountAndBadScansAreSkippedWithACount) {
  SlamParams p;
  ScanSlam slam(p);
  // The Rugbot's 682 beams over 240 deg, then a 180-beam scan over 180 deg (the Intel log's).
  EXPECT_TRUE(slam.add(roomScan(Pose2D{}, 682, 240 * M_PI / 180), Pose2D{}, 0.0));
  EXPECT_TRUE(slam.add(roomScan(Pose2D{0.1, 0, 0}, 180, M_PI), Pose2D{0.1, 0, 0}, 0.1));
  PlanarScan bad = roomScan(Pose2D{}, 180, M_PI);
  for (float& r : bad.ranges) r = NAN;
  EXPECT_FALSE(slam.add(bad, Pose2D{0.1, 0, 0}, 0.2)) << "no usable beam";
  EXPECT_FALSE(slam.add(roomScan(Pose2D{}, 180, M_PI), Pose2D{0.1, 0, 0}, 0.3, 0.3)) << "tilted on a ramp";
  EXPECT_EQ(slam.skipped(), 2u);
  EXPECT_EQ(slam.trajectory().size(), 2u);
  EXPECT_NEAR(slam.trajectory().back().pose.x, 0.1, 0.02);
}

TEST(RelationMetric, ErrorsOfHandMadeTrajectories) {
  std::vector<StampedPose> t = {{1.0, {0, 0, 0}}, {2.0, {1.0, 0, 0}}, {3.0, {1.0, 1.0, M_PI / 2}}};
  std::vector<Relation> r = {{1.0, 2.0, {1.0, 0, 0}}, {2.0, 3.0, {0.0, 0.9, M_PI / 2 - 0.1}}, {1.0, 9.0, {}}};
  const RelationErrors e = relationErrors(t, r);
  EXPECT_EQ(e.scored, 2u);
  EXPECT_EQ(e.missing, 1u);
  // Relation 2: the estimate is (0, 1, 90 deg) in the frame of t=2 against (0, 0.9, 90 - 5.7 deg).
  const Pose2D err = Pose2D{0.0, 0.9, M_PI / 2 - 0.1}.between(Pose2D{0.0, 1.0, M_PI / 2});
  EXPECT_NEAR(e.translation_mean, 0.5 * std::hypot(err.x, err.y), 1e-9);
  EXPECT_NEAR(e.rotation_mean, 0.5 * 0.1 * 180 / M_PI, 1e-9);
  const std::string path = ::testing::TempDir() + "rugbot_traj.tum";
  writeTum(t, path);
  const auto back = readTum(path);
  ASSERT_EQ(back.size(), 3u);
  EXPECT_NEAR(back[2].pose.theta, M_PI / 2, 1e-6);
  EXPECT_NEAR(back[1].time, 2.0, 1e-6);
}

TEST(RelationMetric, PicksTheNearestPoseInABurstOfScans) {
  // Scans 0.5 ms apart, each 5 cm on (as in the Intel log): the one at the relation's time
  // counts, not the first within the 1 ms tolerance.
  std::vector<StampedPose> t;
  for (int k = 0; k < 6; ++k) t.push_back({10.0 + 0.0005 * k, {0.05 * k, 0, 0}});
  const RelationErrors e = relationErrors(t, {{10.0, 10.0015, {0.15, 0, 0}}, {10.0005, 10.0025, {0.2, 0, 0}}});
  EXPECT_EQ(e.scored, 2u);
  EXPECT_NEAR(e.translation_mean, 0.0, 1e-9);
}

}  // namespace
}  // namespace rugbot_mapping

#include "rugbot_mapping/graph_slam.h"
#include "rugbot_mapping/pose_graph.h"

namespace rugbot_mapping {
namespace {

TEST(PoseGraph, ALoopClosureRemovesTheDriftOfASquareAndOutvotesAFalseOne) {
  // A 4 x 4 m square in 16 steps of 1 m; odometry turns 1 deg too little at each corner.
  PoseGraph g;
  Pose2D odo;
  g.addNode(odo);
  // The information GraphSlam gives its edges: matches 2 cm / 0.01 rad, closures 5 cm / 0.02 rad.
  const Eigen::Matrix3d info = Eigen::Vector3d(2500, 2500, 10000).asDiagonal();
  const Eigen::Matrix3d loop = Eigen::Vector3d(400, 400, 2500).asDiagonal();
  for (int k = 1; k <= 16; ++k) {
    const bool corner = k % 4 == 0;
    const Pose2D step{1.0, 0.0, corner ? M_PI / 2 - 1.0 * M_PI / 180 : 0.0};
    odo = odo * step;
    g.addNode(odo);
    g.addEdge({k - 1, k, step, info});
  }
  EXPECT_GT(std::hypot(g.poses()[16].x, g.poses()[16].y), 0.1) << "the drift to be removed";
  PoseEdge closure{0, 16, Pose2D{}, loop};
  closure.robust = true;
  g.addEdge(closure);
  PoseEdge wrong{0, 8, Pose2D{2.0, 3.0, 1.0}, loop};  // a false closure
  wrong.robust = true;
  g.addEdge(wrong);
  g.optimize(30);
  EXPECT_NEAR(g.poses()[16].x, 0.0, 0.05);
  EXPECT_NEAR(g.poses()[16].y, 0.0, 0.05);
  EXPECT_NEAR(g.poses()[8].x, 4.0, 0.3) << "the false closure pulled the far corner";
  EXPECT_NEAR(g.poses()[8].y, 4.0, 0.3);
}

TEST(PoseGraph, RemovesAClosureThatDisagreesWithTheRest) {
  // A straight chain of 10 1-m steps, two closures that agree with it and one that does not.
  PoseGraph g;
  const Eigen::Matrix3d info = Eigen::Vector3d(2500, 2500, 10000).asDiagonal();
  const Eigen::Matrix3d loop = Eigen::Vector3d(400, 400, 2500).asDiagonal();
  g.addNode(Pose2D{});
  for (int k = 1; k <= 10; ++k) {
    g.addNode(Pose2D{1.0 * k, 0, 0});
    g.addEdge({k - 1, k, Pose2D{1.0, 0, 0}, info});
  }
  for (const PoseEdge& e : {PoseEdge{0, 5, Pose2D{5.0, 0, 0}, loop, true}, PoseEdge{2, 9, Pose2D{7.0, 0, 0}, loop, true},
                            PoseEdge{1, 8, Pose2D{5.0, 1.0, 0.3}, loop, true}})
    g.addEdge(e);
  g.optimize(20);
  EXPECT_EQ(g.removeOutliers(25.0), 1);
  EXPECT_EQ(g.edges().size(), 12u);
  EXPECT_EQ(g.edges().back().from, 2) << "the false one went, the others stayed";
  g.optimize(20);
  EXPECT_NEAR(g.poses()[8].x, 8.0, 1e-3);
  EXPECT_NEAR(g.poses()[8].y, 0.0, 1e-3);
}

TEST(GraphSlam, LeavesAStaleScanOutOfTheMap) {
  // The Intel log repeats old scans with fresh odometry: such a scan fits only far from its prior.
  std::mt19937 rng(4);
  GraphSlam slam{GraphSlamParams{}};
  for (int i = 0; i < 10; ++i) {
    const Pose2D truth{0.05 * i, 0.0, 0.0};
    ASSERT_TRUE(slam.add(roomScan(truth, 360, 2 * M_PI, &rng), truth, 0.1 * i));
  }
  const Pose2D now{0.5, 0.0, 0.6};  // a turn of 0.6 rad ...
  ASSERT_TRUE(slam.add(roomScan(Pose2D{0.45, 0.0, 0.0}, 360, 2 * M_PI, &rng), now, 1.0));  // ... with the old scan
  EXPECT_EQ(slam.doubtful(), 1u);
  ASSERT_TRUE(slam.add(roomScan(now, 360, 2 * M_PI, &rng), now, 1.1));
  EXPECT_EQ(slam.doubtful(), 1u);
  const Pose2D got = slam.trajectory().back().pose;
  EXPECT_NEAR(got.x, 0.5, 0.01);
  EXPECT_NEAR(got.theta, 0.6, 0.01) << "the prior bridged the stale scan";
}

TEST(GraphSlam, TheMapFrameStartsAsTheOdometryFrame) {
  // The laser sits 0.2 m ahead of base_link: its first pose is the mount, and the map frame is the
  // robot's start pose (tf world -> robotN/map is the start pose), not the laser's.
  std::mt19937 rng(5);
  GraphSlam slam{GraphSlamParams{}};
  for (int i = 0; i < 10; ++i) {
    const Pose2D laser{0.2 + 0.05 * i, 0.1, 0.0};
    ASSERT_TRUE(slam.add(roomScan(laser, 360, 2 * M_PI, &rng), laser, 0.1 * i));
  }
  const auto trajectory = slam.trajectory();
  EXPECT_NEAR(trajectory.front().pose.x, 0.2, 1e-9);
  EXPECT_NEAR(trajectory.front().pose.y, 0.1, 1e-9);
  EXPECT_NEAR(trajectory.back().pose.x, 0.65, 0.01) << "and the scans match in the odometry's frame";
  EXPECT_NEAR(trajectory.back().pose.y, 0.1, 0.01);
}

TEST(GraphSlam, ClosesALoopInARoomAndKeepsEveryScansPose) {
  // Drive around the room's pillar twice with odometry that drifts in heading; the second lap's
  // scans find the first lap's keyframes.
  std::mt19937 rng(8);
  GraphSlamParams p;
  p.loop_min_separation = 10;
  GraphSlam slam(p);
  Pose2D odo_drift;
  int n = 0;
  for (int lap = 0; lap < 2; ++lap)
    for (int i = 0; i < 60; ++i, ++n) {
      const double a = 2 * M_PI * i / 60.0;
      const Pose2D truth{1.0 + 1.6 * std::cos(a) - 1.6, 0.8 + 1.2 * std::sin(a) - 0.8, a + M_PI / 2};
      const Pose2D odo{truth.x, truth.y, truth.theta + 0.002 * n};  // slowly turning away
      ASSERT_TRUE(slam.add(roomScan(truth, 360, 2 * M_PI, &rng), odo, 0.1 * n));
    }
  EXPECT_EQ(slam.trajectory().size(), 120u);
  EXPECT_GT(slam.loopClosures(), 0u);
  const Pose2D last = slam.trajectory().back().pose;
  const Pose2D first_lap = slam.trajectory()[59].pose;
  EXPECT_NEAR(last.x, first_lap.x, 0.05);
  EXPECT_NEAR(last.y, first_lap.y, 0.05);
  EXPECT_NEAR(std::remainder(last.theta - first_lap.theta, 2 * M_PI), 0.0, 0.03);
}

}  // namespace
}  // namespace rugbot_mapping

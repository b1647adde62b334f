// SPDX-License-Identifier: BSD-3-Clause
// slam_bench BAG RELATIONS [--scans N]
// The SLAM on the Intel Research Lab log against MRPT's ICP-SLAM (CMetricMapBuilderICP, Debian's
// libmrpt-slam-dev) on the same scans and odometry, in the same run: each one's wall-clock as a
// multiple of the log's real time, its relation errors (Kuemmerle et al. 2009), and the speed ratio.
// The bag is read into memory first, so neither is timed reading it.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include <mrpt/maps/CSimplePointsMap.h>
#include <mrpt/obs/CActionCollection.h>
#include <mrpt/obs/CActionRobotMovement2D.h>
#include <mrpt/obs/CObservation2DRangeScan.h>
#include <mrpt/obs/CSensoryFrame.h>
#include <mrpt/poses/CPose2D.h>
#include <mrpt/poses/CPose3D.h>
#include <mrpt/slam/CMetricMapBuilderICP.h>
#include <nav_msgs/Odometry.h>
#include <rosbag/bag.h>
#include <rosbag/view.h>
#include <sensor_msgs/LaserScan.h>

#include "rugbot_mapping/graph_slam.h"
#include "rugbot_mapping/relation_metric.h"
#include "rugbot_mapping/ros_conversions.h"

using namespace rugbot_mapping;

namespace {

struct Input {
  PlanarScan scan;
  Pose2D odometry;
  double time = 0.0;
};

/** Every scan that has odometry before it, with the latest odometry, in the bag's order. */
std::vector<Input> readLog(const std::string& path, std::size_t limit) {
  rosbag::Bag bag(path, rosbag::bagmode::Read);
  rosbag::View view(bag, rosbag::TopicQuery(std::vector<std::string>{"/scan", "/odom"}));
  std::vector<Input> log;
  bool have_odom = false;
  Pose2D odom;
  for (const rosbag::MessageInstance& m : view) {
    if (auto o = m.instantiate<nav_msgs::Odometry>()) {
      odom = planar(*o);
      have_odom = true;
    } else if (auto s = m.instantiate<sensor_msgs::LaserScan>()) {
      if (!have_odom) continue;
      Input in;
      in.scan = planarScan(*s);
      in.odometry = odom;
      in.time = s->header.stamp.toSec();
      log.push_back(std::move(in));
      if (log.size() >= limit) break;
    }
  }
  return log;
}

struct Result {
  double wall = 0.0;  ///< [s]
  std::vector<StampedPose> trajectory;
};

Result runOurs(const std::vector<Input>& log) {
  const auto start = std::chrono::steady_clock::now();
  GraphSlam slam{GraphSlamParams{}};
  for (const Input& in : log) slam.add(in.scan, in.odometry, in.time);
  Result r;
  r.trajectory = slam.trajectory();
  r.wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return r;
}

/** MRPT's icp-slam application as a library: a point map, classic ICP, its default thresholds. */
Result runMrpt(const std::vector<Input>& log) {
  using namespace mrpt;
  const auto start = std::chrono::steady_clock::now();
  slam::CMetricMapBuilderICP builder;
  builder.setVerbosityLevel(mrpt::system::LVL_ERROR);
  builder.ICP_options.mapInitializers.push_back(maps::CSimplePointsMap::TMapDefinition());
  builder.initialize();
  Result r;
  r.trajectory.reserve(log.size());
  Pose2D last_odom = log.empty() ? Pose2D{} : log.front().odometry;
  for (const Input& in : log) {
    const std::size_t n = in.scan.ranges.size();
    auto obs = obs::CObservation2DRangeScan::Create();
    obs->timestamp = Clock::fromDouble(in.time);
    obs->aperture = static_cast<float>(in.scan.angle_increment * static_cast<double>(n - 1));
    obs->rightToLeft = true;
    obs->maxRange = in.scan.range_max;
    // MRPT's beams span the aperture symmetrically about the sensor's x axis.
    obs->sensorPose = poses::CPose3D(0, 0, 0, in.scan.angle_min + 0.5 * obs->aperture, 0, 0);
    obs->resizeScan(n);
    for (std::size_t i = 0; i < n; ++i) {
      const float d = in.scan.ranges[i];
      const bool valid = std::isfinite(d) && d >= in.scan.range_min && d < in.scan.range_max;
      obs->setScanRange(i, valid ? d : 0.0f);
      obs->setScanRangeValidity(i, valid);
    }
    const poses::CPose2D prev(last_odom.x, last_odom.y, last_odom.theta), now(in.odometry.x, in.odometry.y, in.odometry.theta);
    last_odom = in.odometry;
    obs::CActionRobotMovement2D move;
    move.computeFromOdometry(now - prev, obs::CActionRobotMovement2D::TMotionModelOptions());
    move.timestamp = obs->timestamp;
    obs::CActionCollection actions;
    actions.insert(move);
    obs::CSensoryFrame frame;
    frame.insert(obs);
    builder.processActionObservation(actions, frame);
    const poses::CPose3D p = builder.getCurrentPoseEstimation()->getMeanVal();
    r.trajectory.push_back(StampedPose{in.time, Pose2D{p.x(), p.y(), p.yaw()}});
  }
  r.wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return r;
}

void report(const char* name, const Result& r, double log_seconds, const std::vector<Relation>& relations) {
  const RelationErrors e = relationErrors(r.trajectory, relations);
  std::printf("  %-24s %7.1f s  %6.1fx real time   translation %.4f +- %.4f m   rotation %.3f +- %.3f deg  (%zu relations)\n",
              name, r.wall, log_seconds / r.wall, e.translation_mean, e.translation_std, e.rotation_mean, e.rotation_std,
              e.scored);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 3) {
    std::fprintf(stderr, "usage: slam_bench BAG RELATIONS [--scans N]\n");
    return 2;
  }
  std::size_t limit = static_cast<std::size_t>(-1);
  if (argc == 5 && std::string(argv[3]) == "--scans") limit = std::stoul(argv[4]);
  try {
    const std::vector<Input> log = readLog(argv[1], limit);
    if (log.size() < 2) {
      std::fprintf(stderr, "slam_bench: fewer than 2 scans with odometry in %s\n", argv[1]);
      return 1;
    }
    const std::vector<Relation> relations = readRelations(argv[2]);
    const double seconds = log.back().time - log.front().time;
    std::printf("slam_bench: %zu scans, %.0f s of log, one thread each\n", log.size(), seconds);
    std::fflush(stdout);
    const Result ours = runOurs(log);
    report("rugbot_mapping GraphSlam", ours, seconds, relations);
    std::fflush(stdout);
    const Result mrpt = runMrpt(log);
    report("MRPT ICP-SLAM", mrpt, seconds, relations);
    const RelationErrors e = relationErrors(ours.trajectory, relations);
    std::printf("slam_bench: GraphSlam %.1fx real time (target 75x), %.2fx MRPT ICP-SLAM's speed; translation %.4f m "
                "(goal: below Cartographer's 0.0229 m)\n",
                seconds / ours.wall, mrpt.wall / ours.wall, e.translation_mean);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "slam_bench: %s\n", e.what());
    return 1;
  }
  return 0;
}

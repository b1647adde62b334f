// SPDX-License-Identifier: BSD-3-Clause
// slam_offline BAG OUTDIR [--config FILE] [--scan-topic T] [--odom-topic T] [--relations FILE]
//                         [--odometry-only] [--first S] [--last S]
// Reads every scan of a bag with the odometry at its stamp and the laser's mount from /tf_static,
// runs the SLAM with the parameter set of FILE's `slam:` section (config/rugbot.yaml, the live
// nodelet's) as fast as the machine allows, and writes OUTDIR/trajectory.tum (the robot's base
// frame), OUTDIR/map.pgm and OUTDIR/map.yaml; with --relations, scores the trajectory against them.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <string>

#include "rugbot_mapping/graph_slam.h"
#include "rugbot_mapping/laser_log.h"
#include "rugbot_mapping/relation_metric.h"
#include "rugbot_mapping/slam_config.h"

using namespace rugbot_mapping;

namespace {
int usage() {
  std::fprintf(stderr,
               "usage: slam_offline BAG OUTDIR [--config config/rugbot.yaml] [--scan-topic /scan] [--odom-topic /odom]\n"
               "                    [--relations FILE] [--odometry-only] [--first SECONDS] [--last SECONDS]\n");
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 3) return usage();
  const std::string bag_path = argv[1], out = argv[2];
  std::string relations, config;
  LogTopics topics;
  bool odometry_only = false;
  for (int i = 3; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--odometry-only") {  // the baseline: the map built on odometry alone
      odometry_only = true;
      continue;
    }
    if (i + 1 >= argc) return usage();
    const std::string v = argv[++i];
    try {
      if (a == "--scan-topic") topics.scan = v;
      else if (a == "--odom-topic") topics.odom = v;
      else if (a == "--relations") relations = v;
      else if (a == "--config") config = v;
      else if (a == "--first") topics.first = std::stod(v);
      else if (a == "--last") topics.last = std::stod(v);
      else return usage();
    } catch (const std::exception&) {
      std::fprintf(stderr, "slam_offline: %s takes a number, not '%s'\n", a.c_str(), v.c_str());
      return 2;
    }
  }
  try {
    GraphSlamParams params = config.empty() ? GraphSlamParams{} : loadSlamConfig(config);
    if (odometry_only) params.matching = false;
    std::filesystem::create_directories(out);
    const auto read_start = std::chrono::steady_clock::now();
    const LaserLog log = readLaserLog(bag_path, topics);
    const double read_wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - read_start).count();
    std::fprintf(stderr, "slam_offline: %zu scans over %.0f s read in %.1f s (laser at %.2f %.2f %.2f in %s; %zu without odometry)\n",
                 log.scans.size(), log.duration(), read_wall, log.mount.x, log.mount.y, log.mount.theta,
                 log.base_frame.empty() ? "the odometry's frame" : log.base_frame.c_str(), log.without_odometry);
    GraphSlam slam{params};
    const std::size_t total = log.scans.size(), step = std::max<std::size_t>(1, total / 20);
    const auto start = std::chrono::steady_clock::now();
    for (std::size_t k = 0; k < total; ++k) {
      const LogScan& s = log.scans[k];
      slam.add(s.scan, s.odometry, s.time, s.tilt);
      if ((k + 1) % step == 0 && k + 1 < total) {
        const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        const double span = s.time - log.scans.front().time;
        std::fprintf(stderr, "slam_offline: %3.0f%%  %zu of %zu scans  %.0f s of log in %.1f s (%.0fx real time), %zu loop closures\n",
                     100.0 * (k + 1) / total, k + 1, total, span, wall, span / std::max(wall, 1e-9), slam.loopClosures());
      }
    }
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const std::vector<StampedPose> laser = slam.trajectory();
    const std::vector<StampedPose> trajectory = inFrame(laser, log.mount, RelationFrame::Base);
    writeTum(trajectory, out + "/trajectory.tum");
    slam.map().save(out + "/map");
    std::printf("slam_offline: %zu scans (%zu skipped, %zu kept out of the map, %zu searched again), %zu keyframes, "
                "%zu loop closures (%zu dropped as outliers), %.0f s of log in %.1f s: %.1fx real time; "
                "wrote %s/{trajectory.tum,map.pgm,map.yaml}\n",
                trajectory.size(), slam.skipped(), slam.doubtful(), slam.recoveries(), slam.keyframes(), slam.loopClosures(),
                slam.rejectedClosures(), log.duration(), wall, log.duration() / std::max(wall, 1e-9), out.c_str());
    if (!relations.empty()) {
      // Scored in the frame the relations are of (the laser's or the robot's), read off the odometry.
      const std::vector<Relation> truth = readRelations(relations);
      const RelationFrame frame = relationFrame(odometryTrajectory(log), log.mount, truth);
      const RelationErrors e = relationErrors(inFrame(laser, log.mount, frame), truth);
      std::printf("%s (poses of the %s frame)\n", describe(e).c_str(), frameName(frame));
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "slam_offline: %s\n", e.what());
    return 1;
  }
  return 0;
}

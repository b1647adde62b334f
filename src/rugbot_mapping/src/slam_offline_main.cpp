// SPDX-License-Identifier: BSD-3-Clause
// slam_offline BAG OUTDIR [--scan-topic T] [--odom-topic T] [--relations FILE]
// Reads every scan of a bag in order with rosbag::View, as fast as the machine allows, runs the
// scan-matching SLAM with the bag's odometry as the prior, and writes OUTDIR/trajectory.tum,
// OUTDIR/map.pgm and OUTDIR/map.yaml; with --relations, scores the trajectory against them.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>

#include <nav_msgs/Odometry.h>
#include <rosbag/bag.h>
#include <rosbag/view.h>
#include <sensor_msgs/LaserScan.h>

#include "rugbot_mapping/graph_slam.h"
#include "rugbot_mapping/relation_metric.h"
#include "rugbot_mapping/ros_conversions.h"
#include "rugbot_mapping/scan_slam.h"

using namespace rugbot_mapping;

namespace {
int usage() {
  std::fprintf(stderr, "usage: slam_offline BAG OUTDIR [--scan-topic /scan] [--odom-topic /odom] [--relations FILE] [--odometry-only]\n");
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 3) return usage();
  const std::string bag_path = argv[1], out = argv[2];
  std::string scan_topic = "/scan", odom_topic = "/odom", relations;
  GraphSlamParams params;
  for (int i = 3; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--odometry-only") {  // the baseline: the map built on odometry alone
      params.matching = false;
      continue;
    }
    if (i + 1 >= argc) return usage();
    if (a == "--scan-topic") scan_topic = argv[i + 1];
    else if (a == "--odom-topic") odom_topic = argv[i + 1];
    else if (a == "--relations") relations = argv[i + 1];
    else return usage();
    ++i;
  }
  try {
    std::filesystem::create_directories(out);
    rosbag::Bag bag(bag_path, rosbag::bagmode::Read);
    rosbag::View count(bag, rosbag::TopicQuery({scan_topic}));
    const std::size_t total = count.size();
    if (total == 0) {
      std::fprintf(stderr, "slam_offline: no messages on %s in %s\n", scan_topic.c_str(), bag_path.c_str());
      return 1;
    }
    rosbag::View view(bag, rosbag::TopicQuery({scan_topic, odom_topic}));
    GraphSlam slam{params};
    bool have_odom = false;
    nav_msgs::Odometry odom;
    std::size_t done = 0, next_report = total / 20;
    double first_stamp = -1.0, last_stamp = 0.0;
    const auto start = std::chrono::steady_clock::now();
    for (const rosbag::MessageInstance& m : view) {
      if (m.getTopic() == odom_topic) {
        if (auto o = m.instantiate<nav_msgs::Odometry>()) odom = *o, have_odom = true;
        continue;
      }
      auto s = m.instantiate<sensor_msgs::LaserScan>();
      if (!s) continue;
      ++done;
      if (!have_odom) continue;  // no prior yet
      const PlanarScan scan = planarScan(*s);
      const double t = s->header.stamp.toSec();
      if (first_stamp < 0) first_stamp = t;
      last_stamp = t;
      slam.add(scan, planar(odom), t, tiltOf(odom.pose.pose.orientation));
      if (done >= next_report) {
        const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        std::fprintf(stderr, "slam_offline: %3.0f%%  %zu of %zu scans  %.1f s of log in %.1f s (%.0fx real time)\n",
                     100.0 * done / total, done, total, last_stamp - first_stamp, wall, (last_stamp - first_stamp) / std::max(wall, 1e-9));
        next_report += total / 20;
      }
    }
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const std::vector<StampedPose> trajectory = slam.trajectory();
    writeTum(trajectory, out + "/trajectory.tum");
    slam.map().save(out + "/map");
    std::printf("slam_offline: %zu scans (%zu skipped, %zu kept out of the map, %zu searched again), %zu keyframes, "
                "%zu loop closures (%zu dropped as outliers), %.0f s of log in %.1f s: %.1fx real time; "
                "wrote %s/{trajectory.tum,map.pgm,map.yaml}\n",
                trajectory.size(), slam.skipped(), slam.doubtful(), slam.recoveries(), slam.keyframes(), slam.loopClosures(),
                slam.rejectedClosures(), last_stamp - first_stamp, wall, (last_stamp - first_stamp) / wall, out.c_str());
    if (!relations.empty()) {
      const RelationErrors e = relationErrors(trajectory, readRelations(relations));
      std::printf("%s\n", describe(e).c_str());
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "slam_offline: %s\n", e.what());
    return 1;
  }
  return 0;
}

// SPDX-License-Identifier: BSD-3-Clause
// correlative_search_bench [BAG] [--config FILE] [--window M] [--queries N]
// The loop closer's correlative search on a real log, by branch and bound against the exhaustive
// search it replaces (the baseline, in the same run): for N scans spread over the log, the submap
// of 17 keyframes 40 keyframes back (0.1 m, hits only, at their odometry poses, as GraphSlam
// builds it) and the scan searched for at its odometry pose in the largest window the SLAM uses
// (loop_max_window, loop_angle_window of config/rugbot.yaml). Prints the time a search each way,
// the ratio, and how many of the N answers are identical (all must be).
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>
#include <string>
#include <vector>

#include "rugbot_mapping/correlative_search.h"
#include "rugbot_mapping/laser_log.h"
#include "rugbot_mapping/slam_config.h"

using namespace rugbot_mapping;

int main(int argc, char** argv) {
  std::string bag = "../shared/data/fr079/fr079.sort.bag", config = "config/rugbot.yaml";
  int queries = 40;
  double window = -1.0;  // [m] the config's loop_max_window
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--config" && i + 1 < argc) {
      config = argv[++i];
    } else if (a == "--window" && i + 1 < argc) {
      window = std::atof(argv[++i]);
    } else if (a == "--queries" && i + 1 < argc) {
      queries = std::atoi(argv[++i]);
    } else if (!a.empty() && a[0] != '-') {
      bag = a;
    } else {
      std::fprintf(stderr, "usage: correlative_search_bench [BAG] [--config config/rugbot.yaml] [--window M] [--queries N]\n");
      return 2;
    }
  }
  if (queries < 1) {
    std::fprintf(stderr, "correlative_search_bench: --queries must be >= 1\n");
    return 2;
  }
  try {
    const GraphSlamParams p = loadSlamConfig(config);
    if (window < 0.0) window = p.loop_max_window;
    const LaserLog log = readLaserLog(bag);
    // Keyframes: a scan every keyframe_distance of odometry travel, as the SLAM takes them.
    std::vector<std::size_t> keys;
    for (std::size_t i = 0; i < log.scans.size(); ++i) {
      if (keys.empty()) {
        keys.push_back(i);
        continue;
      }
      const Pose2D d = log.scans[keys.back()].odometry.between(log.scans[i].odometry);
      if (std::hypot(d.x, d.y) >= p.keyframe_distance || std::abs(d.theta) >= p.keyframe_angle) keys.push_back(i);
    }
    constexpr int kBack = 40, kHalf = 8;
    if (static_cast<int>(keys.size()) < kBack + kHalf + 2) throw std::runtime_error("the log has too few keyframes");
    GridParams coarse = p.front.grid;
    coarse.resolution = 0.1;
    double fast_s = 0.0, all_s = 0.0;
    int identical = 0;
    for (int q = 0; q < queries; ++q) {
      const int k = kBack + kHalf + static_cast<int>((keys.size() - kBack - kHalf - 1) * static_cast<double>(q) / queries);
      OccupancyGrid submap(coarse);
      for (int j = k - kBack - kHalf; j <= k - kBack + kHalf; ++j) {
        const LogScan& s = log.scans[keys[j]];
        submap.insertHits(ScanSlam::points(s.scan, p.front.max_range, p.front.max_free_range), s.odometry, 1.0);
      }
      const LogScan& now = log.scans[keys[k]];
      const ScanPoints scan = ScanSlam::points(now.scan, p.front.max_range, p.front.max_free_range);
      const auto t0 = std::chrono::steady_clock::now();
      const CorrelativeSearch search(submap, window);
      const CorrelativeMatch fast = search.branchAndBound(scan, now.odometry, p.loop_angle_window);
      const auto t1 = std::chrono::steady_clock::now();
      const CorrelativeMatch all = search.exhaustive(scan, now.odometry, p.loop_angle_window);
      const auto t2 = std::chrono::steady_clock::now();
      fast_s += std::chrono::duration<double>(t1 - t0).count();  // the pyramid's construction included
      all_s += std::chrono::duration<double>(t2 - t1).count();
      identical += fast.score == all.score && fast.pose.x == all.pose.x && fast.pose.y == all.pose.y &&
                   fast.pose.theta == all.pose.theta;
    }
    std::printf("correlative search, %s, %d searches of +-%.1f m, +-%.2f rad at 0.1 m:\n", bag.c_str(), queries, window,
                p.loop_angle_window);
    std::printf("  exhaustive %.1f ms a search, branch and bound %.1f ms (with its pyramid): %.1fx faster; "
                "%d of %d answers identical\n",
                1e3 * all_s / queries, 1e3 * fast_s / queries, all_s / fast_s, identical, queries);
    return identical == queries ? 0 : 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "correlative_search_bench: %s\n", e.what());
    return 1;
  }
}

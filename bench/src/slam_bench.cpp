// SPDX-License-Identifier: BSD-3-Clause
// slam_bench [--data DIR]... [--config FILE] [--scans N] [--no-mrpt]
// The SLAM on every log under each DIR (each folder one bag and its .relations: the real logs of
// ../shared/data, the default, and the simulated ones of scripts/sim-logs), with the one parameter set of config/rugbot.yaml, against
// MRPT's ICP-SLAM (CMetricMapBuilderICP, Debian's libmrpt-slam-dev) on the same scans and odometry
// in the same run: per log, each one's relation error (Kuemmerle et al. 2009) beside Cartographer's
// published figure, and its wall-clock as a multiple of the log's real time. The bag is read into
// memory first, so neither is timed reading it.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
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

#include "rugbot_mapping/graph_slam.h"
#include "rugbot_mapping/laser_log.h"
#include "rugbot_mapping/relation_metric.h"
#include "rugbot_mapping/slam_config.h"

using namespace rugbot_mapping;
namespace fs = std::filesystem;

namespace {

/// Cartographer's absolute translational relation error (Hess et al., ICRA 2016, Table II), by the
/// bag's name: one figure, or the local and global relation sets' where the benchmark has both.
/// The hospital's file holds both kinds, unlabelled: its relations under kLocalSpan apart are
/// scored against the local figure, the others (the same place visited minutes apart) against
/// the global one.
struct Published {
  double local, global;  ///< [m]; global NAN where the log has one set
};
const std::map<std::string, Published> kCartographer = {
    {"intel", {0.0229, NAN}}, {"fr079", {0.0452, NAN}}, {"fr-clinic", {0.1078, 5.2242}}, {"aces", {0.0375, NAN}},
    {"mit-csail", {0.0319, NAN}}, {"mit-killian", {0.0395, NAN}}};
constexpr double kLocalSpan = 30.0;  // [s]

std::vector<Relation> spanning(const std::vector<Relation>& relations, bool local) {
  std::vector<Relation> out;
  for (const Relation& r : relations)
    if ((r.t2 - r.t1 < kLocalSpan) == local) out.push_back(r);
  return out;
}

struct LogFiles {
  std::string name, bag, relations;
};

/** Every folder of `dir` holding NAME.bag or NAME.sort.bag and NAME.relations, by name. */
std::vector<LogFiles> findLogs(const std::string& dir) {
  std::vector<LogFiles> logs;
  for (const fs::directory_entry& d : fs::directory_iterator(dir)) {
    if (!d.is_directory()) continue;
    for (const fs::directory_entry& f : fs::directory_iterator(d.path())) {
      if (f.path().extension() != ".relations") continue;
      const std::string stem = f.path().stem().string();
      for (const std::string& bag : {stem + ".sort.bag", stem + ".bag"})
        if (fs::exists(d.path() / bag)) {
          logs.push_back({stem, (d.path() / bag).string(), f.path().string()});
          break;
        }
    }
  }
  std::sort(logs.begin(), logs.end(), [](const LogFiles& a, const LogFiles& b) { return a.name < b.name; });
  return logs;
}

struct Result {
  double wall = 0.0;  ///< [s]
  std::vector<StampedPose> trajectory;  ///< the laser's
  std::size_t closures = 0, rejected = 0;
};

Result runOurs(const LaserLog& log, const GraphSlamParams& params) {
  const auto start = std::chrono::steady_clock::now();
  GraphSlam slam{params};
  for (const LogScan& s : log.scans) slam.add(s.scan, s.odometry, s.time, s.tilt);
  Result r;
  r.trajectory = slam.trajectory();
  r.wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  r.closures = slam.loopClosures();
  r.rejected = slam.rejectedClosures();
  return r;
}

/** MRPT's icp-slam application as a library: a point map, classic ICP, its default thresholds. */
Result runMrpt(const LaserLog& log) {
  using namespace mrpt;
  const auto start = std::chrono::steady_clock::now();
  slam::CMetricMapBuilderICP builder;
  builder.setVerbosityLevel(mrpt::system::LVL_ERROR);
  builder.ICP_options.mapInitializers.push_back(maps::CSimplePointsMap::TMapDefinition());
  builder.initialize();
  Result r;
  r.trajectory.reserve(log.scans.size());
  Pose2D last_odom = log.scans.front().odometry;
  for (const LogScan& in : log.scans) {
    const std::size_t n = in.scan.ranges.size();
    auto obs = obs::CObservation2DRangeScan::Create();
    obs->timestamp = Clock::fromDouble(in.time);
    obs->aperture = static_cast<float>(in.scan.angle_increment * static_cast<double>(n - 1));
    obs->rightToLeft = true;
    obs->maxRange = in.scan.range_max;
    // MRPT's beams span the aperture symmetrically about the sensor's x axis; the odometry given
    // is the laser's already.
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

RelationErrors report(const char* name, const Result& r, double log_seconds, const std::vector<Relation>& relations,
                      const LaserLog& log, RelationFrame frame) {
  const RelationErrors e = relationErrors(inFrame(r.trajectory, log.mount, frame), relations);
  std::printf("  %-24s %7.1f s  %6.1fx real time   translation %.4f +- %.4f m   rotation %.3f +- %.3f deg  (%zu relations)\n",
              name, r.wall, log_seconds / r.wall, e.translation_mean, e.translation_std, e.rotation_mean, e.rotation_std,
              e.scored);
  std::fflush(stdout);
  return e;
}

int usage() {
  std::fprintf(stderr, "usage: slam_bench [--data ../shared/data]... [--config config/rugbot.yaml] [--scans N] [--no-mrpt]\n");
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> data;
  std::string config;
  LogTopics topics;
  bool mrpt = true;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--no-mrpt") {
      mrpt = false;
      continue;
    }
    if (i + 1 >= argc) return usage();
    const std::string v = argv[++i];
    if (a == "--data") data.push_back(v);
    else if (a == "--config") config = v;
    else if (a == "--scans") topics.limit = std::stoul(v);
    else return usage();
  }
  try {
    const GraphSlamParams params = config.empty() ? GraphSlamParams{} : loadSlamConfig(config);
    if (data.empty()) data.push_back("../shared/data");
    std::vector<LogFiles> logs;
    std::string where;
    for (const std::string& d : data) {
      const std::vector<LogFiles> found = findLogs(d);
      if (found.empty()) {
        std::fprintf(stderr, "slam_bench: no log (a folder with NAME.bag and NAME.relations) under %s\n", d.c_str());
        return 1;
      }
      logs.insert(logs.end(), found.begin(), found.end());
      where += (where.empty() ? "" : " and ") + d;
    }
    std::printf("slam_bench: %zu logs under %s, parameters of %s, one thread each\n", logs.size(), where.c_str(),
                config.empty() ? "the compiled defaults" : config.c_str());
    struct Row {
      std::string name;
      double ours, multiple, mrpt, cartographer;
      std::string set;  ///< which relations: all, or the local or global ones
    };
    std::vector<Row> rows;
    bool all_better = true, all_fast = true;
    for (const LogFiles& f : logs) {
      const LaserLog log = readLaserLog(f.bag, topics);
      const std::vector<Relation> relations = readRelations(f.relations);
      const double seconds = log.duration();
      const RelationFrame frame = relationFrame(odometryTrajectory(log), log.mount, relations);
      std::printf("%s: %zu scans, %.0f s of log, laser at (%.2f, %.2f, %.2f) on %s, relations of the %s frame\n",
                  f.name.c_str(), log.scans.size(), seconds, log.mount.x, log.mount.y, log.mount.theta,
                  log.base_frame.c_str(), frameName(frame));
      std::fflush(stdout);
      const Result ours = runOurs(log, params);
      const RelationErrors e = report("rugbot_mapping GraphSlam", ours, seconds, relations, log, frame);
      std::printf("  %-24s %zu loop closures, %zu dropped by the graph\n", "", ours.closures, ours.rejected);
      Row row{f.name, e.translation_mean, seconds / ours.wall, NAN, NAN, "all"};
      Result theirs;
      if (mrpt) {
        theirs = runMrpt(log);
        row.mrpt = report("MRPT ICP-SLAM", theirs, seconds, relations, log, frame).translation_mean;
      }
      // A log with both kinds of relation (the hospital; the simulated logs, which have no
      // published figure) is scored on each kind apart.
      const auto c = kCartographer.find(f.name);
      const bool published = c != kCartographer.end();
      const bool both_kinds = !spanning(relations, true).empty() && !spanning(relations, false).empty();
      if (published ? std::isnan(c->second.global) : !both_kinds) {
        if (c != kCartographer.end()) row.cartographer = c->second.local;
        if (c != kCartographer.end()) all_better = all_better && row.ours < row.cartographer;
        rows.push_back(row);
      } else {
        for (bool local : {true, false}) {
          const std::vector<Relation> part = spanning(relations, local);
          const auto score = [&](const Result& r) {
            return relationErrors(inFrame(r.trajectory, log.mount, frame), part);
          };
          Row sub = row;
          sub.set = local ? "local" : "global";
          sub.ours = score(ours).translation_mean;
          sub.mrpt = mrpt ? score(theirs).translation_mean : NAN;
          sub.cartographer = !published ? NAN : local ? c->second.local : c->second.global;
          std::printf("  %-24s %s relations (%zu, %s 30 s apart): translation %.4f m, Cartographer %.4f m\n", "",
                      sub.set.c_str(), part.size(), local ? "under" : "at least", sub.ours, sub.cartographer);
          if (published) all_better = all_better && sub.ours < sub.cartographer;
          rows.push_back(sub);
        }
      }
      all_fast = all_fast && row.multiple >= 75.0;
    }
    std::printf("slam_bench: %-18s %-7s %10s %13s %10s %10s %8s\n", "log", "set", "GraphSlam", "Cartographer", "ratio", "MRPT",
                "speed");
    for (const Row& r : rows) {
      char published[40] = "            -          -";
      if (!std::isnan(r.cartographer))
        std::snprintf(published, sizeof published, "%12.4fm %9.2fx", r.cartographer, r.ours / r.cartographer);
      std::printf("slam_bench: %-18s %-7s %9.4fm %s %9.4fm %7.0fx\n", r.name.c_str(), r.set.c_str(), r.ours, published,
                  r.mrpt, r.multiple);
    }
    std::printf("slam_bench: %s Cartographer on every log with a published figure; %s at least 75x real time\n",
                all_better ? "better than" : "NOT better than", all_fast ? "every log" : "NOT every log");
  } catch (const std::exception& e) {
    std::fprintf(stderr, "slam_bench: %s\n", e.what());
    return 1;
  }
  return 0;
}

// SPDX-License-Identifier: BSD-3-Clause
// Issue 6's inserter target: this project's OctomapInserter against stock
// OcTree::insertPointCloud (what octomap_server calls) and its discretized mode, on the same
// SwissRanger and stereo frames from the simulator (orange arena, the robot driving a circle),
// 5 cm voxels, 5 m range, one thread. Target: >= 5x stock at >= 99 % voxel agreement, and
// under 10 ms a SwissRanger frame; and the filter chain under 3 ms a SwissRanger frame, beside
// PCL's StatisticalOutlierRemoval on the same frames.
#include <chrono>
#include <cstdio>
#include <string>
#include <vector>

#include <octomap/OcTree.h>

#include "rugbot_driver/sim/sensor_mounts.h"
#include "rugbot_driver/sim/simulator.h"
#include "rugbot_driver/sim/world_loader.h"
#include <pcl/filters/statistical_outlier_removal.h>

#include "rugbot_perception/cloud_filter.h"
#include "rugbot_perception/octomap_inserter.h"

using namespace rugbot_driver;
using namespace rugbot_driver::sim;
using Clock = std::chrono::steady_clock;

namespace {

struct Frame {
  std::vector<Eigen::Vector3f> points;  // world frame, NaN-free
  Eigen::Vector3f origin;
  pcl::PointCloud<pcl::PointXYZ> organised;  // sensor frame, as the driver publishes it
  Eigen::Isometry3f mount, pose;
};

/** SwissRanger and stereo frames of `seconds` of a slow circle in the world, in the world frame. */
void record(const std::string& world_file, double seconds, std::vector<Frame>* swissranger, std::vector<Frame>* stereo) {
  SimulatorParams p;
  p.mounts = mountsFromUrdfFile(RUGBOT_URDF);
  p.cameras = true;
  std::vector<std::string> warnings;
  Simulator sim(loadWorld(world_file, &warnings), p);
  const int steps = static_cast<int>(seconds * p.physics_rate);
  auto keep = [](const DepthFrame& f, const Eigen::Isometry3d& mount, const Eigen::Isometry3d& pose, std::vector<Frame>* out) {
    Frame frame;
    frame.origin = pose.translation().cast<float>();
    frame.mount = mount.cast<float>();
    frame.pose = pose.cast<float>();
    const Eigen::Isometry3f t = pose.cast<float>();
    frame.organised = pcl::PointCloud<pcl::PointXYZ>(f.width, f.height);
    for (std::size_t i = 0; i < f.points.size(); ++i) {
      const Eigen::Vector3f& q = f.points[i];
      frame.organised[i] = pcl::PointXYZ(q.x(), q.y(), q.z());
      if (q.allFinite()) frame.points.push_back(t * q);
    }
    out->push_back(std::move(frame));
  };
  for (int i = 0; i < steps; ++i) {
    if (i % 20 == 0) sim.command(TrackSpeeds{0.25, 0.40, 0.0});
    const SimOutput& o = sim.step();
    if (o.swissranger) keep(o.swissranger_frame, p.mounts.swissranger, o.robot.pose * p.mounts.swissranger, swissranger);
    if (o.stereo) keep(o.stereo_frame, p.mounts.stereo, o.robot.pose * p.mounts.stereo, stereo);
  }
}

octomap::Pointcloud toOctomap(const Frame& f) {
  octomap::Pointcloud pc;
  pc.reserve(f.points.size());
  for (const auto& p : f.points) pc.push_back(p.x(), p.y(), p.z());
  return pc;
}

double msPerFrame(Clock::duration d, std::size_t frames) {
  return std::chrono::duration<double, std::milli>(d).count() / static_cast<double>(frames);
}

}  // namespace

int main(int argc, char** argv) {
  const double seconds = argc > 1 ? std::atof(argv[1]) : 12.0;
  std::vector<Frame> swissranger, stereo;
  record(std::string(RUGBOT_WORLDS_DIR) + "/orange_arena.world", seconds, &swissranger, &stereo);
  constexpr double kResolution = 0.05, kRange = 5.0;
  bool ok = true;
  std::printf("octomap inserters, orange arena, %.0f s of driving, %.2f m voxels, %.1f m range, one thread:\n", seconds,
              kResolution, kRange);
  for (auto* frames : {&swissranger, &stereo}) {
    const bool is_sr = frames == &swissranger;
    std::size_t points = 0;
    for (const Frame& f : *frames) points += f.points.size();
    octomap::OcTree stock(kResolution), discrete(kResolution), ours(kResolution);
    rugbot_perception::OctomapInserter inserter(&ours, kRange);
    auto t0 = Clock::now();
    for (const Frame& f : *frames)
      stock.insertPointCloud(toOctomap(f), octomap::point3d(f.origin.x(), f.origin.y(), f.origin.z()), kRange);
    auto t1 = Clock::now();
    for (const Frame& f : *frames)
      discrete.insertPointCloud(toOctomap(f), octomap::point3d(f.origin.x(), f.origin.y(), f.origin.z()), kRange, false, true);
    auto t2 = Clock::now();
    for (const Frame& f : *frames) inserter.insert(f.points, f.origin);
    auto t3 = Clock::now();
    const double s = msPerFrame(t1 - t0, frames->size()), d = msPerFrame(t2 - t1, frames->size()),
                 o = msPerFrame(t3 - t2, frames->size());
    const double agree_ours = rugbot_perception::voxelAgreement(stock, ours);
    const double agree_discrete = rugbot_perception::voxelAgreement(stock, discrete);
    std::printf("  %-11s %3zu frames, %6.0f points a frame\n", is_sr ? "SwissRanger" : "stereo", frames->size(),
                static_cast<double>(points) / frames->size());
    std::printf("    stock insertPointCloud     %7.2f ms a frame  (%.2f M points/s)\n", s, points / (s * frames->size()) / 1e3);
    std::printf("    stock, discretized         %7.2f ms a frame  agreement %.4f  ratio %.1fx\n", d, agree_discrete, s / d);
    std::printf("    OctomapInserter            %7.2f ms a frame  agreement %.4f  ratio %.1fx (target 5x at 0.99%s)\n", o,
                agree_ours, s / o, is_sr ? ", under 10 ms" : "");
    ok = ok && s / o >= 5.0 && agree_ours >= 0.99 && (!is_sr || o < 10.0);
  }
  // The filter chain on the SwissRanger frames, beside PCL's StatisticalOutlierRemoval (the
  // usual PCL answer to speckle and flying pixels: 8 neighbours, 1 sigma) on the same frames.
  rugbot_perception::CloudFilterParams fp;
  fp.voxel = 0.025;
  const rugbot_perception::CloudFilter chain(fp);
  pcl::PointCloud<pcl::PointXYZ> out;
  rugbot_perception::CloudFilterStats stats, total;
  auto t0 = Clock::now();
  for (const Frame& f : swissranger) {
    chain.filter(f.organised, f.mount, f.pose, &out, &stats);
    total.input += stats.input;
    total.unsupported += stats.unsupported;
    total.output += stats.output;
  }
  auto t1 = Clock::now();
  pcl::StatisticalOutlierRemoval<pcl::PointXYZ> sor;
  sor.setMeanK(8);
  sor.setStddevMulThresh(1.0);
  for (const Frame& f : swissranger) {
    auto dense = f.organised.makeShared();
    sor.setInputCloud(dense);
    sor.filter(out);
  }
  auto t2 = Clock::now();
  const double c = msPerFrame(t1 - t0, swissranger.size()), b = msPerFrame(t2 - t1, swissranger.size());
  std::printf("  filter chain (range, neighbour support, body, 2.5 cm voxel grid) on the SwissRanger frames:\n");
  std::printf("    CloudFilter                %7.2f ms a frame  (target 3 ms; %.1f %% removed as unsupported, %.0f points out)\n", c,
              100.0 * total.unsupported / total.input, static_cast<double>(total.output) / swissranger.size());
  std::printf("    pcl StatisticalOutlierRemoval %4.2f ms a frame  ratio %.1fx\n", b, b / c);
  ok = ok && c < 3.0;
  return ok ? 0 : 1;
}

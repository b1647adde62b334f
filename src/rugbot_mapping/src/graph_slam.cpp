// SPDX-License-Identifier: BSD-3-Clause
#include "rugbot_mapping/graph_slam.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace rugbot_mapping {

void GraphSlamParams::validate() const {
  front.validate();
  if (!(keyframe_distance > 0.0 && keyframe_angle > 0.0)) throw std::invalid_argument("slam: keyframe thresholds must be > 0");
  if (local_keyframes < 1 || loop_min_separation < 1 || loop_candidates < 0 || loop_every < 1)
    throw std::invalid_argument("slam: local_keyframes, loop_min_separation >= 1, loop_candidates >= 0");
  if (!(loop_radius > 0.0 && loop_window > 0.0 && loop_angle_window > 0.0 && loop_min_score > 0.5 && loop_min_score < 1.0))
    throw std::invalid_argument("slam: bad loop-closure parameters");
}

GraphSlam::GraphSlam(const GraphSlamParams& params)
    : params_(params), matcher_(params.front.matcher), local_(params.front.grid) {
  params_.validate();
}

OccupancyGrid GraphSlam::submap(int first, int last, double resolution) const {
  GridParams g = params_.front.grid;
  g.resolution = resolution;
  OccupancyGrid m(g);
  for (int k = std::max(0, first); k <= last && k < static_cast<int>(scans_.size()); ++k) m.insert(scans_[k], graph_.poses()[k]);
  return m;
}

void GraphSlam::rebuildLocalMap() {
  const int last = static_cast<int>(scans_.size()) - 1;
  local_first_ = std::max(0, last - params_.local_keyframes + 1);
  local_ = submap(local_first_, last, params_.front.grid.resolution);
}

bool GraphSlam::add(const PlanarScan& scan, const Pose2D& odometry, double time, double tilt) {
  if (std::abs(tilt) > params_.front.max_tilt) {
    ++skipped_;
    return false;
  }
  ScanPoints pts = ScanSlam::points(scan, params_.front.max_range, params_.front.max_free_range);
  if (std::count(pts.hit.begin(), pts.hit.end(), true) < 10) {
    ++skipped_;
    return false;
  }
  if (scans_.empty()) {
    graph_.addNode(Pose2D{});
    scans_.push_back(pts);
    local_.insert(pts, Pose2D{});
    records_.push_back({time, 0, Pose2D{}});
    last_pose_ = Pose2D{};
    last_odometry_ = odometry;
    return true;
  }
  const Pose2D prior = last_pose_ * last_odometry_.between(odometry);
  const Pose2D pose = matcher_.match(local_, pts, prior);
  last_pose_ = pose;
  last_odometry_ = odometry;
  const int kf = static_cast<int>(scans_.size()) - 1;
  const Pose2D from_kf = graph_.poses()[kf].between(pose);
  if (std::hypot(from_kf.x, from_kf.y) < params_.keyframe_distance && std::abs(from_kf.theta) < params_.keyframe_angle) {
    records_.push_back({time, kf, from_kf});
    local_.insert(pts, pose);
    return true;
  }
  // A new keyframe, tied to the previous one by the match.
  const int id = graph_.addNode(pose);
  PoseEdge e;
  e.from = kf;
  e.to = id;
  e.measurement = from_kf;
  e.information = Eigen::Vector3d(1 / (0.02 * 0.02), 1 / (0.02 * 0.02), 1 / (0.01 * 0.01)).asDiagonal();
  graph_.addEdge(e);
  scans_.push_back(std::move(pts));
  records_.push_back({time, id, Pose2D{}});
  const std::size_t before = loops_;
  if (id % params_.loop_every == 0) closeLoops(id);
  if (loops_ != before) {
    last_pose_ = graph_.poses()[id];  // the graph moved the robot
    rebuildLocalMap();
  } else if (id - local_first_ >= 3 * params_.local_keyframes) {
    rebuildLocalMap();  // forget the far past: the local map stays local
  } else {
    local_.insert(scans_.back(), pose);
  }
  return true;
}

bool GraphSlam::correlativeSearch(const OccupancyGrid& coarse, const ScanPoints& scan, const Pose2D& guess, Pose2D* best) const {
  // Brute force over the window at the coarse map's cell size, 0.02 rad in angle: how many hit
  // endpoints land on occupied cells. The occupied cells are copied once into a byte grid with a
  // margin of the window, so the inner loop is one load per endpoint and offset.
  const double res = coarse.resolution();
  const int steps = static_cast<int>(params_.loop_window / res);
  const int w = coarse.width() + 2 * steps, h = coarse.height() + 2 * steps;
  std::vector<uint8_t> occupied(static_cast<std::size_t>(w) * h, 0);
  for (int j = 0; j < coarse.height(); ++j)
    for (int i = 0; i < coarse.width(); ++i)
      occupied[static_cast<std::size_t>(j + steps) * w + i + steps] = coarse.logOdds(i, j) > 0.0f;
  double best_score = -1.0;
  std::vector<int> cells;
  for (double da = -params_.loop_angle_window; da <= params_.loop_angle_window + 1e-9; da += 0.02) {
    const double th = guess.theta + da, c = std::cos(th), s = std::sin(th);
    cells.clear();
    for (std::size_t k = 0; k < scan.x.size(); ++k) {
      if (!scan.hit[k]) continue;
      int i, j;
      coarse.cellOf(guess.x + c * scan.x[k] - s * scan.y[k], guess.y + s * scan.x[k] + c * scan.y[k], &i, &j);
      if (i < 0 || j < 0 || i >= coarse.width() || j >= coarse.height()) continue;  // outside: never occupied
      cells.push_back((j + steps) * w + i + steps);
    }
    for (int dy = -steps; dy <= steps; ++dy)
      for (int dx = -steps; dx <= steps; ++dx) {
        const int offset = dy * w + dx;
        int score = 0;
        for (int cell : cells) score += occupied[cell + offset];
        if (score > best_score) {
          best_score = score;
          *best = Pose2D{guess.x + dx * res, guess.y + dy * res, th};
        }
      }
  }
  return best_score > 0.0;
}

void GraphSlam::closeLoops(int current) {
  const Pose2D here = graph_.poses()[current];
  std::vector<std::pair<double, int>> near;
  for (int j = 0; j + params_.loop_min_separation < current; ++j) {
    const double d = std::hypot(graph_.poses()[j].x - here.x, graph_.poses()[j].y - here.y);
    if (d < params_.loop_radius) near.push_back({d, j});
  }
  std::sort(near.begin(), near.end());
  // Candidates far apart along the trajectory: the nearest, then the nearest not beside it.
  std::vector<int> tried;
  for (const auto& [d, j] : near) {
    if (static_cast<int>(tried.size()) >= params_.loop_candidates) break;
    if (std::any_of(tried.begin(), tried.end(), [&](int t) { return std::abs(t - j) < 10; })) continue;
    tried.push_back(j);
    const OccupancyGrid coarse = submap(j - 8, j + 8, 0.1), fine = submap(j - 8, j + 8, params_.front.grid.resolution);
    Pose2D found;
    if (!correlativeSearch(coarse, scans_[current], here, &found)) continue;
    double score = 0.0;
    found = matcher_.match(fine, scans_[current], found, &score);
    if (score < params_.loop_min_score) continue;
    PoseEdge e;
    e.from = j;
    e.to = current;
    e.measurement = graph_.poses()[j].between(found);
    e.information = Eigen::Vector3d(1 / (0.05 * 0.05), 1 / (0.05 * 0.05), 1 / (0.02 * 0.02)).asDiagonal();
    e.robust = true;
    graph_.addEdge(e);
    ++loops_;
  }
  if (!tried.empty() && graph_.edges().back().to == current && graph_.edges().back().from != current - 1) graph_.optimize(10);
}

std::vector<StampedPose> GraphSlam::trajectory() const {
  std::vector<StampedPose> out;
  out.reserve(records_.size());
  for (const ScanRecord& r : records_) out.push_back({r.time, graph_.poses()[r.keyframe] * r.relative});
  return out;
}

OccupancyGrid GraphSlam::map() const { return submap(0, static_cast<int>(scans_.size()) - 1, params_.front.grid.resolution); }

}  // namespace rugbot_mapping

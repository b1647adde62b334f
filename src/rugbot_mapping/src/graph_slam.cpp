// SPDX-License-Identifier: BSD-3-Clause
#include "rugbot_mapping/graph_slam.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "rugbot_mapping/correlative_search.h"

namespace rugbot_mapping {

void GraphSlamParams::validate() const {
  front.validate();
  icp.validate();
  if (icp_keyframes < 1) throw std::invalid_argument("slam: icp_keyframes must be >= 1");
  if (!(doubt_jump > 0.0 && doubt_turn > 0.0)) throw std::invalid_argument("slam: doubt_jump and doubt_turn must be > 0");
  if (doubt_max_run < 0 || !(doubt_below >= 0.0 && doubt_below <= recover_below && recover_window > 0.0 && recover_angle_window > 0.0))
    throw std::invalid_argument("slam: doubt_below in [0, recover_below], doubt_max_run >= 0, recovery windows > 0");
  if (!(loop_window_growth >= 0.0 && loop_max_window >= loop_window))
    throw std::invalid_argument("slam: loop_window_growth >= 0 and loop_max_window >= loop_window");
  if (!(loop_sigma > 0.0)) throw std::invalid_argument("slam: loop_sigma must be > 0");
  if (!(loop_max_chi2 > 0.0)) throw std::invalid_argument("slam: loop_max_chi2 must be > 0");
  if (!(loop_min_inliers >= 0.0 && loop_min_inliers < 1.0)) throw std::invalid_argument("slam: loop_min_inliers must be in [0, 1)");
  if (!(keyframe_distance > 0.0 && keyframe_angle > 0.0)) throw std::invalid_argument("slam: keyframe thresholds must be > 0");
  if (local_keyframes < 1 || loop_min_separation < 1 || loop_candidates < 0 || loop_every < 1)
    throw std::invalid_argument("slam: local_keyframes, loop_min_separation >= 1, loop_candidates >= 0");
  if (!(loop_radius > 0.0 && loop_window > 0.0 && loop_angle_window > 0.0 && loop_min_score > 0.5 && loop_min_score < 1.0))
    throw std::invalid_argument("slam: bad loop-closure parameters");
}

GraphSlam::GraphSlam(const GraphSlamParams& params)
    : params_(params), matcher_(params.front.matcher), loop_matcher_([&] {
        // After the correlative search at 10 cm a closure needs only the two finest levels.
        MatcherParams m = params.front.matcher;
        m.levels = std::min(m.levels, 2);
        return m;
      }()), icp_(params.icp), local_(params.front.grid) {
  params_.validate();
}

OccupancyGrid GraphSlam::submap(int first, int last, double resolution, bool hits_only) const {
  GridParams g = params_.front.grid;
  g.resolution = resolution;
  OccupancyGrid m(g);
  // A loop closure's submap is only matched against: the walls and the space just in front of them.
  constexpr double kFreeLength = 1.0;  // [m]
  for (int k = std::max(0, first); k <= last && k < static_cast<int>(scans_.size()); ++k) {
    if (hits_only)
      m.insertHits(scans_[k], graph_.poses()[k], kFreeLength);
    else
      m.insert(scans_[k], graph_.poses()[k]);
  }
  return m;
}

LineCloud GraphSlam::lines(int first, int last) const {
  LineCloud cloud;
  for (int k = std::max(0, first); k <= last && k < static_cast<int>(scans_.size()); ++k) cloud.add(scans_[k], graph_.poses()[k]);
  cloud.index();
  return cloud;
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
    // The first scan lies at its odometry pose: the map frame is the odometry's frame, not the
    // laser's first pose (the SLAM nodelet gives odometry from the robot's start pose, where tf
    // world -> robotN/map puts the map; from the laser's pose, a team's two maps and their
    // victims had lain 0.2 m off in the world).
    graph_.addNode(odometry);
    scans_.push_back(pts);
    local_.insert(pts, odometry);
    if (params_.matching) recent_ = lines(0, 0);
    records_.push_back({time, 0, Pose2D{}});
    last_pose_ = odometry;
    last_odometry_ = odometry;
    return true;
  }
  const Pose2D prior = last_pose_ * last_odometry_.between(odometry);
  double inliers = 1.0;
  Pose2D pose = params_.matching ? matchFrontEnd(pts, prior, &inliers) : prior;
  const auto implausible = [&](const Pose2D& from, const Pose2D& to, double fit) {
    const Pose2D c = from.between(to);
    return fit < params_.doubt_below || std::hypot(c.x, c.y) > params_.doubt_jump || std::abs(c.theta) > params_.doubt_turn;
  };
  bool doubtful = implausible(prior, pose, inliers);
  if ((doubtful || inliers < params_.recover_below) && doubtful_run_ > 0 && params_.matching) {
    // In a run of doubtful scans the odometry may be what is wrong (Freiburg 079's reports every
    // reverse as forward): the run's own track, its last match moved on by odometry, is tried too,
    // so that the run's matches do not drift off with the odometry's error until none fits.
    const Pose2D tracked_prior = run_pose_ * run_odometry_.between(odometry);
    double tracked_inliers = 0.0;
    const Pose2D tracked = matchFrontEnd(pts, tracked_prior, &tracked_inliers);
    if (tracked_inliers > inliers && !implausible(tracked_prior, tracked, tracked_inliers)) {
      pose = tracked;
      inliers = tracked_inliers;
      doubtful = implausible(prior, pose, inliers);
    }
  }
  const int kf = static_cast<int>(scans_.size()) - 1;
  const Pose2D from_kf = graph_.poses()[kf].between(pose);
  if (doubtful && ++doubtful_run_ <= params_.doubt_max_run) {
    // A scan that fits nothing, or fits only far from where odometry puts it (the Intel log
    // repeats stale scans with fresh odometry): it gets a pose but neither the map nor the next
    // prior, which starts again from the last good scan.
    ++doubtful_;
    // Its pose: the match's if it fitted (a stale scan lies where it was taken), else odometry's.
    records_.push_back({time, kf, graph_.poses()[kf].between(inliers < params_.doubt_below ? prior : pose)});
    if (doubtful_run_ == 1) {
      run_pose_ = last_pose_;
      run_odometry_ = last_odometry_;
    }
    if (inliers >= params_.recover_below) {
      run_pose_ = pose;
      run_odometry_ = odometry;
    }
    return true;
  }
  doubtful_run_ = 0;
  last_pose_ = pose;
  last_odometry_ = odometry;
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
  travel_ += std::hypot(from_kf.x, from_kf.y);
  const std::size_t before = loops_;
  if (params_.matching && id % params_.loop_every == 0) closeLoops(id);
  if (loops_ != before) {
    last_pose_ = graph_.poses()[id];  // the graph moved the robot
    rebuildLocalMap();
  } else if (id - local_first_ >= 3 * params_.local_keyframes) {
    rebuildLocalMap();  // forget the far past: the local map stays local
  } else {
    local_.insert(scans_.back(), pose);
  }
  if (params_.matching) recent_ = lines(id - params_.icp_keyframes + 1, id);  // the front end's reference
  return true;
}

Pose2D GraphSlam::matchFrontEnd(const ScanPoints& scan, const Pose2D& prior, double* inliers) {
  IcpResult fit;
  const Pose2D pose = icp_.match(recent_, scan, prior, &fit);
  *inliers = fit.inliers;
  if (fit.inliers >= params_.recover_below) return pose;
  // Gauss-Newton found a poor local optimum (odometry is worst in a fast turn): search the window
  // around the prior exhaustively and keep what fits better.
  Pose2D found;
  if (!correlativeSearch(local_, scan, prior, params_.recover_window, params_.recover_angle_window, &found)) return pose;
  IcpResult again;
  const Pose2D other = icp_.match(recent_, scan, matcher_.match(local_, scan, found), &again);
  if (again.inliers <= fit.inliers) return pose;
  ++recoveries_;
  *inliers = again.inliers;
  return other;
}

bool GraphSlam::correlativeSearch(const OccupancyGrid& coarse, const ScanPoints& scan, const Pose2D& guess, double window,
                                  double angle_window, Pose2D* best, double* share) const {
  const CorrelativeMatch m = CorrelativeSearch(coarse, window).search(scan, guess, angle_window);
  if (share) *share = m.share;
  if (m.score >= 0) *best = m.pose;
  return m.found();
}

namespace {
constexpr double kMinCoarseShare = 0.3;
}  // namespace

void GraphSlam::closeLoops(int current) {
  const Pose2D here = graph_.poses()[current];
  // Drift grows with the distance since the last closure, and so does the search.
  const double window = std::min(params_.loop_max_window, params_.loop_window + params_.loop_window_growth * travel_);
  const double radius = params_.loop_radius + window - params_.loop_window;
  std::vector<std::pair<double, int>> near;
  for (int j = 0; j + params_.loop_min_separation < current; ++j) {
    const double d = std::hypot(graph_.poses()[j].x - here.x, graph_.poses()[j].y - here.y);
    if (d < radius) near.push_back({d, j});
  }
  std::sort(near.begin(), near.end());
  // Candidates far apart along the trajectory: the nearest, then the nearest not beside it.
  std::vector<int> tried;
  for (const auto& [d, j] : near) {
    if (static_cast<int>(tried.size()) >= params_.loop_candidates) break;
    if (std::any_of(tried.begin(), tried.end(), [&](int t) { return std::abs(t - j) < 10; })) continue;
    tried.push_back(j);
    const OccupancyGrid coarse = submap(j - 8, j + 8, 0.1, true);
    Pose2D found;
    double share = 0.0;
    if (!correlativeSearch(coarse, scans_[current], here, window, params_.loop_angle_window, &found, &share)) continue;
    // A place where under a third of the scan lands on the candidate's walls even at the best
    // offset is not the candidate's: the 5 cm submap and the rest are not worth building.
    if (share < kMinCoarseShare) continue;
    const OccupancyGrid fine = submap(j - 8, j + 8, params_.front.grid.resolution, true);
    double score = 0.0;
    found = loop_matcher_.match(fine, scans_[current], found, &score);
    if (score < params_.loop_min_score) continue;
    IcpResult icp;
    found = icp_.match(lines(j - 8, j + 8), scans_[current], found, &icp);
    if (!icp.converged || icp.inliers < params_.loop_min_inliers) continue;
    // Refinement that slid out of the searched window went along something featureless.
    if (std::abs(found.x - here.x) > window || std::abs(found.y - here.y) > window) continue;
    PoseEdge e;
    e.from = j;
    e.to = current;
    e.measurement = graph_.poses()[j].between(found);
    // The match's own shape: a corridor pins the closure across, not along.
    e.information = icp.hessian * (2.0 / (params_.loop_sigma * params_.loop_sigma));
    e.robust = true;
    graph_.addEdge(e);
    ++loops_;
    travel_ = 0.0;
  }
  if (!tried.empty() && graph_.edges().back().to == current && graph_.edges().back().from != current - 1) {
    graph_.optimize(10);
    const int wrong = graph_.removeOutliers(params_.loop_max_chi2);
    if (wrong > 0) {
      rejected_ += wrong;
      graph_.optimize(10);
    }
  }
}

std::vector<StampedPose> GraphSlam::trajectory() const {
  std::vector<StampedPose> out;
  out.reserve(records_.size());
  for (const ScanRecord& r : records_) out.push_back({r.time, graph_.poses()[r.keyframe] * r.relative});
  return out;
}

OccupancyGrid GraphSlam::map() const { return submap(0, static_cast<int>(scans_.size()) - 1, params_.front.grid.resolution); }

}  // namespace rugbot_mapping

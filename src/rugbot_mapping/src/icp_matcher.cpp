// SPDX-License-Identifier: BSD-3-Clause
#include "rugbot_mapping/icp_matcher.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <unordered_set>
#include <stdexcept>

#include <Eigen/Dense>

namespace rugbot_mapping {

void LineCloud::add(const ScanPoints& scan, const Pose2D& pose) {
  constexpr int kHalf = 2;            // neighbours each side along the scan
  // A neighbour further than this is across a gap. The beams of a wall spread with range (0.25 m
  // apart at 14 m and 1 deg), so the reach grows with it: a fixed one left every wall beyond
  // ~10 m without lines, and a building of long corridors (the Freiburg hospital) without
  // anything to match along them.
  constexpr double kReach = 0.25, kReachPerMetre = 0.06;  // [m], [m/m]
  constexpr double kFlatness = 0.05;  // smallest over largest spread: above it, not a line
  const double c = std::cos(pose.theta), s = std::sin(pose.theta);
  const int n = static_cast<int>(scan.x.size());
  for (int k = 0; k < n; ++k) {
    if (!scan.hit[k]) continue;
    const double reach = std::max(kReach, kReachPerMetre * std::sqrt(scan.x[k] * scan.x[k] + scan.y[k] * scan.y[k]));
    double sx = 0.0, sy = 0.0;
    int m = 0;
    double px[2 * kHalf + 1], py[2 * kHalf + 1];
    for (int q = std::max(0, k - kHalf); q <= std::min(n - 1, k + kHalf); ++q) {
      const double dx = scan.x[q] - scan.x[k], dy = scan.y[q] - scan.y[k];
      if (!scan.hit[q] || dx * dx + dy * dy > reach * reach) continue;
      px[m] = scan.x[q];
      py[m] = scan.y[q];
      sx += px[m];
      sy += py[m];
      ++m;
    }
    if (m < 3) continue;
    sx /= m;
    sy /= m;
    double cxx = 0.0, cxy = 0.0, cyy = 0.0;
    for (int q = 0; q < m; ++q) {
      cxx += (px[q] - sx) * (px[q] - sx);
      cxy += (px[q] - sx) * (py[q] - sy);
      cyy += (py[q] - sy) * (py[q] - sy);
    }
    // The covariance's eigenvectors in closed form: the line runs along the larger one.
    const double tr = cxx + cyy, det = cxx * cyy - cxy * cxy;
    const double disc = std::sqrt(std::max(0.0, tr * tr / 4 - det));
    const double large = tr / 2 + disc, small = tr / 2 - disc;
    if (large <= 0.0 || small > kFlatness * large) continue;
    double nx = cxy, ny = small - cxx;  // (C - small I) n = 0
    if (std::abs(cxy) < 1e-12) {
      nx = cxx < cyy ? 1.0 : 0.0;
      ny = cxx < cyy ? 0.0 : 1.0;
    }
    const double norm = std::hypot(nx, ny);
    nx /= norm;
    ny /= norm;
    x_.push_back(pose.x + c * scan.x[k] - s * scan.y[k]);
    y_.push_back(pose.y + s * scan.x[k] + c * scan.y[k]);
    nx_.push_back(c * nx - s * ny);
    ny_.push_back(s * nx + c * ny);
  }
}

void LineCloud::index() {
  if (x_.empty()) {
    width_ = height_ = 0;
    return;
  }
  thin();
  min_x_ = *std::min_element(x_.begin(), x_.end());
  min_y_ = *std::min_element(y_.begin(), y_.end());
  width_ = static_cast<int>((*std::max_element(x_.begin(), x_.end()) - min_x_) / cell_) + 1;
  height_ = static_cast<int>((*std::max_element(y_.begin(), y_.end()) - min_y_) / cell_) + 1;
  start_.assign(static_cast<std::size_t>(width_) * height_ + 1, 0);
  std::vector<int> bucket(x_.size());
  for (std::size_t k = 0; k < x_.size(); ++k) {
    bucket[k] = static_cast<int>((y_[k] - min_y_) / cell_) * width_ + static_cast<int>((x_[k] - min_x_) / cell_);
    ++start_[bucket[k] + 1];
  }
  for (std::size_t b = 1; b < start_.size(); ++b) start_[b] += start_[b - 1];
  order_.resize(x_.size());
  std::vector<int> fill(start_.begin(), start_.end() - 1);
  for (std::size_t k = 0; k < x_.size(); ++k) order_[fill[bucket[k]]++] = static_cast<int>(k);
}

void LineCloud::thin() {
  // One point per kThin square, the newest: the keyframes of a reference overlap, and eight copies
  // of a wall cost eight times the lookups (most of the SLAM's time) for no better a line.
  constexpr double kThin = 0.05;  // [m]
  std::unordered_set<std::int64_t> taken;
  taken.reserve(x_.size());
  std::vector<char> keep(x_.size(), 0);
  for (std::size_t k = x_.size(); k-- > 0;) {
    const std::int64_t key = (static_cast<std::int64_t>(std::floor(x_[k] / kThin)) << 32) ^
                             (static_cast<std::int64_t>(std::floor(y_[k] / kThin)) & 0xffffffff);
    keep[k] = taken.insert(key).second;
  }
  std::size_t n = 0;
  for (std::size_t k = 0; k < x_.size(); ++k) {
    if (!keep[k]) continue;
    x_[n] = x_[k], y_[n] = y_[k], nx_[n] = nx_[k], ny_[n] = ny_[k];
    ++n;
  }
  x_.resize(n), y_.resize(n), nx_.resize(n), ny_.resize(n);
}

int LineCloud::nearest(double x, double y, double radius) const {
  if (width_ == 0) return -1;
  const int bi = static_cast<int>(std::floor((x - min_x_) / cell_)), bj = static_cast<int>(std::floor((y - min_y_) / cell_));
  int best = -1;
  double best_d2 = radius * radius;
  for (int j = std::max(0, bj - 1); j <= std::min(height_ - 1, bj + 1); ++j)
    for (int i = std::max(0, bi - 1); i <= std::min(width_ - 1, bi + 1); ++i) {
      const int b = j * width_ + i;
      for (int q = start_[b]; q < start_[b + 1]; ++q) {
        const int k = order_[q];
        const double d2 = (x_[k] - x) * (x_[k] - x) + (y_[k] - y) * (y_[k] - y);
        if (d2 < best_d2) {
          best_d2 = d2;
          best = k;
        }
      }
    }
  return best;
}

void IcpParams::validate() const {
  if (iterations < 1) throw std::invalid_argument("icp: iterations must be >= 1");
  if (!(min_distance > 0.0 && max_distance >= min_distance && huber > 0.0 && max_correction > 0.0))
    throw std::invalid_argument("icp: distances must be > 0 and max_distance >= min_distance");
  if (!(gate_per_metre >= 0.0)) throw std::invalid_argument("icp: gate_per_metre must be >= 0");
  if (!(prior_weight >= 0.0)) throw std::invalid_argument("icp: prior_weight must be >= 0");
}

double IcpResult::conditioning() const {
  const double a = hessian(0, 0), b = hessian(0, 1), d = hessian(1, 1);
  return (a + d) / 2 - std::sqrt((a - d) * (a - d) / 4 + b * b);
}

namespace {
constexpr double kPriorRadius = 2.0;  // [m] a turn of 1 rad weighs as 2 m: a wall 2 m off moves so far
constexpr double kPriorHuber = 0.05;  // [m] the prior's error beyond which it pulls linearly
}  // namespace

IcpMatcher::IcpMatcher(const IcpParams& params) : params_(params) { params_.validate(); }

Pose2D IcpMatcher::match(const LineCloud& reference, const ScanPoints& scan, const Pose2D& start, IcpResult* result) const {
  Pose2D pose = start;
  IcpResult r;
  for (int it = 0; it < params_.iterations; ++it) {
    // The gate shrinks geometrically: wide while the pose is rough, tight once it has settled.
    const double gate = std::max(params_.min_distance, params_.max_distance * std::pow(0.7, it));
    const double c = std::cos(pose.theta), s = std::sin(pose.theta);
    Eigen::Matrix3d h = Eigen::Matrix3d::Zero();
    Eigen::Vector3d g = Eigen::Vector3d::Zero();
    int pairs = 0;
    for (std::size_t k = 0; k < scan.x.size(); ++k) {
      if (!scan.hit[k]) continue;
      const double px = scan.x[k], py = scan.y[k];
      const double wx = pose.x + c * px - s * py, wy = pose.y + s * px + c * py;
      const int q = reference.nearest(wx, wy, std::max(gate, params_.gate_per_metre * std::sqrt(px * px + py * py)));
      if (q < 0) continue;
      const double nx = reference.nx(q), ny = reference.ny(q);
      const double res = reference.lineDistance(q, wx, wy);
      const Eigen::Vector3d j(nx, ny, nx * (-s * px - c * py) + ny * (c * px - s * py));
      const double w = std::abs(res) < params_.huber ? 1.0 : params_.huber / std::abs(res);
      h += w * j * j.transpose();
      g -= w * j * res;
      ++pairs;
    }
    r.correspondences = pairs;
    if (pairs < 10) break;
    r.hessian = h / pairs;
    // A little damping: along a corridor nothing pulls, and the step there stays zero.
    h.diagonal().array() += 1e-6 * h.trace();
    if (params_.prior_weight > 0.0) {
      // The start (odometry) as a measurement of its own, worth prior_weight of a pair per pair:
      // where the scan pins the pose little (a sparse hall, a corridor), odometry holds it.
      // Huber on it too: an odometry spike (the Intel log's) or a reverse reported as forward
      // (Freiburg 079's) is the prior being wrong, and it must not hold a good match back.
      const Eigen::Vector3d off(pose.x - start.x, pose.y - start.y, std::remainder(pose.theta - start.theta, 2.0 * M_PI));
      const Eigen::Vector3d scale(1.0, 1.0, kPriorRadius * kPriorRadius);
      const double norm = std::sqrt(off.dot(scale.cwiseProduct(off)));
      const double w = params_.prior_weight * pairs * (norm < kPriorHuber ? 1.0 : kPriorHuber / norm);
      h.diagonal() += w * scale;
      g -= w * scale.cwiseProduct(off);
    }
    const Eigen::Vector3d step = h.ldlt().solve(g);
    pose.x += step.x();
    pose.y += step.y();
    pose.theta = std::remainder(pose.theta + step.z(), 2.0 * M_PI);
    if (gate <= params_.min_distance && step.head<2>().norm() < 1e-5 && std::abs(step.z()) < 1e-5) {
      r.converged = true;
      break;
    }
    if (it == params_.iterations - 1) r.converged = step.head<2>().norm() < 1e-3;
  }
  if (std::hypot(pose.x - start.x, pose.y - start.y) > params_.max_correction || r.correspondences < 10) {
    pose = start;
    r.converged = false;
  }
  // The share of hits that lie on a reference line at the result.
  const double c = std::cos(pose.theta), s = std::sin(pose.theta);
  int hits = 0, on = 0;
  for (std::size_t k = 0; k < scan.x.size(); ++k) {
    if (!scan.hit[k]) continue;
    ++hits;
    const double wx = pose.x + c * scan.x[k] - s * scan.y[k], wy = pose.y + s * scan.x[k] + c * scan.y[k];
    const int q = reference.nearest(wx, wy, std::max(params_.min_distance, params_.gate_per_metre * std::sqrt(scan.x[k] * scan.x[k] + scan.y[k] * scan.y[k])));
    if (q >= 0 && std::abs(reference.lineDistance(q, wx, wy)) < params_.huber * 2) ++on;
  }
  r.inliers = hits ? static_cast<double>(on) / hits : 0.0;
  if (result) *result = r;
  return pose;
}

}  // namespace rugbot_mapping

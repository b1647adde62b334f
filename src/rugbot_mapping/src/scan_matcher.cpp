// SPDX-License-Identifier: BSD-3-Clause
#include "rugbot_mapping/scan_matcher.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <Eigen/Dense>

namespace rugbot_mapping {

namespace {

/** The map's occupancy at a scale: each coarse cell the most occupied of the fine cells it covers. */
struct Level {
  const OccupancyGrid& map;
  int factor;
  double cell() const { return map.resolution() * factor; }
  double occupancy(int i, int j) const {
    float best = -1e9f;
    bool any = false;
    for (int a = 0; a < factor; ++a)
      for (int b = 0; b < factor; ++b) {
        const int fi = i * factor + a, fj = j * factor + b;
        if (!map.known(fi, fj)) continue;
        best = std::max(best, map.logOdds(fi, fj));
        any = true;
      }
    return any ? 1.0 - 1.0 / (1.0 + std::exp(best)) : 0.5;
  }
  /** Bilinear occupancy and its gradient at a world point. */
  double value(double x, double y, double* dx, double* dy) const {
    const double gx = (x - map.originX()) / cell() - 0.5, gy = (y - map.originY()) / cell() - 0.5;
    const int i = static_cast<int>(std::floor(gx)), j = static_cast<int>(std::floor(gy));
    const double fx = gx - i, fy = gy - j;
    const double m00 = occupancy(i, j), m10 = occupancy(i + 1, j), m01 = occupancy(i, j + 1), m11 = occupancy(i + 1, j + 1);
    *dx = ((m10 - m00) * (1 - fy) + (m11 - m01) * fy) / cell();
    *dy = ((m01 - m00) * (1 - fx) + (m11 - m10) * fx) / cell();
    return (m00 * (1 - fx) + m10 * fx) * (1 - fy) + (m01 * (1 - fx) + m11 * fx) * fy;
  }
};

}  // namespace

void MatcherParams::validate() const {
  if (iterations < 1 || levels < 0 || levels > 5) throw std::invalid_argument("matcher: iterations >= 1, levels 0..5 (0: no matching)");
  if (!(max_correction > 0.0)) throw std::invalid_argument("matcher: max_correction must be > 0");
  if (!(prior_weight >= 0.0)) throw std::invalid_argument("matcher: prior_weight must be >= 0");
}

ScanMatcher::ScanMatcher(const MatcherParams& params) : params_(params) { params_.validate(); }

Pose2D ScanMatcher::match(const OccupancyGrid& map, const ScanPoints& scan, const Pose2D& prior, double* score) const {
  Pose2D pose = prior;
  for (int level = params_.levels - 1; level >= 0; --level) {
    const Level lv{map, 1 << level};
    for (int it = 0; it < params_.iterations; ++it) {
      Eigen::Matrix3d h = Eigen::Matrix3d::Zero();
      Eigen::Vector3d g = Eigen::Vector3d::Zero();
      const double c = std::cos(pose.theta), s = std::sin(pose.theta);
      for (std::size_t k = 0; k < scan.x.size(); ++k) {
        if (!scan.hit[k]) continue;
        const double px = scan.x[k], py = scan.y[k];
        const double wx = pose.x + c * px - s * py, wy = pose.y + s * px + c * py;
        double dx, dy;
        const double m = lv.value(wx, wy, &dx, &dy);
        const Eigen::Vector3d j(dx, dy, dx * (-s * px - c * py) + dy * (c * px - s * py));
        h += j * j.transpose();
        g += j * (1.0 - m);
      }
      // A weak pull to the odometry prior: where the scan constrains nothing (a corridor's
      // length, a lone wall) Gauss-Newton would otherwise step freely; elsewhere it is 1 % of
      // what the scan says.
      const double n = h.trace() / 3.0 + 1e-9;
      const Eigen::Vector3d w = params_.prior_weight * n * Eigen::Vector3d(1.0, 1.0, 1.0);
      h += w.asDiagonal();
      g += w.cwiseProduct(Eigen::Vector3d(prior.x - pose.x, prior.y - pose.y, std::remainder(prior.theta - pose.theta, 2.0 * M_PI)));
      if (h.determinant() < 1e-12) break;
      const Eigen::Vector3d step = h.ldlt().solve(g);
      pose.x += step.x();
      pose.y += step.y();
      pose.theta = std::remainder(pose.theta + step.z(), 2.0 * M_PI);
      if (step.head<2>().norm() < 1e-4 && std::abs(step.z()) < 1e-4) break;
    }
  }
  if (std::hypot(pose.x - prior.x, pose.y - prior.y) > params_.max_correction) pose = prior;  // lost: trust odometry
  if (score) {
    const Level fine{map, 1};
    double sum = 0.0, dx, dy;
    int n = 0;
    const double c = std::cos(pose.theta), s = std::sin(pose.theta);
    for (std::size_t k = 0; k < scan.x.size(); ++k)
      if (scan.hit[k]) {
        sum += fine.value(pose.x + c * scan.x[k] - s * scan.y[k], pose.y + s * scan.x[k] + c * scan.y[k], &dx, &dy);
        ++n;
      }
    *score = n ? sum / n : 0.0;
  }
  return pose;
}

}  // namespace rugbot_mapping

// SPDX-License-Identifier: BSD-3-Clause
#include "rugbot_mapping/pose_graph.h"

#include <algorithm>
#include <cmath>

#include <Eigen/Sparse>
#include <Eigen/SparseCholesky>

namespace rugbot_mapping {

int PoseGraph::addNode(const Pose2D& initial) {
  poses_.push_back(initial);
  return static_cast<int>(poses_.size()) - 1;
}

namespace {
double chi2(const PoseEdge& e, const std::vector<Pose2D>& poses) {
  const Pose2D err = e.measurement.between(poses[e.from].between(poses[e.to]));
  const Eigen::Vector3d r(err.x, err.y, err.theta);
  return r.dot(e.information * r);
}
}  // namespace

int PoseGraph::removeOutliers(double max_chi2) {
  const std::size_t before = edges_.size();
  edges_.erase(std::remove_if(edges_.begin(), edges_.end(), [&](const PoseEdge& e) { return e.robust && chi2(e, poses_) > max_chi2; }),
               edges_.end());
  return static_cast<int>(before - edges_.size());
}

double PoseGraph::optimize(int iterations) {
  const int n = static_cast<int>(poses_.size());
  double chi2 = 0.0;
  if (n < 2) return chi2;
  for (int it = 0; it < iterations; ++it) {
    std::vector<Eigen::Triplet<double>> triplets;
    triplets.reserve(edges_.size() * 36 + 3);
    Eigen::VectorXd b = Eigen::VectorXd::Zero(3 * n);
    chi2 = 0.0;
    for (const PoseEdge& e : edges_) {
      const Pose2D& xi = poses_[e.from];
      const Pose2D& xj = poses_[e.to];
      // Error: the measurement's inverse times the estimate of the relative pose.
      const Pose2D est = xi.between(xj);
      const Pose2D err = e.measurement.between(est);
      const Eigen::Vector3d r(err.x, err.y, err.theta);
      const double e2 = r.dot(e.information * r);
      chi2 += e2;
      constexpr double kHuber = 3.0;  // sigmas
      const double weight = (e.robust && e2 > kHuber * kHuber) ? kHuber / std::sqrt(e2) : 1.0;
      // Jacobians of err with respect to xi and xj (small-angle: err ~ R_z^T (est - z)).
      const double ci = std::cos(xi.theta), si = std::sin(xi.theta), cz = std::cos(e.measurement.theta),
                   sz = std::sin(e.measurement.theta);
      const double dx = xj.x - xi.x, dy = xj.y - xi.y;
      Eigen::Matrix3d rz_t;
      rz_t << cz, sz, 0, -sz, cz, 0, 0, 0, 1;
      Eigen::Matrix3d a, bj;
      a << -ci, -si, -si * dx + ci * dy, si, -ci, -ci * dx - si * dy, 0, 0, -1;
      bj << ci, si, 0, -si, ci, 0, 0, 0, 1;
      a = rz_t * a;
      bj = rz_t * bj;
      const Eigen::Matrix3d o = e.information * weight;
      const Eigen::Matrix3d haa = a.transpose() * o * a, hab = a.transpose() * o * bj, hbb = bj.transpose() * o * bj;
      const int i3 = 3 * e.from, j3 = 3 * e.to;
      for (int r0 = 0; r0 < 3; ++r0)
        for (int c0 = 0; c0 < 3; ++c0) {
          triplets.emplace_back(i3 + r0, i3 + c0, haa(r0, c0));
          triplets.emplace_back(i3 + r0, j3 + c0, hab(r0, c0));
          triplets.emplace_back(j3 + r0, i3 + c0, hab(c0, r0));
          triplets.emplace_back(j3 + r0, j3 + c0, hbb(r0, c0));
        }
      b.segment<3>(i3) += a.transpose() * o * r;
      b.segment<3>(j3) += bj.transpose() * o * r;
    }
    for (int k = 0; k < 3; ++k) triplets.emplace_back(k, k, 1e9);  // the first pose stays where it is
    Eigen::SparseMatrix<double> h(3 * n, 3 * n);
    h.setFromTriplets(triplets.begin(), triplets.end());
    Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver(h);
    if (solver.info() != Eigen::Success) break;
    const Eigen::VectorXd dx = solver.solve(-b);
    double largest = 0.0;
    for (int i = 0; i < n; ++i) {
      poses_[i].x += dx(3 * i);
      poses_[i].y += dx(3 * i + 1);
      poses_[i].theta = std::remainder(poses_[i].theta + dx(3 * i + 2), 2.0 * M_PI);
      largest = std::max(largest, dx.segment<3>(3 * i).cwiseAbs().maxCoeff());
    }
    if (largest < 1e-4) break;
  }
  return chi2;
}

}  // namespace rugbot_mapping

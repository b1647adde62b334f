// SPDX-License-Identifier: BSD-3-Clause
#include "rugbot_mapping/relation_metric.h"

#include "rugbot_mapping/text_records.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iterator>
#include <stdexcept>

namespace rugbot_mapping {

std::vector<Relation> readRelations(const std::string& path) {
  return readRecords<Relation>(path, "t1 t2 x y z roll pitch yaw", [](std::istringstream& in, Relation* r) {
    double z, roll, pitch;
    return static_cast<bool>(in >> r->t1 >> r->t2 >> r->delta.x >> r->delta.y >> z >> roll >> pitch >> r->delta.theta);
  });
}

RelationErrors relationErrors(const std::vector<StampedPose>& trajectory, const std::vector<Relation>& relations,
                              double tolerance) {
  // The nearest pose in time, not the first within tolerance: the Intel log has bursts of scans
  // a millisecond apart, each 5 cm from the last.
  auto find = [&](double t, Pose2D* pose) {
    auto it = std::lower_bound(trajectory.begin(), trajectory.end(), t, [](const StampedPose& s, double v) { return s.time < v; });
    if (it != trajectory.begin() && (it == trajectory.end() || t - std::prev(it)->time < it->time - t)) --it;
    if (it == trajectory.end() || std::abs(it->time - t) > tolerance) return false;
    *pose = it->pose;
    return true;
  };
  RelationErrors e;
  std::vector<double> dt, dr;
  for (const Relation& r : relations) {
    Pose2D a, b;
    if (!find(r.t1, &a) || !find(r.t2, &b)) {
      ++e.missing;
      continue;
    }
    const Pose2D err = r.delta.between(a.between(b));
    dt.push_back(std::hypot(err.x, err.y));
    dr.push_back(std::abs(err.theta) * 180.0 / M_PI);
  }
  e.scored = dt.size();
  auto stats = [](const std::vector<double>& v, double* mean, double* sd) {
    if (v.empty()) return;
    double s = 0.0, s2 = 0.0;
    for (double x : v) s += x, s2 += x * x;
    *mean = s / v.size();
    *sd = std::sqrt(std::max(0.0, s2 / v.size() - *mean * *mean));
  };
  stats(dt, &e.translation_mean, &e.translation_std);
  stats(dr, &e.rotation_mean, &e.rotation_std);
  return e;
}

const char* frameName(RelationFrame frame) { return frame == RelationFrame::Laser ? "laser" : "base"; }

std::vector<StampedPose> inFrame(const std::vector<StampedPose>& laser, const Pose2D& mount, RelationFrame frame) {
  if (frame == RelationFrame::Laser) return laser;
  std::vector<StampedPose> robot(laser);
  const Pose2D back = mount.inverse();
  for (StampedPose& p : robot) p.pose = p.pose * back;
  return robot;
}

RelationFrame relationFrame(const std::vector<StampedPose>& laser_odometry, const Pose2D& mount,
                            const std::vector<Relation>& relations) {
  constexpr double kMaxSpan = 2.0, kMinTurn = 0.5;  // [s], [rad]: odometry is good over these
  if (std::hypot(mount.x, mount.y) < 0.01) return RelationFrame::Base;
  std::vector<Relation> turning;
  for (const Relation& r : relations)
    if (r.t2 - r.t1 <= kMaxSpan && std::abs(r.delta.theta) > kMinTurn) turning.push_back(r);
  const RelationErrors base = relationErrors(inFrame(laser_odometry, mount, RelationFrame::Base), turning),
                       ahead = relationErrors(laser_odometry, turning);
  if (base.scored < 10) return RelationFrame::Base;
  return ahead.translation_mean < base.translation_mean ? RelationFrame::Laser : RelationFrame::Base;
}

std::string describe(const RelationErrors& e) {
  char line[200];
  std::snprintf(line, sizeof line, "relation errors (%zu relations, %zu without poses): translation %.4f +- %.4f m, rotation %.3f +- %.3f deg",
                e.scored, e.missing, e.translation_mean, e.translation_std, e.rotation_mean, e.rotation_std);
  return line;
}

}  // namespace rugbot_mapping

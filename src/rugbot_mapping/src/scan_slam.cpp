// SPDX-License-Identifier: BSD-3-Clause
#include "rugbot_mapping/scan_slam.h"

#include "rugbot_mapping/text_records.h"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <stdexcept>

namespace rugbot_mapping {

void SlamParams::validate() const {
  grid.validate();
  matcher.validate();
  if (!(max_range > 0.0 && max_free_range > 0.0)) throw std::invalid_argument("slam: max_range and max_free_range must be > 0");
  if (!(max_tilt > 0.0)) throw std::invalid_argument("slam: max_tilt must be > 0");
}

ScanSlam::ScanSlam(const SlamParams& params) : params_(params), map_(params.grid), matcher_(params.matcher) {
  params_.validate();
}

ScanPoints ScanSlam::points(const PlanarScan& scan, double max_range, double max_free_range) {
  ScanPoints p;
  const double limit = std::min(max_range, scan.range_max), free_limit = std::min(limit, max_free_range);
  for (std::size_t i = 0; i < scan.ranges.size(); ++i) {
    const double r = scan.ranges[i];
    if (std::isnan(r) || r < scan.range_min) continue;  // errors, and REP 117's -Inf: nothing known
    const bool hit = std::isfinite(r) && r < limit;
    const double d = hit ? r : free_limit;
    if (!hit && !(r >= limit)) continue;
    const double a = scan.angle_min + i * scan.angle_increment;
    p.x.push_back(d * std::cos(a));
    p.y.push_back(d * std::sin(a));
    p.hit.push_back(hit);
  }
  return p;
}

bool ScanSlam::add(const PlanarScan& scan, const Pose2D& odometry, double time, double tilt) {
  if (std::abs(tilt) > params_.max_tilt) {
    ++skipped_;
    return false;
  }
  const ScanPoints pts = points(scan, params_.max_range, params_.max_free_range);
  std::size_t hits = 0;
  for (bool h : pts.hit) hits += h;
  if (hits < 10) {
    ++skipped_;
    return false;
  }
  Pose2D pose;
  if (trajectory_.empty()) {
    // The first scan lies at its odometry pose: the map frame is the odometry's frame (as
    // GraphSlam's).
    pose = odometry;
  } else {
    const Pose2D prior = last_pose_ * last_odometry_.between(odometry);
    pose = matcher_.match(map_, pts, prior);
  }
  map_.insert(pts, pose);
  trajectory_.push_back({time, pose});
  last_pose_ = pose;
  last_odometry_ = odometry;
  map_to_odom_ = pose * odometry.inverse();
  return true;
}

void writeTum(const std::vector<StampedPose>& trajectory, const std::string& path) {
  std::ofstream f(path);
  if (!f) throw std::runtime_error("cannot write " + path);
  char line[160];
  for (const StampedPose& s : trajectory) {
    std::snprintf(line, sizeof(line), "%.6f %.6f %.6f 0 0 0 %.9f %.9f\n", s.time, s.pose.x, s.pose.y, std::sin(0.5 * s.pose.theta),
                  std::cos(0.5 * s.pose.theta));
    f << line;
  }
  if (!f) throw std::runtime_error("writing " + path + " failed");
}

std::vector<StampedPose> readTum(const std::string& path) {
  return readRecords<StampedPose>(path, "timestamp x y z qx qy qz qw", [](std::istringstream& in, StampedPose* s) {
    double z, qx, qy, qz, qw;
    if (!(in >> s->time >> s->pose.x >> s->pose.y >> z >> qx >> qy >> qz >> qw)) return false;
    s->pose.theta = 2.0 * std::atan2(qz, qw);
    return true;
  });
}

}  // namespace rugbot_mapping

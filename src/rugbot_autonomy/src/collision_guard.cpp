// SPDX-License-Identifier: BSD-3-Clause
#include "rugbot_autonomy/collision_guard.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace rugbot_autonomy {

void CollisionGuardParams::validate() const {
  if (!(min_x < max_x && min_y < max_y && margin >= 0.0 && horizon > 0.0 && step > 0.0 && step <= horizon &&
        memory > 0.0 && memory_distance > 0.0 && max_range > 0.0 && drift >= 0.0 && relearn_distance >= 0.0 &&
        relearn_radius > 0.0 && relearn_speed > 0.0 && teammate_margin >= 0.0 && victim_radius >= 0.0 &&
        laser_overlap >= 0.0 && depth_hold >= 0.0 && view_tolerance >= 0.0))
    throw std::invalid_argument("guard: footprint min < max, margin >= 0, drift >= 0, teammate_margin >= 0, "
                                "victim_radius >= 0, laser_overlap >= 0, depth_hold >= 0, view_tolerance >= 0, "
                                "0 < step <= horizon, relearn_distance >= 0, memory, memory_distance, max_range, "
                                "relearn_radius and relearn_speed > 0");
}

CollisionGuard::CollisionGuard(const CollisionGuardParams& params, const TrackGeometry& geometry)
    : params_(params), geometry_(geometry) {
  params_.validate();
}

void CollisionGuard::addScan(const rugbot_perception::LaserScan& scan, const Pose2D& laser, double time) {
  if (have_laser_) {
    const double dx = laser.x - last_laser_.x, dy = laser.y - last_laser_.y;
    odometer_ += std::hypot(dx, dy);
    forward_ += std::max(0.0, dx * std::cos(laser.yaw) + dy * std::sin(laser.yaw));
  }
  last_laser_ = laser;
  last_scan_ = scan;
  have_laser_ = true;
  expire(time);
  // Older points where this scan looks (and keeps points) are superseded by it: pruned once here,
  // not every cycle. So are the map's walls.
  for (Memory& old : scans_) {
    if (old.depth) continue;  // the laser's plane is 0.4 m up: it cannot vouch for what lies lower
    old.dropWhere([&](std::size_t k) { return inLatestView(old.x[k], old.y[k]); });
  }
  dropWallsInView();
  Memory m;
  m.time = time;
  m.odometer = odometer_;
  const double c = std::cos(laser.yaw), s = std::sin(laser.yaw);
  for (std::size_t i = 0; i < scan.ranges.size(); i += 2) {  // every other beam: 0.7 deg is plenty
    const float d = scan.distance(i);
    if (!std::isfinite(d) || d > params_.max_range || d <= 0.0f) continue;
    const double a = scan.angle_min + scan.angle_increment * static_cast<double>(i);
    const double lx = d * std::cos(a), ly = d * std::sin(a);
    m.x.push_back(laser.x + c * lx - s * ly);
    m.y.push_back(laser.y + s * lx + c * ly);
  }
  scans_.push_back(std::move(m));
}

bool CollisionGuard::inLatestView(double x, double y) const {
  if (!have_laser_ || !(last_scan_.angle_increment > 0.0f)) return false;
  const rugbot_perception::LaserScan& scan = last_scan_;
  const double fov_min = scan.angle_min,
               fov_max = scan.angle_min + scan.angle_increment * static_cast<double>(scan.ranges.size());
  double sx, sy;
  toLocal(last_laser_, x, y, &sx, &sy);
  // Only where this scan keeps what it sees (within max_range) does it have the say.
  if (sx * sx + sy * sy > params_.max_range * params_.max_range) return false;
  const double bearing = std::atan2(sy, sx);
  if (!(bearing >= fov_min && bearing <= fov_max)) return false;
  const long i = std::lround((bearing - scan.angle_min) / scan.angle_increment);
  if (i < 0 || i >= static_cast<long>(scan.ranges.size())) return false;
  // NaN (no measurement, an error code): the beam says nothing about what lies there.
  const float d = scan.distance(static_cast<std::size_t>(i));
  return !std::isnan(d) && d >= std::hypot(sx, sy) - params_.view_tolerance;
}

void CollisionGuard::dropWallsInView() {
  walls_.dropWhere([&](std::size_t k) { return inLatestView(walls_.x[k], walls_.y[k]); });
}

void CollisionGuard::setMapWalls(const std::vector<rugbot_perception::Point3>& walls) {
  walls_.x.clear();
  walls_.y.clear();
  for (const rugbot_perception::Point3& w : walls) {
    if (!std::isfinite(w.x) || !std::isfinite(w.y)) continue;
    walls_.x.push_back(w.x);
    walls_.y.push_back(w.y);
  }
  dropWallsInView();
}

void CollisionGuard::expire(double time) {
  // A robot held still (blocked, waiting for the operator) keeps what it saw: expiry is by travel,
  // with a time bound. Time going back by more than a sensor's lag (a bag replayed from its start)
  // clears it; a cloud stamped a little before the latest scan does not.
  constexpr double kLag = 1.0;  // [s]
  while (!scans_.empty() && (time - scans_.front().time > params_.memory || time < scans_.front().time - kLag ||
                             odometer_ - scans_.front().odometer > params_.memory_distance))
    scans_.pop_front();
}

bool DepthView::sees(const rugbot_perception::Point3& p, double max_range) const {
  double lx, ly;
  toLocal(pose, p.x, p.y, &lx, &ly);
  const double dz = p.z - z, c = std::cos(pitch), s = std::sin(pitch);
  // Into the camera's frame: undo the pitch about its y axis.
  const double cx = c * lx - s * dz, cz = s * lx + c * dz;
  const double range2 = lx * lx + ly * ly + dz * dz;
  return cx > 0.0 && std::abs(ly) <= cx * std::tan(0.5 * horizontal_fov) &&
         std::abs(cz) <= cx * std::tan(0.5 * vertical_fov) && range2 >= min_range * min_range &&
         lx * lx + ly * ly <= max_range * max_range;
}

void CollisionGuard::addObstacles(const std::vector<rugbot_perception::Point3>& points, const DepthView& view,
                                  double time) {
  expire(time);
  for (Memory& old : scans_) {
    if (!old.depth || time - old.time < params_.depth_hold) continue;
    old.dropWhere([&](std::size_t k) {
      return view.sees(rugbot_perception::Point3{old.x[k], old.y[k], old.z[k]}, params_.max_range);
    });
  }
  Memory m;
  m.time = time;
  m.odometer = odometer_;
  m.depth = true;
  const rugbot_perception::LaserScan& scan = last_scan_;
  // Whether the latest scan's beam towards (x, y) ends at it: a wall the laser keeps fresh itself.
  auto laserSees = [&](double x, double y) {
    if (!have_laser_ || scan.ranges.empty() || !(scan.angle_increment > 0.0f)) return false;
    double lx, ly;
    toLocal(last_laser_, x, y, &lx, &ly);
    const long i = std::lround((std::atan2(ly, lx) - scan.angle_min) / scan.angle_increment);
    if (i < 0 || i >= static_cast<long>(scan.ranges.size())) return false;
    const float d = scan.distance(static_cast<std::size_t>(i));
    return std::isfinite(d) && d <= std::hypot(lx, ly) + params_.laser_overlap;
  };
  for (const rugbot_perception::Point3& p : points) {
    const double dx = p.x - view.pose.x, dy = p.y - view.pose.y;
    if (!std::isfinite(dx) || !std::isfinite(dy) || dx * dx + dy * dy > params_.max_range * params_.max_range) continue;
    if (laserSees(p.x, p.y)) continue;
    m.x.push_back(p.x);
    m.y.push_back(p.y);
    m.z.push_back(p.z);
  }
  scans_.push_back(std::move(m));
}

void CollisionGuard::forget() {
  scans_.clear();
  relearn_until_ = forward_ + params_.relearn_distance;
}

bool CollisionGuard::relearnCreep(const Pose2D& pose, TrackCommand* cmd) const {
  *cmd = TrackCommand{};
  if (!relearning()) return false;
  Box box;
  const auto pts = nearby(pose, params_.relearn_speed, &box);
  if (!clearOf(pts, box, params_.relearn_speed, 0.0)) return false;
  *cmd = geometry_.command(params_.relearn_speed, 0.0);
  return true;
}

std::size_t CollisionGuard::points() const {
  std::size_t n = 0;
  for (const Memory& m : scans_) n += m.x.size();
  return n;
}

std::vector<rugbot_perception::Point3> CollisionGuard::obstacles() const {
  std::vector<rugbot_perception::Point3> out;
  constexpr double kLaserPlane = 0.4;  // [m] scan points carry no height; the front laser's
  for (const Memory& m : scans_)
    for (std::size_t k = 0; k < m.x.size(); ++k) out.push_back({m.x[k], m.y[k], m.depth ? m.z[k] : kLaserPlane});
  for (std::size_t k = 0; k < mate_x_.size(); ++k) out.push_back({mate_x_[k], mate_y_[k], 0.0});
  for (std::size_t k = 0; k < victim_x_.size(); ++k) out.push_back({victim_x_[k], victim_y_[k], 0.0});
  for (std::size_t k = 0; k < walls_.x.size(); ++k) out.push_back({walls_.x[k], walls_.y[k], kLaserPlane});
  return out;
}

double CollisionGuard::clearance(const Pose2D& pose) const {
  const double far = params_.max_range * params_.max_range;
  double nearest = far;
  auto consider = [&](const std::vector<double>& xs, const std::vector<double>& ys) {
    for (std::size_t k = 0; k < xs.size(); ++k) nearest = std::min(nearest, std::pow(xs[k] - pose.x, 2) + std::pow(ys[k] - pose.y, 2));
  };
  for (const Memory& m : scans_) consider(m.x, m.y);
  consider(mate_x_, mate_y_);
  consider(victim_x_, victim_y_);
  consider(walls_.x, walls_.y);
  return nearest < far ? std::sqrt(nearest) : std::numeric_limits<double>::infinity();
}

std::vector<rugbot_perception::Point3> CollisionGuard::depthObstacles() const {
  std::vector<rugbot_perception::Point3> out;
  for (const Memory& m : scans_)
    if (m.depth)
      for (std::size_t k = 0; k < m.x.size(); ++k) out.push_back({m.x[k], m.y[k], m.z[k]});
  return out;
}

namespace {
struct Arc {
  double v, w;
};
}  // namespace

std::vector<CollisionGuard::Near> CollisionGuard::nearby(const Pose2D& pose, double speed, Box* box) const {
  const CollisionGuardParams& p = params_;
  const double m = p.margin;
  const double reach =
      std::hypot(std::max(-p.min_x, p.max_x), std::max(-p.min_y, p.max_y)) + m + speed * p.horizon +
      p.drift * p.memory_distance;
  // Each side's margin, shrunk to the gap of what is already nearer than it. A point beside a
  // corner counts against the side with the larger gap: that side shrinks least.
  double front = m, back = m, left = m, right = m;
  std::vector<Near> pts;
  auto consider = [&](double x, double y, double extra) {
    double lx, ly;
    toLocal(pose, x, y, &lx, &ly);
    if (lx * lx + ly * ly > reach * reach) return;
    const double gx = std::max(lx - p.max_x, p.min_x - lx), gy = std::max(ly - p.max_y, p.min_y - ly);
    if (gx <= 0.0 && gy <= 0.0) return;  // inside the body now
    pts.push_back(Near{lx, ly, extra, extra});
    if (gx >= m || gy >= m) return;  // outside the grown box
    if (gx > gy)
      (lx > 0.0 ? front : back) = std::min(lx > 0.0 ? front : back, gx);
    else
      (ly > 0.0 ? left : right) = std::min(ly > 0.0 ? left : right, gy);
  };
  for (const Memory& mem : scans_) {
    const double drift = p.drift * (odometer_ - mem.odometer);
    for (std::size_t k = 0; k < mem.x.size(); ++k) consider(mem.x[k], mem.y[k], drift);
  }
  for (std::size_t k = 0; k < mate_x_.size(); ++k) consider(mate_x_[k], mate_y_[k], p.teammate_margin);
  for (std::size_t k = 0; k < victim_x_.size(); ++k) consider(victim_x_[k], victim_y_[k], 0.0);
  for (std::size_t k = 0; k < walls_.x.size(); ++k) consider(walls_.x[k], walls_.y[k], 0.0);
  // A hair less than the gap, so that the pose itself is clear and keeping the distance is too.
  constexpr double kHair = 1e-3;
  auto shrink = [](double g) { return std::max(0.0, g - kHair); };
  *box = Box{p.min_x - (back < m ? shrink(back) : m), p.max_x + (front < m ? shrink(front) : m),
             p.min_y - (right < m ? shrink(right) : m), p.max_y + (left < m ? shrink(left) : m)};
  // The drift margin, like the margin, may keep a gap but not close it: along and across the body
  // apart. Clamped to the larger of the two gaps, a wall's point behind the tail, seen a metre of
  // travel ago, grew across onto the body's side and stopped it reversing along that wall, the
  // way it came (a mission's robot stood boxed in beside a wall for minutes).
  for (Near& n : pts) {
    n.extra_x = std::clamp(std::max(n.x - box->max_x, box->min_x - n.x) - kHair, 0.0, n.extra_x);
    n.extra_y = std::clamp(std::max(n.y - box->max_y, box->min_y - n.y) - kHair, 0.0, n.extra_y);
  }
  return pts;
}

void CollisionGuard::setTeammates(const std::vector<Pose2D>& poses) {
  const CollisionGuardParams& p = params_;
  mate_x_.clear();
  mate_y_.clear();
  // Each one's outline every 5 cm: the body's box is what the arc is checked against.
  constexpr double kSpacing = 0.05;
  const double lx = p.max_x - p.min_x, ly = p.max_y - p.min_y;
  const int nx = static_cast<int>(std::ceil(lx / kSpacing)), ny = static_cast<int>(std::ceil(ly / kSpacing));
  for (const Pose2D& o : poses) {
    const double c = std::cos(o.yaw), s = std::sin(o.yaw);
    auto add = [&](double x, double y) {
      mate_x_.push_back(o.x + c * x - s * y);
      mate_y_.push_back(o.y + s * x + c * y);
    };
    for (int i = 0; i <= nx; ++i) {
      const double x = p.min_x + lx * i / nx;
      add(x, p.min_y);
      add(x, p.max_y);
    }
    for (int j = 1; j < ny; ++j) {
      const double y = p.min_y + ly * j / ny;
      add(p.min_x, y);
      add(p.max_x, y);
    }
  }
}

void CollisionGuard::setVictims(const std::vector<rugbot_perception::Point3>& positions) {
  victim_x_.clear();
  victim_y_.clear();
  const double r = params_.victim_radius;
  if (r <= 0.0) return;
  // Each disc's outline every 5 cm or so: the body's box is what the arc is checked against.
  const int n = std::max(8, static_cast<int>(std::ceil(2.0 * M_PI * r / 0.05)));
  for (const rugbot_perception::Point3& v : positions)
    for (int i = 0; i < n; ++i) {
      const double a = 2.0 * M_PI * i / n;
      victim_x_.push_back(v.x + r * std::cos(a));
      victim_y_.push_back(v.y + r * std::sin(a));
    }
}

bool CollisionGuard::withinTrail(const Trail& trail, const Pose2D& pose, double v, double w) const {
  const CollisionGuardParams& p = params_;
  const auto& poses = trail.points();
  if (poses.empty()) return false;
  // The body's corners and mid-sides, each inside the body's box now or at some pose of the trail.
  const double xs[] = {p.min_x, 0.5 * (p.min_x + p.max_x), p.max_x}, ys[] = {p.min_y, 0.0, p.max_y};
  for (double t = p.step; t <= p.horizon + 1e-9; t += p.step) {
    const Pose2D at = compose(pose, alongArc(v, w, t));
    for (double bx : xs)
      for (double by : ys) {
        if (bx == xs[1] && by == 0.0) continue;
        const double wx = at.x + std::cos(at.yaw) * bx - std::sin(at.yaw) * by;
        const double wy = at.y + std::sin(at.yaw) * bx + std::cos(at.yaw) * by;
        auto within = [&](const Pose2D& q) {
          double lx, ly;
          toLocal(q, wx, wy, &lx, &ly);
          return lx >= p.min_x && lx <= p.max_x && ly >= p.min_y && ly <= p.max_y;
        };
        // Where the body is now counts too: the trail keeps a point only every few centimetres.
        if (!within(pose) && std::none_of(poses.begin(), poses.end(), within)) return false;
      }
  }
  return true;
}

bool CollisionGuard::clear(const std::vector<Near>& pts, const Box& box, double v, double w, const Pose2D& pose,
                           const Trail* trail) const {
  // Relearning lets through what drives the laser over the forgotten side (gently forward) or
  // stays where the body was (the trail). Where not even a creep forward is clear, it would hold
  // the robot for good: then the map's walls and what the laser sees now judge every motion.
  if (relearning() && !(v > 0.0 && std::abs(w) * params_.relearn_radius <= v) &&
      !(trail && withinTrail(*trail, pose, v, w)) && clearOf(pts, box, params_.relearn_speed, 0.0))
    return false;
  return clearOf(pts, box, v, w);
}

bool CollisionGuard::clearOf(const std::vector<Near>& pts, const Box& box, double v, double w) const {
  for (double t = params_.step; t <= params_.horizon + 1e-9; t += params_.step) {
    const Pose2D a = alongArc(v, w, t);
    const double px = a.x, py = a.y, c = std::cos(a.yaw), s = std::sin(a.yaw);
    for (const Near& n : pts) {
      const double dx = n.x - px, dy = n.y - py;
      const double lx = c * dx + s * dy, ly = -s * dx + c * dy;
      if (lx > box.min_x - n.extra_x && lx < box.max_x + n.extra_x && ly > box.min_y - n.extra_y &&
          ly < box.max_y + n.extra_y)
        return false;
    }
  }
  return true;
}

bool CollisionGuard::safe(const TrackCommand& cmd, const Pose2D& pose, const Trail* trail) const {
  const double v = geometry_.speed(cmd), w = geometry_.turnRate(cmd);
  Box box;
  const auto pts = nearby(pose, std::abs(v), &box);
  return clear(pts, box, v, w, pose, trail);
}

TrackCommand CollisionGuard::guard(const TrackCommand& cmd, const Pose2D& pose, bool* blocked,
                                   const Trail* trail) const {
  if (blocked) *blocked = false;
  const double v = geometry_.speed(cmd), w = geometry_.turnRate(cmd);
  Box box;
  const auto pts = nearby(pose, std::abs(v), &box);
  if (clear(pts, box, v, w, pose, trail)) return cmd;
  // Less turn first (the turn swings the corners), then less speed, then the turn alone.
  for (const Arc a : {Arc{v, 0.5 * w}, Arc{v, 0.0}, Arc{0.5 * v, 0.5 * w}, Arc{0.5 * v, 0.0}, Arc{0.0, w},
                      Arc{0.0, 0.5 * w}}) {
    if (std::abs(a.v) + std::abs(a.w) < 1e-6 || !clear(pts, box, a.v, a.w, pose, trail)) continue;
    TrackCommand c = geometry_.command(a.v, a.w);
    c.flipper = cmd.flipper;
    return c;
  }
  if (blocked) *blocked = true;
  TrackCommand stop;
  stop.flipper = cmd.flipper;
  return stop;
}

}  // namespace rugbot_autonomy

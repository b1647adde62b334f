// SPDX-License-Identifier: BSD-3-Clause
#include "rugbot_autonomy/largest_opening.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>

namespace rugbot_autonomy {

void LargestOpeningParams::read(const ParameterSource& params, const std::string& prefix,
                                const std::string& owner) {
  open_range = params.get(prefix + "open_range", open_range);
  min_width = params.get(prefix + "min_width", min_width);
  turn_rate = params.get(prefix + "turn_rate", turn_rate);
  min_turn_rate = params.get(prefix + "min_turn_rate", min_turn_rate);
  tolerance = params.get(prefix + "tolerance", tolerance);
  timeout = params.get(prefix + "timeout", timeout);
  geometry.track_width = params.get("track_width", geometry.track_width);
  geometry.sweep_radius = params.get("sweep_radius", geometry.sweep_radius);
  if (!(open_range > 0.0 && min_width >= 0.0 && turn_rate > 0.0 && min_turn_rate >= 0.0 &&
        min_turn_rate <= turn_rate && tolerance > 0.0 && timeout > 0.0 && geometry.track_width > 0.0))
    throw std::invalid_argument(owner + ": " + prefix +
                                "open_range, turn_rate, tolerance, timeout, track_width must be > 0 "
                                "and 0 <= min_turn_rate <= turn_rate");
}

Opening findLargestOpening(const rugbot_perception::LaserScan& scan, const LargestOpeningParams& p,
                           double exclude_centre, double exclude_half) {
  Opening best;
  const std::size_t n = scan.ranges.size();
  std::size_t run_start = 0;
  bool in_run = false;
  auto close_run = [&](std::size_t first, std::size_t last) {  // beams [first, last]
    const double a0 = scan.angle_min + scan.angle_increment * static_cast<double>(first);
    const double a1 = scan.angle_min + scan.angle_increment * static_cast<double>(last);
    const double width = 2.0 * p.open_range * std::sin(std::min(M_PI, a1 - a0) / 2.0);
    const double bearing = 0.5 * (a0 + a1);
    if (width < p.min_width) return;
    if (!best.found || width > best.width + 1e-9 ||
        (std::abs(width - best.width) <= 1e-9 && std::abs(bearing) < std::abs(best.bearing)))
      best = Opening{true, bearing, width};
  };
  for (std::size_t i = 0; i < n; ++i) {
    const double a = scan.angle_min + scan.angle_increment * static_cast<double>(i);
    const float d = scan.distance(i);
    const bool excluded = exclude_half > 0.0 && std::abs(normalizeAngle(a - exclude_centre)) < exclude_half;
    const bool open = !excluded && !std::isnan(d) && d >= p.open_range;
    if (open && !in_run) run_start = i, in_run = true;
    if (!open && in_run) close_run(run_start, i - 1), in_run = false;
  }
  if (in_run) close_run(run_start, n - 1);
  return best;
}

namespace {
/**
 * The turn rates a turn by the guard tries, `first` first. The guard checks a turn `horizon`
 * ahead: where the full rate would swing a corner into something, a slower rate checks a smaller
 * turn, and may still get it out.
 */
std::array<double, 3> guardedRates(double first, const LargestOpeningParams& p) {
  return {first, p.min_turn_rate, 0.5 * p.min_turn_rate};
}
}  // namespace

void OpeningTurn::begin(const BehaviourInput& in, const LargestOpeningParams& p, double exclude_centre,
                        double exclude_half) {
  opening_ = Opening{};
  direction_ = 0;
  have_target_ = in.pose != nullptr;
  started_ = in.time;
  if (!have_target_) return;
  if (in.front_scan) opening_ = findLargestOpening(*in.front_scan, p, exclude_centre, exclude_half);
  target_yaw_ = normalizeAngle(in.pose->yaw + (opening_.found ? opening_.bearing : M_PI));
}

Status OpeningTurn::step(const BehaviourInput& in, const LargestOpeningParams& p, TrackCommand* cmd) {
  *cmd = TrackCommand{};
  blocked_ = false;
  if (!have_target_ || !in.pose || in.time - started_ > p.timeout) return Status::kDeclined;
  if (direction_ != 0) {
    // What is left of the turn that way round; just past the target counts as there.
    double left = std::remainder(direction_ * (target_yaw_ - in.pose->yaw), 2.0 * M_PI);
    if (left < -p.tolerance) left += 2.0 * M_PI;
    if (left <= p.tolerance) return Status::kDeclined;
    for (double rate : guardedRates(std::clamp(2.0 * left, p.min_turn_rate, p.turn_rate), p)) {
      *cmd = p.geometry.command(0.0, direction_ * rate);
      if (rate > 0.0 && in.safe(*cmd)) return Status::kRunning;
    }
    *cmd = TrackCommand{};
    blocked_ = true;
    return Status::kDeclined;
  }
  if (turnTowards(p.geometry, *in.pose, target_yaw_, p.turn_rate, p.min_turn_rate, p.tolerance, cmd))
    return Status::kDeclined;
  if ((in.front_scan && !turnInPlaceClear(*in.front_scan, in.laser_mount, p.geometry.sweep_radius)) ||
      (in.safe && !in.safe(*cmd))) {
    *cmd = TrackCommand{};  // a corner would swing into something: leave it to the others
    blocked_ = true;
    return Status::kDeclined;
  }
  return Status::kRunning;
}

bool OpeningTurn::byGuard(const BehaviourInput& in, const LargestOpeningParams& p, int only) {
  direction_ = 0;
  if (!have_target_ || !in.pose || !in.safe) return false;
  const int shorter = normalizeAngle(target_yaw_ - in.pose->yaw) >= 0.0 ? 1 : -1;
  for (double rate : guardedRates(p.turn_rate, p))
    for (int d : {shorter, -shorter})
      if (rate > 0.0 && (only == 0 || d == only) && in.safe(p.geometry.command(0.0, d * rate))) {
        direction_ = d;
        started_ = in.time;  // its own timeout: the long way round takes longer
        return true;
      }
  return false;
}

Status LargestOpening::onStart(const BehaviourInput& in, TrackCommand* cmd) {
  turn_.begin(in, params_);
  return turn_.step(in, params_, cmd);
}

Status LargestOpening::onRunning(const BehaviourInput& in, TrackCommand* cmd) {
  return turn_.step(in, params_, cmd);
}

}  // namespace rugbot_autonomy

// SPDX-License-Identifier: BSD-3-Clause
#include "rugbot_autonomy/largest_opening.h"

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

void OpeningTurn::begin(const BehaviourInput& in, const LargestOpeningParams& p, double exclude_centre,
                        double exclude_half) {
  opening_ = Opening{};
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

Status LargestOpening::onStart(const BehaviourInput& in, TrackCommand* cmd) {
  turn_.begin(in, params_);
  return turn_.step(in, params_, cmd);
}

Status LargestOpening::onRunning(const BehaviourInput& in, TrackCommand* cmd) {
  return turn_.step(in, params_, cmd);
}

}  // namespace rugbot_autonomy

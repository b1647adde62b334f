// SPDX-License-Identifier: BSD-3-Clause
#include "rugbot_driver/track_drive.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace rugbot_driver {

void TrackDriveParams::validate() const {
  auto positive = [](double v, const char* name) {
    if (!(std::isfinite(v) && v > 0.0))
      throw std::invalid_argument(std::string(name) + " must be a positive number, got " +
                                  std::to_string(v));
  };
  positive(track_separation, "track_separation");
  positive(max_track_speed, "max_track_speed");
  if (!(std::isfinite(min_flipper) && std::isfinite(max_flipper) && min_flipper < max_flipper))
    throw std::invalid_argument("min_flipper must be below max_flipper");
}

TrackDrive::TrackDrive(const TrackDriveParams& params) : params_(params) { params_.validate(); }

TrackSpeeds TrackDrive::fromTwist(const BodyTwist& twist, double flipper) const {
  const double half = 0.5 * params_.track_separation * twist.angular;
  return TrackSpeeds{twist.linear - half, twist.linear + half, flipper};
}

BodyTwist TrackDrive::toTwist(const TrackSpeeds& speeds) const {
  return BodyTwist{0.5 * (speeds.left + speeds.right),
                   (speeds.right - speeds.left) / params_.track_separation};
}

namespace {
bool clampValue(double* v, double lo, double hi, double fallback) {
  if (!std::isfinite(*v)) {
    *v = fallback;
    return true;
  }
  const double c = std::min(std::max(*v, lo), hi);
  const bool changed = c != *v;
  *v = c;
  return changed;
}
}  // namespace

bool TrackDrive::clamp(TrackSpeeds* s, double current_flipper) const {
  const double vmax = params_.max_track_speed;
  bool changed = false;
  if (!std::isfinite(s->left) || !std::isfinite(s->right)) {
    // Whole: one track zeroed and the other driven is a pivot nobody asked for (issue 40).
    s->left = s->right = 0.0;
    changed = true;
  }
  changed |= clampValue(&s->left, -vmax, vmax, 0.0);
  changed |= clampValue(&s->right, -vmax, vmax, 0.0);
  const double keep = std::min(std::max(current_flipper, params_.min_flipper), params_.max_flipper);
  changed |= clampValue(&s->flipper, params_.min_flipper, params_.max_flipper, keep);
  return changed;
}

}  // namespace rugbot_driver

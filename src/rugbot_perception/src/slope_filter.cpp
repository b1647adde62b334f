// SPDX-License-Identifier: BSD-3-Clause
#include "rugbot_perception/slope_filter.h"

#include <cmath>
#include <stdexcept>

namespace rugbot_perception {

void SlopeParams::validate() const {
  if (!(std::isfinite(max_slope) && max_slope >= 0.0 && max_slope < 1.0))
    throw std::invalid_argument("slope max_slope must be in [0, 1) (a gradient; 0: off)");
  if (!(std::isfinite(flat) && flat > 0.0 && flat < 0.1))
    throw std::invalid_argument("slope flat must be in (0, 0.1) m");
}

SlopeFilter::SlopeFilter(const SlopeParams& params, const InclinedLaserParams& bands) : params_(params), bands_(bands) {
  params_.validate();
}

void SlopeFilter::Side::update(double travel, double height, double limit, const SlopeParams& p) {
  if (height <= p.flat) {
    flat_at = travel;
    seen_flat = true;
    slope = false;
    return;
  }
  // Once a jump made it a step or a drop, it stays one until the ground is flat again.
  const bool gradual = seen_flat && height <= p.max_slope * (travel - flat_at) + p.flat;
  slope = gradual && height <= limit;
  if (!gradual) seen_flat = false;
}

void SlopeFilter::apply(double travel, InclinedHazards* h) {
  if (params_.max_slope <= 0.0 || h->blind) {
    rise_ = fall_ = Side{};
    return;
  }
  rise_.update(travel, h->highest, bands_.obstacle_max, params_);
  fall_.update(travel, h->deepest, bands_.fall_max, params_);
  if (rise_.slope) {
    h->obstacle_front = h->obstacle_left = h->obstacle_right = 0.0;
    h->obstacle = false;
  }
  if (fall_.slope) {
    h->fall_front = h->fall_left = h->fall_right = 0.0;
    h->ditch = false;
  }
}

}  // namespace rugbot_perception

// SPDX-License-Identifier: BSD-3-Clause
#include "rugbot_victims/co2_monitor.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace rugbot_victims {

void Co2Params::validate() const {
  if (!(rise > 0.0 && full_evidence > rise)) throw std::invalid_argument("co2: need 0 < rise < full_evidence");
  if (!(background_rate >= 0.0)) throw std::invalid_argument("co2: background_rate must be >= 0");
  if (!(fresh_air > 0.0)) throw std::invalid_argument("co2: fresh_air must be > 0");
}

Co2Monitor::Co2Monitor(const Co2Params& params) : params_(params) { params_.validate(); }

double Co2Monitor::update(double ppm, double time) {
  if (!std::isfinite(ppm) || ppm < 0.0) return 0.0;
  if (!started_) {
    started_ = true;
    background_ = std::min(ppm, params_.fresh_air);
    last_time_ = time;
  }
  const double dt = std::max(0.0, time - last_time_);
  last_time_ = time;
  background_ = std::min(ppm, background_ + params_.background_rate * dt);
  const double above = ppm - background_;
  if (above < params_.rise) return 0.0;
  return std::min(1.0, above / params_.full_evidence);
}

}  // namespace rugbot_victims

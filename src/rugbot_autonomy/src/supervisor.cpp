// SPDX-License-Identifier: BSD-3-Clause
#include "rugbot_autonomy/supervisor.h"

#include <cmath>
#include <stdexcept>

namespace rugbot_autonomy {

Supervisor::Supervisor(double stale_timeout) : stale_timeout_(stale_timeout) {
  if (!(std::isfinite(stale_timeout) && stale_timeout > 0.0))
    throw std::invalid_argument("stale_timeout must be a positive number of seconds");
}

void Supervisor::sensorData(double now) { last_data_ = now; }

Supervisor::Mode Supervisor::update(double now) {
  const bool fresh = now - last_data_ <= stale_timeout_;
  if (mode_ == Mode::kRunning && !fresh) mode_ = Mode::kStale;
  else if (mode_ == Mode::kStale && fresh) mode_ = Mode::kRunning;
  return mode_;
}

}  // namespace rugbot_autonomy

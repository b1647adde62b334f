// SPDX-License-Identifier: BSD-3-Clause
#include "rugbot_driver/cube/tick_odometry.h"

namespace rugbot_driver {
namespace cube {

bool TickOdometry::update(const Odometry& m, BeltSpeeds* speeds) {
  const Odometry previous = last_;
  const bool started = started_;
  last_ = m;
  started_ = true;
  if (!started) return false;
  const double dt = static_cast<uint32_t>(m.clock_ms - previous.clock_ms) / 1000.0;
  if (dt <= 0.0 || dt > max_gap_) return false;
  const auto ticks = [](int32_t now, int32_t before) {
    return static_cast<int32_t>(static_cast<uint32_t>(now) - static_cast<uint32_t>(before));
  };
  speeds->left = ticks(m.left_ticks, previous.left_ticks) / kTicksPerMetre / dt;
  speeds->right = ticks(m.right_ticks, previous.right_ticks) / kTicksPerMetre / dt;
  speeds->dt = dt;
  return true;
}

}  // namespace cube
}  // namespace rugbot_driver

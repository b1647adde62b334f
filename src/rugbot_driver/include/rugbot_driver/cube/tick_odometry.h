// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <cstdint>

#include "rugbot_driver/cube/protocol.h"

namespace rugbot_driver {
namespace cube {

/** @brief Belt speeds [m/s] over one ODOMETRY interval. */
struct BeltSpeeds {
  double left = 0.0, right = 0.0;
  double dt = 0.0;  ///< [s] of the Cube's clock
};

/**
 * Belt speeds from consecutive ODOMETRY frames: tick and clock differences are taken modulo
 * 2^32, so both counters may wrap. A first frame, a clock that did not advance or a gap over
 * `max_gap` (a reconnect, a Cube reset) only restarts the differences.
 */
class TickOdometry {
 public:
  explicit TickOdometry(double max_gap = 1.0) : max_gap_(max_gap) {}
  /** @return true and the speeds when `m` closes an interval. */
  bool update(const Odometry& m, BeltSpeeds* speeds);
  void reset() { started_ = false; }

 private:
  double max_gap_;
  bool started_ = false;
  Odometry last_;
};

}  // namespace cube
}  // namespace rugbot_driver

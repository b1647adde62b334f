// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <limits>

namespace rugbot_perception {

struct StallParams {
  /// [s] a motor reported stalled for less than this is not MotorsStalling: a track's current
  /// peaks at its limit for a moment as a turn in place starts (static friction), which is no
  /// blockage; a motor controller's current limit trips after a while, too
  double min_stall_time = 0.3;
  void validate() const;
};

/**
 * MotorsStalling from the motors' stall reports: a motor counts as stalling once every report of
 * it has said so for at least `min_stall_time`. Each report's time is its own stamp, so a bag or
 * simulated time gives the same answer as a live robot.
 */
class StallMonitor {
 public:
  explicit StallMonitor(const StallParams& params = {});

  /** @brief A motor report at time t [s]: whether each motor is at its stall limit. */
  void add(double t, bool left, bool right, bool flipper);
  bool left() const { return left_.stalling(now_, p_.min_stall_time); }
  bool right() const { return right_.stalling(now_, p_.min_stall_time); }
  bool flipper() const { return flipper_.stalling(now_, p_.min_stall_time); }
  void reset();

 private:
  struct Motor {
    double since = std::numeric_limits<double>::quiet_NaN();  ///< first report of this stall; NaN: not stalled
    void update(double t, bool stalled);
    bool stalling(double now, double min_stall_time) const { return now - since >= min_stall_time; }
  };
  StallParams p_;
  double now_ = std::numeric_limits<double>::quiet_NaN();
  Motor left_, right_, flipper_;
};

}  // namespace rugbot_perception

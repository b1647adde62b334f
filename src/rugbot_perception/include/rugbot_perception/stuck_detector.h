// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <cstddef>
#include <deque>

namespace rugbot_perception {

/** @brief Paper Sec. III-D.1: sampling period Delta T_S (Table I), window N_w, thresholds. */
struct StuckParams {
  double sample_period = 0.5;   ///< Delta T_S [s]
  std::size_t window = 10;      ///< N_w samples: the robot has ~N_w Delta T_S to get free
  double min_translation = 0.05;  ///< [m] radial motion over the window below which it is stuck
  double min_rotation = 0.10;     ///< [rad] angular motion over the window below which it is stuck
  void validate() const;
};

/**
 * Sets Stuck when, over the last N_w odometry samples taken every Delta T_S, both the radial and
 * the angular distance between the newest and the oldest sample stay under their thresholds.
 * Only meaningful while the robot is commanded to move; the caller clears it otherwise.
 */
class StuckDetector {
 public:
  explicit StuckDetector(const StuckParams& params);

  /** @brief Feeds an odometry pose [m, m, rad] at time t [s]; samples every Delta T_S. */
  void addOdometry(double t, double x, double y, double yaw);
  /** @brief Whether the window is full and shows no motion. */
  bool stuck() const;
  void reset() { samples_.clear(); }

 private:
  struct Sample {
    double t, x, y, yaw;
  };
  StuckParams p_;
  std::deque<Sample> samples_;
};

}  // namespace rugbot_perception

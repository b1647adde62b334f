// SPDX-License-Identifier: BSD-3-Clause
#pragma once

namespace rugbot_victims {

struct Co2Params {
  double rise = 300.0;          ///< [ppm] above the background that counts as evidence
  double full_evidence = 1500.0;  ///< [ppm] above the background for confidence 1
  double background_rate = 5.0;   ///< [ppm/s] how fast the background may climb
  double fresh_air = 420.0;       ///< [ppm] the background to start from, unless the first reading is lower:
                                  ///< a robot that starts beside a victim must still see its plume
  void validate() const;
};

/**
 * CO2 as supporting evidence of a breathing person: a background that follows every fall at once
 * and climbs only slowly (so a victim's plume does not become the background while the robot
 * stands at it), and a confidence that grows with the rise above it.
 */
class Co2Monitor {
 public:
  explicit Co2Monitor(const Co2Params& params);
  /** @brief A reading [ppm] at `time` [s]; returns the confidence in [0, 1] (0: no evidence). */
  double update(double ppm, double time);
  double background() const { return background_; }

 private:
  Co2Params params_;
  bool started_ = false;
  double background_ = 0.0, last_time_ = 0.0;
};

}  // namespace rugbot_victims

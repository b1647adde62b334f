// SPDX-License-Identifier: BSD-3-Clause
#pragma once

namespace rugbot_perception {

/** @brief Roll and pitch limits [rad]: severity rises from 0 at warn to 1 at max. */
struct AttitudeParams {
  double roll_warn = 0.35;   ///< 20 deg
  double roll_max = 0.61;    ///< 35 deg
  double pitch_warn = 0.44;  ///< 25 deg
  double pitch_max = 0.70;   ///< 40 deg
  void validate() const;
};

/** @brief RollPitch severities: overall, and per direction the robot is leaning towards. */
struct AttitudeSeverity {
  bool set = false;
  double severity = 0.0;
  double front = 0.0, back = 0.0, left = 0.0, right = 0.0;
};

/** Rates the gyro's roll and pitch against the limits for the RollPitch flag. */
class AttitudeMonitor {
 public:
  explicit AttitudeMonitor(const AttitudeParams& params);
  /** @param roll positive = left side up (REP 103) [rad] @param pitch positive = nose down [rad] */
  AttitudeSeverity evaluate(double roll, double pitch) const;

 private:
  AttitudeParams p_;
};

}  // namespace rugbot_perception

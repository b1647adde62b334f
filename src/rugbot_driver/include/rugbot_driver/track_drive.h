// SPDX-License-Identifier: BSD-3-Clause
#pragma once

namespace rugbot_driver {

/** @brief Left and right track speeds [m/s] and the flipper angle [rad]. */
struct TrackSpeeds {
  double left = 0.0;
  double right = 0.0;
  double flipper = 0.0;
};

/** @brief Body velocity of a skid-steer base: forward [m/s] and yaw rate [rad/s]. */
struct BodyTwist {
  double linear = 0.0;
  double angular = 0.0;
};

/** @brief Limits of the tracked base. Defaults: the Rugbot (paper Table I, V_Fwd = 1.75 m/s). */
struct TrackDriveParams {
  double track_separation = 0.42;  ///< distance between the track centre lines [m]
  double max_track_speed = 1.75;   ///< |left|, |right| limit [m/s]
  double min_flipper = -1.57;      ///< flipper angle limits [rad]
  double max_flipper = 1.57;

  /** @brief Throws std::invalid_argument naming the first bad value. */
  void validate() const;
};

/** Converts between body twists and track speeds, and clamps commands to the base's limits. */
class TrackDrive {
 public:
  explicit TrackDrive(const TrackDriveParams& params);

  /** @brief Track speeds for a body twist (not clamped). */
  TrackSpeeds fromTwist(const BodyTwist& twist, double flipper = 0.0) const;
  /** @brief Body twist produced by the given track speeds. */
  BodyTwist toTwist(const TrackSpeeds& speeds) const;

  /**
   * @brief Clamps a command to safe values: a NaN or infinite speed on either track stops both
   * (never a pivot on the other), a NaN flipper angle keeps `current_flipper`, and values beyond
   * the limits are cut to the limit.
   * @return true if anything was changed (the caller warns, throttled).
   */
  bool clamp(TrackSpeeds* speeds, double current_flipper) const;

  const TrackDriveParams& params() const { return params_; }

 private:
  TrackDriveParams params_;
};

}  // namespace rugbot_driver

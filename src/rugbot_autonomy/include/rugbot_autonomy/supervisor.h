// SPDX-License-Identifier: BSD-3-Clause
#pragma once

namespace rugbot_autonomy {

/**
 * Who drives: the operator's start and stop, teleop taking over at once, and zero speed when
 * sensor data goes stale. Autonomy is stopped at launch and after teleop resumes only on start.
 */
class Supervisor {
 public:
  enum class Mode { kStopped, kRunning, kTeleop, kStale };

  /** @param stale_timeout [s] without sensor data before a running autonomy stands still */
  explicit Supervisor(double stale_timeout = 0.5);

  void start() { mode_ = Mode::kRunning; }
  void stop() { mode_ = Mode::kStopped; }
  void teleop() { mode_ = Mode::kTeleop; }
  /** @brief A fresh scan or Situation arrived at `now` [s]. */
  void sensorData(double now);
  /** @brief The mode for a cycle at `now` [s]: kRunning falls to kStale on old data and back. */
  Mode update(double now);
  Mode mode() const { return mode_; }

 private:
  double stale_timeout_;
  double last_data_ = -1e300;
  Mode mode_ = Mode::kStopped;
};

}  // namespace rugbot_autonomy

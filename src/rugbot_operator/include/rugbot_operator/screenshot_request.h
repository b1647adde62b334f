// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace rugbot_operator {

/** @brief What the screenshot logic sees of one rviz display. */
struct DisplayState {
  std::string name;
  bool enabled = true;
  bool ok = false;           ///< status level OK (no warning or error)
  std::string status_text;   ///< why not OK, for the error message
  std::string topic;         ///< the display's topic; empty for displays without one
  bool received = false;     ///< a message arrived on `topic` since the request
};

/**
 * Decides when a requested screenshot may be taken: once every awaited display reports OK
 * and, where it shows a topic, a message has arrived on it (many rviz displays stay OK
 * without data), and a few more frames have been rendered (so the data is on screen, not just received),
 * or fails at the deadline naming the displays that never got ready.
 */
class ScreenshotRequest {
 public:
  enum class Step { kWaiting, kCapture, kTimedOut };

  /**
   * @param wait_for display names that must be OK; empty = every enabled display
   * @param deadline time [s, any monotonic clock] after which the request fails
   * @param settle_frames frames to render after the displays became ready
   */
  ScreenshotRequest(std::vector<std::string> wait_for, double deadline, int settle_frames = 3);

  /** @brief Called once per rendered frame with the displays' states. */
  Step update(const std::vector<DisplayState>& displays, uint64_t frame, double now);

  /** @brief After kTimedOut: which displays were not ready and why. */
  const std::string& failure() const { return failure_; }

 private:
  std::vector<std::string> wait_for_;
  double deadline_;
  int settle_frames_;
  bool ready_ = false;
  uint64_t ready_frame_ = 0;
  std::string failure_;
};

}  // namespace rugbot_operator

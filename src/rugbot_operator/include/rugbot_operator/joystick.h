// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace rugbot_operator {

/** @brief What a joystick reports now: axes in [-1, 1] (up and left are negative, as the Linux
 * joystick API has them) and buttons pressed. */
struct JoystickState {
  std::vector<double> axes;
  std::vector<bool> buttons;
  double axis(std::size_t i) const { return i < axes.size() ? axes[i] : 0.0; }
  bool button(std::size_t i) const { return i < buttons.size() && buttons[i]; }
};

/**
 * A Linux joystick device (`/dev/input/jsN`, the kernel's joystick API: 8-byte js_event records)
 * read without blocking. `poll()` applies every event waiting, so the GUI can call it from a timer.
 * The device may be a FIFO that carries the same records (tests, recorded input).
 */
class JoystickDevice {
 public:
  JoystickDevice() = default;
  ~JoystickDevice();
  JoystickDevice(const JoystickDevice&) = delete;
  JoystickDevice& operator=(const JoystickDevice&) = delete;

  /** @brief Opens `path`; false with `error()` saying why (no such device, no permission). */
  bool open(const std::string& path);
  void close();
  bool isOpen() const { return fd_ >= 0; }
  /**
   * @brief Reads every waiting event. False when the device went away (unplugged, the writer of
   * a FIFO closed); the state is then zeroed, so a lost joystick never keeps the robot driving.
   */
  bool poll();
  const JoystickState& state() const { return state_; }
  const std::string& error() const { return error_; }

  /** @brief Applies one 8-byte js_event record (time, value, type, number) to `state`. */
  static void apply(const unsigned char record[8], JoystickState* state);

 private:
  int fd_ = -1;
  JoystickState state_;
  std::string error_;
  unsigned char partial_[8] = {};
  std::size_t have_ = 0;
};

}  // namespace rugbot_operator

// SPDX-License-Identifier: BSD-3-Clause
#include "rugbot_operator/joystick.h"

#include <fcntl.h>
#include <linux/joystick.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

namespace rugbot_operator {

JoystickDevice::~JoystickDevice() { close(); }

bool JoystickDevice::open(const std::string& path) {
  close();
  fd_ = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
  if (fd_ < 0) {
    error_ = path + ": " + std::strerror(errno);
    return false;
  }
  error_.clear();
  state_ = JoystickState{};
  have_ = 0;
  return true;
}

void JoystickDevice::close() {
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
  state_ = JoystickState{};
}

void JoystickDevice::apply(const unsigned char record[8], JoystickState* state) {
  js_event e;
  static_assert(sizeof(e) == 8, "the kernel's js_event is 8 bytes");
  std::memcpy(&e, record, sizeof(e));
  const unsigned type = e.type & ~JS_EVENT_INIT;  // the initial state arrives flagged INIT
  if (type == JS_EVENT_AXIS) {
    if (state->axes.size() <= e.number) state->axes.resize(e.number + 1u, 0.0);
    state->axes[e.number] = e.value / 32767.0;
  } else if (type == JS_EVENT_BUTTON) {
    if (state->buttons.size() <= e.number) state->buttons.resize(e.number + 1u, false);
    state->buttons[e.number] = e.value != 0;
  }
}

bool JoystickDevice::poll() {
  if (fd_ < 0) return false;
  while (true) {
    const ssize_t n = ::read(fd_, partial_ + have_, sizeof(partial_) - have_);
    if (n > 0) {
      have_ += static_cast<std::size_t>(n);
      if (have_ == sizeof(partial_)) {
        apply(partial_, &state_);
        have_ = 0;
      }
      continue;
    }
    if (n < 0 && (errno == EAGAIN || errno == EINTR)) return true;
    // 0: end of file (a FIFO's writer closed); < 0: the device went away (ENODEV).
    error_ = n == 0 ? "the joystick closed" : std::string("the joystick: ") + std::strerror(errno);
    close();
    return false;
  }
}

}  // namespace rugbot_operator

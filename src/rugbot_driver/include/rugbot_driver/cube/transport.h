// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>

namespace rugbot_driver {
namespace cube {

/** @brief The line went away (device unplugged, emulator gone): close and reopen. */
struct PortLost : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/** A byte stream to the Cube; the driver and the emulator see only this. */
class Transport {
 public:
  virtual ~Transport() = default;
  /** @brief Up to `size` bytes, waiting at most `timeout_ms`; 0 on timeout. Throws PortLost. */
  virtual std::size_t read(uint8_t* data, std::size_t size, int timeout_ms) = 0;
  /** @brief All of `size` bytes or PortLost. */
  virtual void write(const uint8_t* data, std::size_t size) = 0;
};

}  // namespace cube
}  // namespace rugbot_driver

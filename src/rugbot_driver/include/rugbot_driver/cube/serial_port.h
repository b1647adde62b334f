// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <string>
#include <vector>

#include "rugbot_driver/cube/transport.h"

namespace rugbot_driver {
namespace cube {

/** A termios serial line in raw 8N1 without flow control (a USB adapter, or a pty in tests). */
class SerialPort : public Transport {
 public:
  /** @brief Opens `path` at `baud`; std::invalid_argument for a baud termios has no speed for,
   *  std::runtime_error (with the OS's reason) when the device cannot be opened. */
  SerialPort(const std::string& path, int baud);
  ~SerialPort() override;
  SerialPort(const SerialPort&) = delete;
  SerialPort& operator=(const SerialPort&) = delete;

  std::size_t read(uint8_t* data, std::size_t size, int timeout_ms) override;
  void write(const uint8_t* data, std::size_t size) override;

  /** @brief The speeds this class accepts. */
  static const std::vector<int>& supportedBauds();

 private:
  std::string path_;
  int fd_ = -1;
};

}  // namespace cube
}  // namespace rugbot_driver

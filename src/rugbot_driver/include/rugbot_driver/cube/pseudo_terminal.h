// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <string>

#include "rugbot_driver/cube/transport.h"

namespace rugbot_driver {
namespace cube {

/**
 * The master side of a new pseudo-terminal: what the firmware emulator speaks through. The
 * driver opens slavePath() as if it were the Cube's serial adapter. Closing the master makes
 * the driver's reads fail as an unplugged adapter would.
 */
class PseudoTerminal : public Transport {
 public:
  PseudoTerminal();  ///< throws std::runtime_error with the OS's reason
  ~PseudoTerminal() override;
  PseudoTerminal(const PseudoTerminal&) = delete;
  PseudoTerminal& operator=(const PseudoTerminal&) = delete;

  const std::string& slavePath() const { return slave_path_; }
  /** @brief Makes `path` a symbolic link to the slave (replacing an old one), removed with this
   *  object, so the driver's `port` can stay the same across restarts. Throws with the reason. */
  void link(const std::string& path);
  std::size_t read(uint8_t* data, std::size_t size, int timeout_ms) override;
  void write(const uint8_t* data, std::size_t size) override;

 private:
  int fd_ = -1;
  std::string slave_path_, link_;
};

}  // namespace cube
}  // namespace rugbot_driver

// SPDX-License-Identifier: BSD-3-Clause
// The termios serial port over a real pseudo-terminal.
#include <gtest/gtest.h>

#include <chrono>
#include <memory>
#include <vector>

#include "rugbot_driver/cube/frame_decoder.h"
#include "rugbot_driver/cube/pseudo_terminal.h"
#include "rugbot_driver/cube/serial_port.h"

namespace rugbot_driver {
namespace cube {
namespace {

/** Reads from `t` until `want` bytes arrived or 2 s passed. */
std::vector<uint8_t> readSome(Transport& t, std::size_t want) {
  std::vector<uint8_t> got;
  uint8_t buf[256];
  const auto end = std::chrono::steady_clock::now() + std::chrono::seconds(2);
  while (got.size() < want && std::chrono::steady_clock::now() < end) {
    const std::size_t n = t.read(buf, sizeof(buf), 50);
    got.insert(got.end(), buf, buf + n);
  }
  return got;
}

TEST(SerialPort, FramesCrossAPtyBothWaysUntranslated) {
  PseudoTerminal pty;
  SerialPort port(pty.slavePath(), 115200);
  // Bytes a cooked tty would translate or swallow: CR, LF, XON, XOFF, ^C, 0xFF.
  std::vector<uint8_t> bytes = {0x0D, 0x0A, 0x11, 0x13, 0x03, 0xFF, 0x00};
  const auto frame = encode(Odometry{1, 0x0D0A1113, -1, 0x0303}, 0x0D);
  bytes.insert(bytes.end(), frame.begin(), frame.end());
  pty.write(bytes.data(), bytes.size());
  EXPECT_EQ(readSome(port, bytes.size()), bytes);
  port.write(frame.data(), frame.size());
  EXPECT_EQ(readSome(pty, frame.size()), frame);
}

TEST(SerialPort, RefusesBadBaudAndMissingDevicesClearly) {
  PseudoTerminal pty;
  try {
    SerialPort port(pty.slavePath(), 12345);
    FAIL() << "baud 12345 accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("115200"), std::string::npos) << e.what();
  }
  try {
    SerialPort port("/dev/rugbot-no-such-cube", 115200);
    FAIL() << "a missing device opened";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("/dev/rugbot-no-such-cube"), std::string::npos) << e.what();
  }
}

TEST(SerialPort, ClosedOtherEndIsPortLost) {
  auto pty = std::make_unique<PseudoTerminal>();
  SerialPort port(pty->slavePath(), 115200);
  pty.reset();  // the emulator exits, the adapter is unplugged
  uint8_t buf[16];
  EXPECT_THROW(
      {
        for (int i = 0; i < 20; ++i) port.read(buf, sizeof(buf), 50);
      },
      PortLost);
}

}  // namespace
}  // namespace cube
}  // namespace rugbot_driver

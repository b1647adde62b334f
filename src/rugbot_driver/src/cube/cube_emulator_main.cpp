// SPDX-License-Identifier: BSD-3-Clause
// cube_emulator: the Cube's firmware on a pseudo-terminal, with ideal motors (acceleration
// limits, braking, a current model) and the firmware's own 0.5 s deadman. The driver opens the
// pty's slave, or the symbolic link given with --link, as if it were the serial adapter.
//
//   cube_emulator [--link PATH] [--events]
//
// --events prints "stopped T" (T: CLOCK_MONOTONIC seconds) each time the belts come to rest
// after moving, and "moving T" when they start, for tests that time the deadman end to end.
#include <chrono>
#include <csignal>
#include <cstdio>
#include <string>

#include "rugbot_driver/cube/firmware.h"
#include "rugbot_driver/cube/pseudo_terminal.h"

using namespace rugbot_driver::cube;

namespace {
volatile std::sig_atomic_t g_stop = 0;
void onSignal(int) { g_stop = 1; }

double monotonic() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}
}  // namespace

int main(int argc, char** argv) {
  std::string link;
  bool events = false;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--link" && i + 1 < argc) {
      link = argv[++i];
    } else if (a == "--events") {
      events = true;
    } else {
      std::fprintf(stderr, "usage: cube_emulator [--link PATH] [--events]\n");
      return 2;
    }
  }
  std::signal(SIGINT, onSignal);
  std::signal(SIGTERM, onSignal);
  try {
    PseudoTerminal pty;
    if (!link.empty()) pty.link(link);
    IdealMotors motors;
    CubeFirmware firmware(motors, FirmwareParams());
    std::printf("cube_emulator: firmware on %s%s%s\n", pty.slavePath().c_str(), link.empty() ? "" : ", linked from ",
                link.c_str());
    std::fflush(stdout);
    const double start = monotonic();
    double last = start;
    bool moving = false;
    uint8_t buffer[512];
    while (!g_stop) {
      const std::size_t n = pty.read(buffer, sizeof(buffer), 5);
      if (n > 0) firmware.receive(buffer, n);
      const double now = monotonic();
      motors.step(now - last);
      last = now;
      firmware.tick(now - start);
      const std::vector<uint8_t> out = firmware.takeOutput();
      if (!out.empty()) pty.write(out.data(), out.size());
      const bool moving_now = motors.leftSpeed() != 0.0 || motors.rightSpeed() != 0.0;
      if (events && moving_now != moving) {
        std::printf("%s %.6f\n", moving_now ? "moving" : "stopped", now);
        std::fflush(stdout);
      }
      moving = moving_now;
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "cube_emulator: %s\n", e.what());
    return 1;
  }
  return 0;
}

// SPDX-License-Identifier: BSD-3-Clause
// The host's CubeLink against the firmware emulator over a real pseudo-terminal, on the steady
// clock: commands come back as odometry, the deadman stops the base, a lost Cube is reported and
// reopened without a stale speed.
#include <gtest/gtest.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <memory>
#include <mutex>
#include <thread>

#include "rugbot_driver/cube/cube_link.h"
#include "rugbot_driver/cube/firmware.h"
#include "rugbot_driver/cube/pseudo_terminal.h"
#include "rugbot_driver/cube/serial_port.h"
#include "rugbot_driver/cube/tick_odometry.h"

namespace rugbot_driver {
namespace cube {
namespace {

using Clock = std::chrono::steady_clock;
double since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

/** cube_emulator's loop on a thread, with the pty reachable through a symbolic link. */
class Emulator {
 public:
  explicit Emulator(const std::string& link) : firmware_(motors_, FirmwareParams()) {
    pty_.link(link);
    thread_ = std::thread([this] { loop(); });
  }
  ~Emulator() {
    running_ = false;
    thread_.join();
  }
  /** When the belts last came to rest after moving (steady clock), and whether they ever moved. */
  bool stoppedAt(Clock::time_point* t) {
    std::lock_guard<std::mutex> lock(mutex_);
    *t = stopped_;
    return moved_ && !moving_;
  }
  bool everMoved() {
    std::lock_guard<std::mutex> lock(mutex_);
    return moved_;
  }

 private:
  void loop() {
    const auto start = Clock::now();
    auto last = start;
    uint8_t buf[512];
    while (running_) {
      const std::size_t n = pty_.read(buf, sizeof(buf), 2);
      if (n) firmware_.receive(buf, n);
      const auto now = Clock::now();
      motors_.step(std::chrono::duration<double>(now - last).count());
      last = now;
      firmware_.tick(std::chrono::duration<double>(now - start).count());
      const auto out = firmware_.takeOutput();
      if (!out.empty()) pty_.write(out.data(), out.size());
      std::lock_guard<std::mutex> lock(mutex_);
      const bool moving = motors_.leftSpeed() != 0.0 || motors_.rightSpeed() != 0.0;
      if (moving) moved_ = true;
      if (moving_ && !moving) stopped_ = now;
      moving_ = moving;
    }
  }

  PseudoTerminal pty_;
  IdealMotors motors_;
  CubeFirmware firmware_;
  std::atomic<bool> running_{true};
  std::mutex mutex_;
  bool moving_ = false, moved_ = false;
  Clock::time_point stopped_;
  std::thread thread_;
};

/** A CubeLink on `link`, recording belt speeds and link changes. */
struct Host {
  explicit Host(const std::string& link) {
    CubeLink::Callbacks cb;
    cb.odometry = [this](const Odometry& m) {
      BeltSpeeds v;
      std::lock_guard<std::mutex> lock(mutex);
      if (ticks.update(m, &v)) speeds = v;
    };
    cb.link = [this](bool up, const std::string&) {
      std::lock_guard<std::mutex> lock(mutex);
      (up ? ups : downs)++;
      ticks.reset();
    };
    CubeLinkParams p;
    p.backoff_max = 0.2;
    cube = std::make_unique<CubeLink>(p, [link] { return std::make_unique<SerialPort>(link, 115200); }, cb);
  }
  template <class F>
  bool waitFor(F condition, double seconds) {
    const auto start = Clock::now();
    while (since(start) < seconds) {
      {
        std::lock_guard<std::mutex> lock(mutex);
        if (condition()) return true;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(2));
    }
    return false;
  }
  std::mutex mutex;
  TickOdometry ticks;
  BeltSpeeds speeds;
  int ups = 0, downs = 0;
  std::unique_ptr<CubeLink> cube;
};

std::string linkPath(const char* name) { return ::testing::TempDir() + "rugbot_" + name + "_" + std::to_string(::getpid()); }

TEST(CubeLink, CommandedSpeedsComeBackAsOdometry) {
  const std::string link = linkPath("cube_odom");
  Emulator emulator(link);
  Host host(link);
  ASSERT_TRUE(host.waitFor([&] { return host.ups == 1; }, 2.0)) << "never connected";
  const auto start = Clock::now();
  bool reached = false;
  while (!reached && since(start) < 3.0) {
    host.cube->command(TrackSpeeds{0.4, -0.2, 0.0});
    reached = host.waitFor([&] { return std::abs(host.speeds.left - 0.4) < 0.01 && std::abs(host.speeds.right + 0.2) < 0.01; }, 0.05);
  }
  EXPECT_TRUE(reached) << "odometry " << host.speeds.left << ", " << host.speeds.right << " m/s";
  EXPECT_EQ(host.cube->stats().decoder.bad_crc, 0u);
}

TEST(CubeLink, DeadmanStopsTheBaseHalfASecondAfterTheLastCommand) {
  const std::string link = linkPath("cube_deadman");
  Emulator emulator(link);
  Host host(link);
  ASSERT_TRUE(host.waitFor([&] { return host.ups == 1; }, 2.0));
  for (int i = 0; i < 30; ++i) {  // 0.3 s of commands, as a teleop would send them
    host.cube->command(TrackSpeeds{0.3, 0.3, 0.0});
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  const auto last_command = Clock::now();
  host.cube->command(TrackSpeeds{0.3, 0.3, 0.0});
  ASSERT_TRUE(emulator.everMoved());
  Clock::time_point stopped;
  ASSERT_TRUE(host.waitFor([&] { return emulator.stoppedAt(&stopped); }, 2.0)) << "the base never stopped";
  const double delay = std::chrono::duration<double>(stopped - last_command).count();
  EXPECT_GT(delay, 0.49) << "stopped before the deadman";
  EXPECT_LT(delay, 0.52) << "the base was still moving " << delay << " s after the last command";
}

TEST(CubeLink, LostCubeIsReportedAndReopenedWithoutAStaleSpeed) {
  const std::string link = linkPath("cube_lost");
  Host host(link);  // no Cube yet: the link keeps trying
  ASSERT_TRUE(host.waitFor([&] { return host.downs >= 1; }, 1.0)) << "a missing port is not reported";
  auto count = [&host](const int& field) {
    std::lock_guard<std::mutex> lock(host.mutex);
    return field;
  };
  for (int round = 0; round < 5; ++round) {
    int ups = count(host.ups);
    auto emulator = std::make_unique<Emulator>(link);
    ASSERT_TRUE(host.waitFor([&] { return host.ups > ups; }, 2.0)) << "round " << round << ": not reopened";
    // A moving command, then the Cube goes away while it is still fresh.
    const auto start = Clock::now();
    bool moving = false;
    while (!moving && since(start) < 2.0) {
      host.cube->command(TrackSpeeds{0.3, 0.3, 0.0});
      moving = host.waitFor([&] { return std::abs(host.speeds.left - 0.3) < 0.02; }, 0.05);
    }
    ASSERT_TRUE(moving) << "round " << round;
    int downs = count(host.downs);
    const auto killed = Clock::now();
    emulator.reset();
    ASSERT_TRUE(host.waitFor([&] { return host.downs > downs; }, 1.0)) << "round " << round << ": loss not reported within 1 s";
    EXPECT_LT(since(killed), 1.0);
    // The Cube comes back at once, well within the old command's deadman: it must not get that speed.
    ups = count(host.ups);
    emulator = std::make_unique<Emulator>(link);
    ASSERT_TRUE(host.waitFor([&] { return host.ups > ups; }, 2.0)) << "round " << round << ": not reopened";
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
    EXPECT_FALSE(emulator->everMoved()) << "round " << round << ": a stale speed was sent on reconnect";
    downs = count(host.downs);
    emulator.reset();
    ASSERT_TRUE(host.waitFor([&] { return host.downs > downs; }, 1.0));
  }
}

}  // namespace
}  // namespace cube
}  // namespace rugbot_driver

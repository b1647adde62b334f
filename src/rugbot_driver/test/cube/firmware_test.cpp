// SPDX-License-Identifier: BSD-3-Clause
// The Cube firmware as specified: commands, its own deadman, refusals and reports.
#include <gtest/gtest.h>

#include <vector>

#include "rugbot_driver/cube/firmware.h"
#include "rugbot_driver/cube/tick_odometry.h"

namespace rugbot_driver {
namespace cube {
namespace {

struct Bench {
  IdealMotors motors;
  CubeFirmware firmware{motors, FirmwareParams()};
  std::vector<Frame> replies;
  FrameDecoder decoder{[this](const Frame& f) { replies.push_back(f); }};
  Encoder host;
  double t = 0.0;

  void send(const Message& m) {
    const auto bytes = host(m);
    firmware.receive(bytes.data(), bytes.size());
  }
  /** Runs the firmware and motors for `seconds` at 200 Hz and decodes what it said. */
  void run(double seconds) {
    for (const double end = t + seconds; t < end - 1e-9;) {
      t += 0.005;
      motors.step(0.005);
      firmware.tick(t);
    }
    const auto out = firmware.takeOutput();
    decoder.feed(out.data(), out.size());
  }
  template <class M>
  std::vector<M> all() const {
    std::vector<M> v;
    for (const Frame& f : replies)
      if (const auto* m = std::get_if<M>(&f.message)) v.push_back(*m);
    return v;
  }
};

TEST(CubeFirmware, DrivesWithAccelerationLimitsAndReportsAtItsRates) {
  Bench b;
  b.send(SetTracks{500, -500});
  b.run(0.1);
  EXPECT_NEAR(b.motors.leftSpeed(), 0.2, 1e-9);  // 2 m/s^2 for 0.1 s
  EXPECT_NEAR(b.motors.rightSpeed(), -0.2, 1e-9);
  b.send(SetTracks{500, -500});
  b.run(0.4);
  EXPECT_DOUBLE_EQ(b.motors.leftSpeed(), 0.5);
  const auto odometry = b.all<Odometry>();
  const auto status = b.all<Status>();
  EXPECT_NEAR(odometry.size(), 25u, 1u);  // 50 Hz over 0.5 s
  EXPECT_NEAR(status.size(), 5u, 1u);     // 10 Hz
  // Travel: 0.5 * 2 * 0.25^2 while accelerating, then 0.5 m/s for 0.25 s.
  EXPECT_NEAR(odometry.back().left_ticks / kTicksPerMetre, 0.0625 + 0.125, 0.006);
  EXPECT_LT(odometry.back().right_ticks, 0);
  EXPECT_GT(status.front().left_ma, 400);  // the current of accelerating
}

TEST(CubeFirmware, StopsByItselfHalfASecondAfterTheLastSetTracks) {
  Bench b;
  b.send(SetTracks{300, 300});
  b.run(0.49);
  EXPECT_FALSE(b.firmware.deadmanStopped());
  EXPECT_GT(b.motors.leftSpeed(), 0.29);
  b.run(0.02);
  EXPECT_TRUE(b.firmware.deadmanStopped());
  b.run(0.01);  // braking at 100 m/s^2: 0.3 m/s in 3 ms
  EXPECT_DOUBLE_EQ(b.motors.leftSpeed(), 0.0);
  b.run(0.1);
  EXPECT_TRUE(b.all<Status>().back().flags & status_flags::kDeadmanStopped);
}

TEST(CubeFirmware, RefusesWhatItCannotDoAndEchoesHeartbeats) {
  Bench b;
  b.send(SetTracks{2500, 0});   // beyond 2 m/s
  b.send(SetFlipper{2000});     // beyond 1.571 rad
  b.send(Heartbeat{77});
  std::vector<uint8_t> corrupt = b.host(SetTracks{100, 100});
  corrupt[7] ^= 0x10;
  b.firmware.receive(corrupt.data(), corrupt.size());
  b.firmware.setEmergencyStop(true);
  b.send(SetTracks{100, 100});
  b.run(0.05);
  const auto errors = b.all<ErrorReply>();
  ASSERT_EQ(errors.size(), 4u);
  EXPECT_EQ(errors[0].code, ErrorCode::kOutOfRange);
  EXPECT_EQ(errors[0].type, static_cast<uint8_t>(Type::kSetTracks));
  EXPECT_EQ(errors[0].sequence, 0);
  EXPECT_EQ(errors[1].code, ErrorCode::kOutOfRange);
  EXPECT_EQ(errors[2].code, ErrorCode::kBadCrc);
  EXPECT_EQ(errors[3].code, ErrorCode::kEmergencyStop);
  EXPECT_EQ(b.all<Heartbeat>().at(0).clock_ms, 77u);
  EXPECT_DOUBLE_EQ(b.motors.leftSpeed(), 0.0) << "nothing refused may move the base";
  EXPECT_TRUE(b.all<Status>().back().flags & status_flags::kEmergencyStop);
}

TEST(TickOdometry, SpeedsAcrossCounterWraps) {
  TickOdometry t;
  BeltSpeeds v;
  EXPECT_FALSE(t.update(Odometry{0xFFFFFFF0u, 2147483000, -2147483000, 0}, &v));  // first: no interval
  ASSERT_TRUE(t.update(Odometry{0x00000004u, -2147483296, 2147483296, 0}, &v));   // both wrap
  EXPECT_NEAR(v.dt, 0.020, 1e-12);
  EXPECT_NEAR(v.left, 1000 / kTicksPerMetre / 0.020, 1e-9);   // +1000 ticks
  EXPECT_NEAR(v.right, -1000 / kTicksPerMetre / 0.020, 1e-9);
  EXPECT_FALSE(t.update(Odometry{0x00000004u + 5000, 0, 0, 0}, &v)) << "a 5 s gap restarts";
}

}  // namespace
}  // namespace cube
}  // namespace rugbot_driver

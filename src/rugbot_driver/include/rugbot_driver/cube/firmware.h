// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <cstdint>
#include <vector>

#include "rugbot_driver/cube/frame_decoder.h"
#include "rugbot_driver/cube/protocol.h"
#include "rugbot_driver/track_drive.h"

namespace rugbot_driver {
namespace cube {

/** @brief What the Cube's motor controllers measure. */
struct MotorReadings {
  double left_travel = 0.0, right_travel = 0.0;  ///< belt travel since power-up [m] (the encoders)
  double flipper = 0.0;                          ///< [rad]
  double left_current = 0.0, right_current = 0.0, flipper_current = 0.0;  ///< [A]
  bool left_stalled = false, right_stalled = false, flipper_stalled = false;
  double battery_voltage = 24.0;  ///< [V]
};

/** The motors behind the firmware: ideal ones in the emulator, the Bullet robot in HIL mode. */
class Motors {
 public:
  virtual ~Motors() = default;
  /** @brief New targets: belt speeds [m/s], flipper angle [rad]. */
  virtual void drive(const TrackSpeeds& target) = 0;
  virtual MotorReadings read() const = 0;
};

/** Motors with acceleration limits and a simple current model, integrated by step(). */
class IdealMotors : public Motors {
 public:
  struct Params {
    double acceleration = 2.0;   ///< [m/s^2] belt acceleration limit
    double braking = 100.0;      ///< [m/s^2] when slowing down (the controller shorts the motor)
    double flipper_speed = 1.0;  ///< [rad/s]
    double idle_current = 0.4;   ///< [A]
    double amps_per_newton = 0.04;
    double mass = 35.0;          ///< [kg] the robot the belts accelerate
  };
  IdealMotors() : IdealMotors(Params()) {}
  explicit IdealMotors(const Params& params) : params_(params) {}
  void drive(const TrackSpeeds& target) override { target_ = target; }
  MotorReadings read() const override { return readings_; }
  void step(double dt);
  double leftSpeed() const { return left_; }
  double rightSpeed() const { return right_; }

 private:
  Params params_;
  TrackSpeeds target_;
  double left_ = 0.0, right_ = 0.0;
  MotorReadings readings_;
};

struct FirmwareParams {
  double odometry_rate = 50.0;  ///< [Hz]
  double status_rate = 10.0;    ///< [Hz]
  double deadman = 0.5;         ///< [s] after the last SET_TRACKS the motors stop
  double max_speed = 2.0;       ///< [m/s] a faster SET_TRACKS is refused (ERROR out of range)
  double max_flipper = 1.571;   ///< [rad]
};

/**
 * The Cube's firmware as this project specifies it (docs/cube_protocol.md): executes SET_TRACKS
 * and SET_FLIPPER, answers bad frames and values with ERROR, echoes HEARTBEAT, reports ODOMETRY
 * and STATUS at their rates, and stops the motors itself `deadman` after the last SET_TRACKS.
 * Time comes from the caller (steady clock in the emulator, sim time in HIL mode).
 */
class CubeFirmware {
 public:
  CubeFirmware(Motors& motors, const FirmwareParams& params);

  /** @brief Bytes from the host. */
  void receive(const uint8_t* data, std::size_t size);
  /** @brief Advances to `now` [s]: deadman, periodic reports. */
  void tick(double now);
  /** @brief Bytes for the host since the last call. */
  std::vector<uint8_t> takeOutput();

  bool deadmanStopped() const { return deadman_stopped_; }
  void setEmergencyStop(bool pressed) { emergency_stop_ = pressed; }
  const DecoderCounters& counters() const { return decoder_.counters(); }

 private:
  void handle(const Frame& frame);
  void emit(const Message& m);
  void reportRejections();

  Motors& motors_;
  FirmwareParams params_;
  FrameDecoder decoder_;
  Encoder encoder_;
  std::vector<uint8_t> output_;
  DecoderCounters reported_;  // rejections already answered with ERROR
  TrackSpeeds target_;
  double now_ = 0.0, last_tracks_ = -1e9, next_odometry_ = 0.0, next_status_ = 0.0;
  bool deadman_stopped_ = true, emergency_stop_ = false;
  ErrorCode last_error_ = ErrorCode::kNone;
};

}  // namespace cube
}  // namespace rugbot_driver

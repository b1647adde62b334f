// SPDX-License-Identifier: BSD-3-Clause
#include "rugbot_driver/cube/firmware.h"

#include <algorithm>
#include <cmath>

namespace rugbot_driver {
namespace cube {

void IdealMotors::step(double dt) {
  const auto approach = [&](double v, double target) {
    const bool slowing = std::abs(target) < std::abs(v) || target * v < 0.0;
    const double dv = (slowing ? params_.braking : params_.acceleration) * dt;
    return v + std::clamp(target - v, -dv, dv);
  };
  const double left = approach(left_, target_.left), right = approach(right_, target_.right);
  // Current: idle plus the force that accelerates half the robot's mass on each side.
  const auto current = [&](double before, double after) {
    return params_.idle_current + params_.amps_per_newton * 0.5 * params_.mass * std::abs(after - before) / std::max(dt, 1e-6);
  };
  readings_.left_current = current(left_, left);
  readings_.right_current = current(right_, right);
  readings_.left_travel += 0.5 * (left_ + left) * dt;
  readings_.right_travel += 0.5 * (right_ + right) * dt;
  left_ = left;
  right_ = right;
  const double df = std::clamp(target_.flipper - readings_.flipper, -params_.flipper_speed * dt, params_.flipper_speed * dt);
  readings_.flipper += df;
  readings_.flipper_current = params_.idle_current * (std::abs(df) > 0.0 ? 2.0 : 0.5);
}

CubeFirmware::CubeFirmware(Motors& motors, const FirmwareParams& params)
    : motors_(motors), params_(params), decoder_([this](const Frame& f) { handle(f); }) {}

void CubeFirmware::emit(const Message& m) {
  const auto frame = encoder_(m);
  output_.insert(output_.end(), frame.begin(), frame.end());
}

void CubeFirmware::receive(const uint8_t* data, std::size_t size) {
  decoder_.feed(data, size);
  reportRejections();
}

void CubeFirmware::reportRejections() {
  const DecoderCounters& c = decoder_.counters();
  // The sequence of a rejected frame is unknown: the ERROR carries 0 for type and sequence.
  for (; reported_.bad_crc < c.bad_crc; ++reported_.bad_crc) emit(ErrorReply{ErrorCode::kBadCrc, 0, 0});
  for (; reported_.bad_length < c.bad_length; ++reported_.bad_length) emit(ErrorReply{ErrorCode::kBadLength, 0, 0});
  for (; reported_.unknown_type < c.unknown_type; ++reported_.unknown_type)
    emit(ErrorReply{ErrorCode::kUnknownType, 0, 0});
}

void CubeFirmware::handle(const Frame& frame) {
  const uint8_t type = static_cast<uint8_t>(typeOf(frame.message));
  if (const auto* t = std::get_if<SetTracks>(&frame.message)) {
    const double left = t->left_mm_s / 1000.0, right = t->right_mm_s / 1000.0;
    if (std::abs(left) > params_.max_speed || std::abs(right) > params_.max_speed) {
      last_error_ = ErrorCode::kOutOfRange;
      emit(ErrorReply{last_error_, type, frame.sequence});
      return;
    }
    if (emergency_stop_ && (left != 0.0 || right != 0.0)) {
      last_error_ = ErrorCode::kEmergencyStop;
      emit(ErrorReply{last_error_, type, frame.sequence});
      return;
    }
    target_.left = left;
    target_.right = right;
    last_tracks_ = now_;
    deadman_stopped_ = false;
    motors_.drive(target_);
  } else if (const auto* f = std::get_if<SetFlipper>(&frame.message)) {
    const double angle = f->angle_mrad / 1000.0;
    if (std::abs(angle) > params_.max_flipper) {
      last_error_ = ErrorCode::kOutOfRange;
      emit(ErrorReply{last_error_, type, frame.sequence});
      return;
    }
    target_.flipper = angle;
    motors_.drive(target_);
  } else if (const auto* h = std::get_if<Heartbeat>(&frame.message)) {
    emit(*h);
  }
  // ODOMETRY, STATUS and ERROR are the Cube's own messages: a host sending them is ignored.
}

void CubeFirmware::tick(double now) {
  now_ = now;
  if (!deadman_stopped_ && now - last_tracks_ > params_.deadman) {
    deadman_stopped_ = true;
    target_.left = target_.right = 0.0;
    motors_.drive(target_);
  }
  if (emergency_stop_ && (target_.left != 0.0 || target_.right != 0.0)) {
    target_.left = target_.right = 0.0;
    motors_.drive(target_);
  }
  const uint32_t clock_ms = static_cast<uint32_t>(static_cast<int64_t>(std::llround(now * 1000.0)));
  const MotorReadings r = motors_.read();
  if (now >= next_odometry_) {
    next_odometry_ = std::max(next_odometry_ + 1.0 / params_.odometry_rate, now);
    const auto ticks = [](double metres) {
      return static_cast<int32_t>(static_cast<uint32_t>(static_cast<int64_t>(std::llround(metres * kTicksPerMetre))));
    };
    emit(Odometry{clock_ms, ticks(r.left_travel), ticks(r.right_travel),
                  static_cast<int16_t>(std::lround(r.flipper * 1000.0))});
  }
  if (now >= next_status_) {
    next_status_ = std::max(next_status_ + 1.0 / params_.status_rate, now);
    const auto ma = [](double amps) { return static_cast<uint16_t>(std::clamp(amps * 1000.0, 0.0, 65535.0)); };
    uint8_t flags = 0;
    if (emergency_stop_) flags |= status_flags::kEmergencyStop;
    if (r.left_stalled) flags |= status_flags::kLeftStalled;
    if (r.right_stalled) flags |= status_flags::kRightStalled;
    if (r.flipper_stalled) flags |= status_flags::kFlipperStalled;
    if (deadman_stopped_) flags |= status_flags::kDeadmanStopped;
    emit(Status{ma(r.left_current), ma(r.right_current), ma(r.flipper_current),
                static_cast<uint16_t>(std::clamp(r.battery_voltage * 1000.0, 0.0, 65535.0)), flags, last_error_});
  }
}

std::vector<uint8_t> CubeFirmware::takeOutput() {
  std::vector<uint8_t> out;
  out.swap(output_);
  return out;
}

}  // namespace cube
}  // namespace rugbot_driver

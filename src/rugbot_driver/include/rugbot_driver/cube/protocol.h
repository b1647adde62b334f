// SPDX-License-Identifier: BSD-3-Clause
// The CubeSystem serial protocol, version 1 (docs/cube_protocol.md): messages and the encoder.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <variant>
#include <vector>

namespace rugbot_driver {
namespace cube {

constexpr uint8_t kStart1 = 0xAA, kStart2 = 0x55, kVersion = 1;
constexpr std::size_t kHeaderSize = 6;     ///< start, start, version, type, sequence, length
constexpr std::size_t kCrcSize = 2;
constexpr std::size_t kMaxPayload = 64;    ///< the largest length a header may declare
constexpr std::size_t kMaxFrame = kHeaderSize + kMaxPayload + kCrcSize;
constexpr double kTicksPerMetre = 10000.0;  ///< belt ticks are 0.1 mm

enum class Type : uint8_t {
  kSetTracks = 0x01,
  kSetFlipper = 0x02,
  kHeartbeat = 0x03,
  kOdometry = 0x10,
  kStatus = 0x11,
  kError = 0x7F,
};

enum class ErrorCode : uint8_t { kNone = 0, kBadCrc, kBadLength, kUnknownType, kOutOfRange, kEmergencyStop };

/** STATUS flag bits. */
namespace status_flags {
constexpr uint8_t kEmergencyStop = 1 << 0, kLeftStalled = 1 << 1, kRightStalled = 1 << 2,
                  kFlipperStalled = 1 << 3, kDeadmanStopped = 1 << 4;
}

struct SetTracks {
  int16_t left_mm_s = 0, right_mm_s = 0;
  bool operator==(const SetTracks& o) const { return left_mm_s == o.left_mm_s && right_mm_s == o.right_mm_s; }
};
struct SetFlipper {
  int16_t angle_mrad = 0;
  bool operator==(const SetFlipper& o) const { return angle_mrad == o.angle_mrad; }
};
struct Heartbeat {
  uint32_t clock_ms = 0;
  bool operator==(const Heartbeat& o) const { return clock_ms == o.clock_ms; }
};
struct Odometry {
  uint32_t clock_ms = 0;
  int32_t left_ticks = 0, right_ticks = 0;
  int16_t flipper_mrad = 0;
  bool operator==(const Odometry& o) const {
    return clock_ms == o.clock_ms && left_ticks == o.left_ticks && right_ticks == o.right_ticks &&
           flipper_mrad == o.flipper_mrad;
  }
};
struct Status {
  uint16_t left_ma = 0, right_ma = 0, flipper_ma = 0, battery_mv = 0;
  uint8_t flags = 0;
  ErrorCode error = ErrorCode::kNone;
  bool operator==(const Status& o) const {
    return left_ma == o.left_ma && right_ma == o.right_ma && flipper_ma == o.flipper_ma &&
           battery_mv == o.battery_mv && flags == o.flags && error == o.error;
  }
};
struct ErrorReply {
  ErrorCode code = ErrorCode::kNone;
  uint8_t type = 0, sequence = 0;  ///< of the frame it answers
  bool operator==(const ErrorReply& o) const { return code == o.code && type == o.type && sequence == o.sequence; }
};

using Message = std::variant<SetTracks, SetFlipper, Heartbeat, Odometry, Status, ErrorReply>;

/** @brief One decoded frame. */
struct Frame {
  uint8_t sequence = 0;
  Message message;
  bool operator==(const Frame& o) const { return sequence == o.sequence && message == o.message; }
};

/** @brief The type byte of a message. */
Type typeOf(const Message& message);
/** @brief The fixed payload length of a type, or -1 for a type version 1 does not know. */
int payloadLength(uint8_t type);
/** @brief CRC-16/CCITT-FALSE (poly 0x1021, init 0xFFFF), as the frames carry it. */
uint16_t crc16(const uint8_t* data, std::size_t size);

/** @brief The whole frame of a message, ready for the line. */
std::vector<uint8_t> encode(const Message& message, uint8_t sequence);

/** @brief The message of a frame's type and payload; false when the payload does not fit the type. */
bool decodePayload(uint8_t type, const uint8_t* payload, std::size_t size, Message* message);

/** @brief Sequence numbers for one sender. */
class Encoder {
 public:
  std::vector<uint8_t> operator()(const Message& message) { return encode(message, sequence_++); }

 private:
  uint8_t sequence_ = 0;
};

}  // namespace cube
}  // namespace rugbot_driver

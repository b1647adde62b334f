// SPDX-License-Identifier: BSD-3-Clause
#include "rugbot_driver/cube/protocol.h"

#include <boost/crc.hpp>

namespace rugbot_driver {
namespace cube {
namespace {

/** Little-endian writer into a frame's payload. */
struct Writer {
  std::vector<uint8_t>* out;
  void u8(uint8_t v) { out->push_back(v); }
  void u16(uint16_t v) {
    u8(static_cast<uint8_t>(v));
    u8(static_cast<uint8_t>(v >> 8));
  }
  void u32(uint32_t v) {
    u16(static_cast<uint16_t>(v));
    u16(static_cast<uint16_t>(v >> 16));
  }
  void i16(int16_t v) { u16(static_cast<uint16_t>(v)); }
  void i32(int32_t v) { u32(static_cast<uint32_t>(v)); }
};

/** Little-endian reader of a payload whose size has been checked. */
struct Reader {
  const uint8_t* p;
  uint8_t u8() { return *p++; }
  uint16_t u16() {
    const uint16_t lo = u8();
    return static_cast<uint16_t>(lo | (u8() << 8));
  }
  uint32_t u32() {
    const uint32_t lo = u16();
    return lo | (static_cast<uint32_t>(u16()) << 16);
  }
  int16_t i16() { return static_cast<int16_t>(u16()); }
  int32_t i32() { return static_cast<int32_t>(u32()); }
};

struct PayloadWriter {
  Writer w;
  void operator()(const SetTracks& m) {
    w.i16(m.left_mm_s);
    w.i16(m.right_mm_s);
  }
  void operator()(const SetFlipper& m) { w.i16(m.angle_mrad); }
  void operator()(const Heartbeat& m) { w.u32(m.clock_ms); }
  void operator()(const Odometry& m) {
    w.u32(m.clock_ms);
    w.i32(m.left_ticks);
    w.i32(m.right_ticks);
    w.i16(m.flipper_mrad);
  }
  void operator()(const Status& m) {
    w.u16(m.left_ma);
    w.u16(m.right_ma);
    w.u16(m.flipper_ma);
    w.u16(m.battery_mv);
    w.u8(m.flags);
    w.u8(static_cast<uint8_t>(m.error));
  }
  void operator()(const ErrorReply& m) {
    w.u8(static_cast<uint8_t>(m.code));
    w.u8(m.type);
    w.u8(m.sequence);
  }
};

struct TypeOf {
  Type operator()(const SetTracks&) const { return Type::kSetTracks; }
  Type operator()(const SetFlipper&) const { return Type::kSetFlipper; }
  Type operator()(const Heartbeat&) const { return Type::kHeartbeat; }
  Type operator()(const Odometry&) const { return Type::kOdometry; }
  Type operator()(const Status&) const { return Type::kStatus; }
  Type operator()(const ErrorReply&) const { return Type::kError; }
};

}  // namespace

Type typeOf(const Message& message) { return std::visit(TypeOf{}, message); }

int payloadLength(uint8_t type) {
  switch (static_cast<Type>(type)) {
    case Type::kSetTracks: return 4;
    case Type::kSetFlipper: return 2;
    case Type::kHeartbeat: return 4;
    case Type::kOdometry: return 14;
    case Type::kStatus: return 10;
    case Type::kError: return 3;
  }
  return -1;
}

uint16_t crc16(const uint8_t* data, std::size_t size) {
  boost::crc_ccitt_type crc;  // CRC-16/CCITT-FALSE: 0x1021, init 0xFFFF, not reflected
  crc.process_bytes(data, size);
  return static_cast<uint16_t>(crc.checksum());
}

std::vector<uint8_t> encode(const Message& message, uint8_t sequence) {
  std::vector<uint8_t> frame = {kStart1, kStart2, kVersion, static_cast<uint8_t>(typeOf(message)), sequence, 0};
  frame.reserve(kMaxFrame);
  std::visit(PayloadWriter{Writer{&frame}}, message);
  frame[5] = static_cast<uint8_t>(frame.size() - kHeaderSize);
  const uint16_t crc = crc16(frame.data() + 2, frame.size() - 2);
  Writer{&frame}.u16(crc);
  return frame;
}

bool decodePayload(uint8_t type, const uint8_t* payload, std::size_t size, Message* message) {
  if (payloadLength(type) != static_cast<int>(size)) return false;
  Reader r{payload};
  switch (static_cast<Type>(type)) {
    case Type::kSetTracks: {
      SetTracks m;
      m.left_mm_s = r.i16();
      m.right_mm_s = r.i16();
      *message = m;
      return true;
    }
    case Type::kSetFlipper:
      *message = SetFlipper{r.i16()};
      return true;
    case Type::kHeartbeat:
      *message = Heartbeat{r.u32()};
      return true;
    case Type::kOdometry: {
      Odometry m;
      m.clock_ms = r.u32();
      m.left_ticks = r.i32();
      m.right_ticks = r.i32();
      m.flipper_mrad = r.i16();
      *message = m;
      return true;
    }
    case Type::kStatus: {
      Status m;
      m.left_ma = r.u16();
      m.right_ma = r.u16();
      m.flipper_ma = r.u16();
      m.battery_mv = r.u16();
      m.flags = r.u8();
      m.error = static_cast<ErrorCode>(r.u8());
      *message = m;
      return true;
    }
    case Type::kError: {
      ErrorReply m;
      m.code = static_cast<ErrorCode>(r.u8());
      m.type = r.u8();
      m.sequence = r.u8();
      *message = m;
      return true;
    }
  }
  return false;
}

}  // namespace cube
}  // namespace rugbot_driver

// SPDX-License-Identifier: BSD-3-Clause
// The Cube codec: round trips, the documented example, any split, bit errors, garbage.
#include <gtest/gtest.h>

#include <random>
#include <vector>

#include "rugbot_driver/cube/frame_decoder.h"
#include "rugbot_driver/cube/protocol.h"

namespace rugbot_driver {
namespace cube {
namespace {

std::vector<Message> everyType() {
  return {SetTracks{250, -250},
          SetFlipper{-1571},
          Heartbeat{0xDEADBEEF},
          Odometry{123456, -2000000000, 2000000000, 1571},
          Status{5800, 120, 0, 24100, status_flags::kLeftStalled | status_flags::kEmergencyStop, ErrorCode::kOutOfRange},
          ErrorReply{ErrorCode::kBadCrc, 0x01, 200}};
}

Message randomMessage(std::mt19937* rng) {
  std::uniform_int_distribution<int> i16(-32768, 32767);
  std::uniform_int_distribution<uint32_t> u32;
  switch ((*rng)() % 6) {
    case 0: return SetTracks{static_cast<int16_t>(i16(*rng)), static_cast<int16_t>(i16(*rng))};
    case 1: return SetFlipper{static_cast<int16_t>(i16(*rng))};
    case 2: return Heartbeat{u32(*rng)};
    case 3: return Odometry{u32(*rng), static_cast<int32_t>(u32(*rng)), static_cast<int32_t>(u32(*rng)), static_cast<int16_t>(i16(*rng))};
    case 4: return Status{static_cast<uint16_t>(u32(*rng)), static_cast<uint16_t>(u32(*rng)), static_cast<uint16_t>(u32(*rng)),
                          static_cast<uint16_t>(u32(*rng)), static_cast<uint8_t>(u32(*rng)), ErrorCode::kNone};
    default: return ErrorReply{ErrorCode::kUnknownType, static_cast<uint8_t>(u32(*rng)), static_cast<uint8_t>(u32(*rng))};
  }
}

/** Decodes `bytes` fed in one call. */
std::vector<Frame> decodeAll(const std::vector<uint8_t>& bytes, DecoderCounters* counters = nullptr) {
  std::vector<Frame> out;
  FrameDecoder d([&](const Frame& f) { out.push_back(f); });
  d.feed(bytes.data(), bytes.size());
  if (counters) *counters = d.counters();
  return out;
}

TEST(CubeProtocol, WorkedExampleOfTheDocs) {
  const std::vector<uint8_t> expected = {0xAA, 0x55, 0x01, 0x01, 0x07, 0x04, 0xFA, 0x00, 0x06, 0xFF, 0x7B, 0xCC};
  EXPECT_EQ(encode(SetTracks{250, -250}, 7), expected);
  const uint8_t check[] = {'1', '2', '3', '4', '5', '6', '7', '8', '9'};
  EXPECT_EQ(crc16(check, sizeof(check)), 0x29B1);  // the CRC-16/CCITT-FALSE check value
}

TEST(CubeProtocol, EveryMessageTypeRoundTrips) {
  uint8_t seq = 250;
  for (const Message& m : everyType()) {
    const std::vector<uint8_t> frame = encode(m, seq);
    EXPECT_EQ(frame.size(), kHeaderSize + payloadLength(frame[3]) + kCrcSize);
    const auto frames = decodeAll(frame);
    ASSERT_EQ(frames.size(), 1u) << "type " << int(frame[3]);
    EXPECT_EQ(frames[0], (Frame{seq, m})) << "type " << int(frame[3]);
    ++seq;
  }
}

TEST(CubeProtocol, FramesSplitAtEveryOffsetOrMergedDecode) {
  std::vector<uint8_t> stream;
  std::vector<Frame> sent;
  Encoder encoder;
  for (int round = 0; round < 3; ++round)
    for (const Message& m : everyType()) {
      const auto f = encoder(m);
      sent.push_back(Frame{f[4], m});
      stream.insert(stream.end(), f.begin(), f.end());
    }
  EXPECT_EQ(decodeAll(stream), sent) << "all frames in one read";
  for (std::size_t cut = 1; cut < stream.size(); ++cut) {
    std::vector<Frame> got;
    FrameDecoder d([&](const Frame& f) { got.push_back(f); });
    d.feed(stream.data(), cut);
    d.feed(stream.data() + cut, stream.size() - cut);
    ASSERT_EQ(got, sent) << "split at byte " << cut;
  }
  std::vector<Frame> got;
  FrameDecoder bytewise([&](const Frame& f) { got.push_back(f); });
  for (uint8_t b : stream) bytewise.feed(&b, 1);
  EXPECT_EQ(got, sent) << "one byte at a time";
}

TEST(CubeProtocol, OneToThreeFlippedBitsAreNeverAccepted) {
  std::mt19937 rng(4);
  int accepted = 0;
  uint64_t rejected_crc = 0, rejected_length = 0;
  for (int i = 0; i < 1000000; ++i) {
    std::vector<uint8_t> frame = encode(randomMessage(&rng), static_cast<uint8_t>(i));
    const int flips = 1 + static_cast<int>(rng() % 3);
    std::vector<int> bits;
    while (static_cast<int>(bits.size()) < flips) {
      const int bit = static_cast<int>(rng() % (frame.size() * 8));
      if (std::find(bits.begin(), bits.end(), bit) == bits.end()) bits.push_back(bit);
    }
    for (int bit : bits) frame[bit / 8] ^= static_cast<uint8_t>(1u << (bit % 8));
    frame.resize(frame.size() + kMaxFrame, 0);  // the line goes on: nothing waits for more bytes
    DecoderCounters c;
    accepted += static_cast<int>(decodeAll(frame, &c).size());
    rejected_crc += c.bad_crc;
    rejected_length += c.bad_length;
    ASSERT_GT(c.bad_crc + c.bad_length + c.bad_version + c.unknown_type + c.skipped_bytes, 0u) << "frame " << i;
  }
  EXPECT_EQ(accepted, 0);
  // Flips in the start bytes make the frame unfindable, in version or length a bad header; the
  // rest (about half) reach the CRC.
  EXPECT_GT(rejected_crc, 400000u);
  EXPECT_GT(rejected_length, 50000u);
}

TEST(CubeProtocol, GarbageBetweenFramesLosesNoFrame) {
  std::mt19937 rng(9);
  for (int trial = 0; trial < 2000; ++trial) {
    std::vector<uint8_t> stream;
    std::vector<Frame> sent;
    const int n = 20;
    for (int i = 0; i < n; ++i) {
      const Message m = randomMessage(&rng);
      const auto f = encode(m, static_cast<uint8_t>(i));
      sent.push_back(Frame{static_cast<uint8_t>(i), m});
      if (rng() % 3 == 0) {  // garbage between frames, sometimes with start bytes in it
        const int len = 1 + static_cast<int>(rng() % 30);
        for (int k = 0; k < len; ++k) stream.push_back(rng() % 4 == 0 ? (k % 2 ? kStart2 : kStart1) : static_cast<uint8_t>(rng()));
      }
      stream.insert(stream.end(), f.begin(), f.end());
    }
    stream.resize(stream.size() + kMaxFrame, 0);  // the line goes on after the last frame
    // A false header in the garbage holds the decoder for at most one frame's length; then its
    // CRC fails and the search resumes inside it, so no real frame is lost.
    ASSERT_EQ(decodeAll(stream), sent) << "trial " << trial;
  }
}

TEST(CubeProtocol, GarbageInsideAFrameLosesOnlyThatFrame) {
  std::mt19937 rng(11);
  int lost_total = 0;
  for (int trial = 0; trial < 5000; ++trial) {
    std::vector<std::vector<uint8_t>> frames;
    std::vector<Frame> sent;
    for (int i = 0; i < 5; ++i) {
      const Message m = randomMessage(&rng);
      frames.push_back(encode(m, static_cast<uint8_t>(i)));
      sent.push_back(Frame{static_cast<uint8_t>(i), m});
    }
    // Overwrite a run of bytes inside frame 2 only.
    auto& f = frames[2];
    const std::size_t at = rng() % f.size();
    const std::size_t len = 1 + rng() % (f.size() - at);
    for (std::size_t k = at; k < at + len; ++k) f[k] = static_cast<uint8_t>(rng());
    std::vector<uint8_t> stream;
    for (const auto& x : frames) stream.insert(stream.end(), x.begin(), x.end());
    stream.resize(stream.size() + kMaxFrame, 0);
    const auto got = decodeAll(stream);
    std::vector<Frame> expected = {sent[0], sent[1], sent[3], sent[4]};
    // Every frame but the damaged one arrives (the damaged one may, if garbage left it intact).
    std::vector<Frame> without_damaged;
    for (const Frame& g : got)
      if (!(g.sequence == 2)) without_damaged.push_back(g);
    ASSERT_EQ(without_damaged, expected) << "trial " << trial;
    lost_total += got.size() == 4;
  }
  EXPECT_GT(lost_total, 4500);
}

TEST(CubeProtocol, RejectionsAreCounted) {
  auto frame = encode(Heartbeat{1}, 0);
  auto bad_crc = frame;
  bad_crc.back() ^= 0x01;
  auto bad_version = frame;
  bad_version[2] = 2;
  auto bad_length = frame;
  bad_length[5] = 65;
  std::vector<uint8_t> unknown = {kStart1, kStart2, kVersion, 0x42, 0, 1, 0x99};
  const uint16_t crc = crc16(unknown.data() + 2, unknown.size() - 2);
  unknown.push_back(static_cast<uint8_t>(crc));
  unknown.push_back(static_cast<uint8_t>(crc >> 8));
  std::vector<uint8_t> stream;
  for (const auto* f : {&bad_crc, &bad_version, &bad_length, &unknown, &frame}) stream.insert(stream.end(), f->begin(), f->end());
  DecoderCounters c;
  const auto got = decodeAll(stream, &c);
  ASSERT_EQ(got.size(), 1u);
  EXPECT_EQ(got[0].message, Message(Heartbeat{1}));
  EXPECT_EQ(c.frames, 1u);
  EXPECT_EQ(c.bad_crc, 1u);
  EXPECT_EQ(c.bad_version, 1u);
  EXPECT_EQ(c.bad_length, 1u);
  EXPECT_EQ(c.unknown_type, 1u);
}

TEST(CubeProtocol, EndlessGarbageNeverGrowsTheDecoder) {
  std::mt19937 rng(3);
  FrameDecoder d(nullptr);
  std::vector<uint8_t> junk(4096);
  for (int i = 0; i < 256; ++i) {
    for (auto& b : junk) b = static_cast<uint8_t>(rng());
    d.feed(junk.data(), junk.size());
  }
  EXPECT_GT(d.counters().skipped_bytes, 1000000u);
  static_assert(sizeof(FrameDecoder) < 256, "the decoder's state is one fixed frame buffer");
  const auto f = encode(SetFlipper{5}, 1);
  int got = 0;
  FrameDecoder after([&](const Frame&) { ++got; });
  after.feed(junk.data(), junk.size());
  after.feed(f.data(), f.size());
  EXPECT_EQ(got, 1) << "a frame right after garbage is found";
}

}  // namespace
}  // namespace cube
}  // namespace rugbot_driver

// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <functional>

#include "rugbot_driver/cube/protocol.h"

namespace rugbot_driver {
namespace cube {

/** @brief What the decoder has seen, for diagnostics. */
struct DecoderCounters {
  uint64_t frames = 0;         ///< accepted
  uint64_t bad_crc = 0;
  uint64_t bad_length = 0;     ///< over 64, or not the type's fixed length
  uint64_t bad_version = 0;
  uint64_t unknown_type = 0;
  uint64_t skipped_bytes = 0;  ///< bytes dropped while looking for a start
};

/**
 * Incremental decoder of the Cube's frames: feed it bytes in any split, it calls back once per
 * valid frame. A rejected frame is counted and the search resumes at the byte after its start,
 * so garbage loses at most the frame it overlaps. Its buffer is fixed (one maximal frame): it
 * never allocates, whatever arrives.
 */
class FrameDecoder {
 public:
  using Callback = std::function<void(const Frame&)>;
  explicit FrameDecoder(Callback callback) : callback_(std::move(callback)) {}

  void feed(const uint8_t* data, std::size_t size);
  const DecoderCounters& counters() const { return counters_; }

 private:
  /** Tries to take one frame from the front of the buffer; false when more bytes are needed. */
  bool step();
  void drop(std::size_t n);

  Callback callback_;
  std::array<uint8_t, kMaxFrame> buffer_{};
  std::size_t size_ = 0;
  DecoderCounters counters_;
};

}  // namespace cube
}  // namespace rugbot_driver

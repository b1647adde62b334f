// SPDX-License-Identifier: BSD-3-Clause
#include "rugbot_driver/cube/frame_decoder.h"

#include <algorithm>
#include <cstring>

namespace rugbot_driver {
namespace cube {

void FrameDecoder::feed(const uint8_t* data, std::size_t size) {
  while (size > 0) {
    const std::size_t n = std::min(size, buffer_.size() - size_);
    std::memcpy(buffer_.data() + size_, data, n);
    size_ += n;
    data += n;
    size -= n;
    while (step()) {
    }
  }
}

void FrameDecoder::drop(std::size_t n) {
  std::memmove(buffer_.data(), buffer_.data() + n, size_ - n);
  size_ -= n;
}

bool FrameDecoder::step() {
  // Find a start: AA 55 (a lone AA at the end may be the first half of one).
  std::size_t start = 0;
  while (start < size_ && !(buffer_[start] == kStart1 && (start + 1 == size_ || buffer_[start + 1] == kStart2)))
    ++start;
  if (start > 0) {
    counters_.skipped_bytes += start;
    drop(start);
  }
  if (size_ < kHeaderSize) return false;
  const uint8_t version = buffer_[2], type = buffer_[3], length = buffer_[5];
  // The header is judged before waiting for the payload, so a corrupt length cannot make the
  // decoder swallow the frames after it.
  auto reject = [&](uint64_t* counter) {
    ++*counter;
    counters_.skipped_bytes += 1;
    drop(1);  // search again from the byte after this frame's AA
    return true;
  };
  if (version != kVersion) return reject(&counters_.bad_version);
  const int expected = payloadLength(type);
  if (length > kMaxPayload || (expected >= 0 && length != expected)) return reject(&counters_.bad_length);
  const std::size_t frame_size = kHeaderSize + length + kCrcSize;
  if (size_ < frame_size) return false;
  const uint16_t crc = static_cast<uint16_t>(buffer_[kHeaderSize + length] | (buffer_[kHeaderSize + length + 1] << 8));
  if (crc != crc16(buffer_.data() + 2, kHeaderSize - 2 + length)) return reject(&counters_.bad_crc);
  if (expected < 0) {
    // A well-formed frame of a type this version does not know: skip it whole.
    ++counters_.unknown_type;
    drop(frame_size);
    return true;
  }
  Frame frame;
  frame.sequence = buffer_[4];
  decodePayload(type, buffer_.data() + kHeaderSize, length, &frame.message);
  drop(frame_size);
  ++counters_.frames;
  if (callback_) callback_(frame);
  return true;
}

}  // namespace cube
}  // namespace rugbot_driver

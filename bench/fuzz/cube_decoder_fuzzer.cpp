// SPDX-License-Identifier: BSD-3-Clause
// libFuzzer target for the Cube frame decoder. Besides crashes, leaks and hangs (ASan and
// libFuzzer's own checks) it traps on wrong answers: every accepted frame must be in the input
// byte for byte, and the frames must not depend on how the bytes were split.
#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <vector>

#include "rugbot_driver/cube/frame_decoder.h"
#include "rugbot_driver/cube/protocol.h"

using namespace rugbot_driver::cube;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  std::vector<Frame> whole, pieces;
  FrameDecoder a([&](const Frame& f) { whole.push_back(f); });
  a.feed(data, size);
  // Split in pieces whose sizes come from the input itself.
  FrameDecoder b([&](const Frame& f) { pieces.push_back(f); });
  for (size_t i = 0; i < size;) {
    const size_t n = std::min<size_t>(size - i, 1 + data[i] % 23);
    b.feed(data + i, n);
    i += n;
  }
  if (whole != pieces) std::abort();
  const auto* end = data + size;
  for (const Frame& f : whole) {
    const std::vector<uint8_t> bytes = encode(f.message, f.sequence);
    if (std::search(data, end, bytes.begin(), bytes.end()) == end) std::abort();
  }
  if (a.counters().frames != whole.size()) std::abort();
  return 0;
}

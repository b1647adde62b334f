// SPDX-License-Identifier: BSD-3-Clause
#include "rugbot_driver/cube/cube_link.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace rugbot_driver {
namespace cube {
namespace {

int16_t toMilli(double v, double limit) {
  return static_cast<int16_t>(std::lround(std::clamp(std::isfinite(v) ? v : 0.0, -limit, limit) * 1000.0));
}

DecoderCounters operator+(const DecoderCounters& a, const DecoderCounters& b) {
  DecoderCounters c;
  c.frames = a.frames + b.frames;
  c.bad_crc = a.bad_crc + b.bad_crc;
  c.bad_length = a.bad_length + b.bad_length;
  c.bad_version = a.bad_version + b.bad_version;
  c.unknown_type = a.unknown_type + b.unknown_type;
  c.skipped_bytes = a.skipped_bytes + b.skipped_bytes;
  return c;
}

}  // namespace

void CubeLinkParams::validate() const {
  if (!(send_rate > 0.0 && send_rate <= 200.0)) throw std::invalid_argument("send_rate must be in (0, 200] Hz");
  if (!(deadman > 0.0)) throw std::invalid_argument("deadman must be > 0 s");
  if (!(silence_timeout > 0.0)) throw std::invalid_argument("silence_timeout must be > 0 s");
  if (!(backoff_min > 0.0 && backoff_max >= backoff_min))
    throw std::invalid_argument("need 0 < backoff_min <= backoff_max");
}

CubeLink::CubeLink(const CubeLinkParams& params, Opener open, Callbacks callbacks)
    : params_(params), open_(std::move(open)), callbacks_(std::move(callbacks)) {
  params_.validate();
  thread_ = std::thread([this] { run(); });
}

CubeLink::~CubeLink() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    running_ = false;
  }
  wake_.notify_all();
  thread_.join();
}

void CubeLink::command(const TrackSpeeds& speeds) {
  std::lock_guard<std::mutex> lock(mutex_);
  command_ = speeds;
  command_time_ = Clock::now();
}

LinkStats CubeLink::stats() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return stats_;
}

void CubeLink::setConnected(bool connected, const std::string& why) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    const bool changed = stats_.connected != connected || (!connected && stats_.last_error != why);
    stats_.connected = connected;
    if (connected) {
      ++stats_.connects;
      command_ = TrackSpeeds{0.0, 0.0, command_.flipper};  // nothing from before the loss
      command_time_ = Clock::time_point();
    } else {
      stats_.last_error = why;
    }
    if (!changed) return;
  }
  if (callbacks_.link) callbacks_.link(connected, why);
}

void CubeLink::run() {
  double backoff = params_.backoff_min;
  while (running_) {
    std::unique_ptr<Transport> port;
    try {
      port = open_();
    } catch (const std::exception& e) {
      setConnected(false, e.what());
    }
    if (port) {
      setConnected(true, "");
      backoff = params_.backoff_min;
      std::string why;
      try {
        serve(*port);
      } catch (const PortLost& e) {
        why = e.what();
      }
      if (!running_) break;
      {
        std::lock_guard<std::mutex> lock(mutex_);
        ++stats_.losses;
      }
      setConnected(false, why);
      port.reset();
    }
    // Wait before reopening; the destructor cuts the wait short.
    std::unique_lock<std::mutex> lock(mutex_);
    wake_.wait_for(lock, std::chrono::duration<double>(backoff), [this] { return !running_; });
    backoff = std::min(params_.backoff_max, 2.0 * backoff);
  }
}

void CubeLink::send(Transport& port, const Message& m) {
  const std::vector<uint8_t> frame = encoder_(m);
  port.write(frame.data(), frame.size());
  std::lock_guard<std::mutex> lock(mutex_);
  ++stats_.frames_sent;
}

void CubeLink::serve(Transport& port) {
  FrameDecoder decoder([this](const Frame& f) {
    if (const auto* o = std::get_if<Odometry>(&f.message)) {
      if (callbacks_.odometry) callbacks_.odometry(*o);
    } else if (const auto* s = std::get_if<Status>(&f.message)) {
      if (callbacks_.status) callbacks_.status(*s);
    } else if (const auto* e = std::get_if<ErrorReply>(&f.message)) {
      if (callbacks_.error) callbacks_.error(*e);
    }
  });
  // Whatever ends this connection, its counters join the earlier ones.
  struct Keep {
    DecoderCounters& total;
    const FrameDecoder& decoder;
    ~Keep() { total = total + decoder.counters(); }
  } keep{earlier_, decoder};
  exchange(port, decoder);
  send(port, SetTracks{0, 0});  // stopping: leave the base standing, not on the Cube's deadman
}

void CubeLink::exchange(Transport& port, FrameDecoder& decoder) {
  const auto seconds = [](double s) {
    return std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(s));
  };
  const auto period = seconds(1.0 / params_.send_rate), silence = seconds(params_.silence_timeout),
             deadman = seconds(params_.deadman);
  auto next_send = Clock::now(), last_frame = Clock::now();
  auto expiry = Clock::time_point::max();  // when the moving command last sent turns stale
  uint64_t frames_seen = 0;
  uint8_t buffer[512];
  while (running_) {
    const auto now = Clock::now();
    // The zero of the deadman goes out the moment the command expires, not at the next period.
    if (now >= next_send || now >= expiry) {
      TrackSpeeds cmd;
      Clock::time_point stamp;
      {
        std::lock_guard<std::mutex> lock(mutex_);
        cmd = command_;
        stamp = command_time_;
      }
      if (now - stamp >= deadman) cmd.left = cmd.right = 0.0;  // the host's deadman
      const SetTracks tracks{toMilli(cmd.left, 2.0), toMilli(cmd.right, 2.0)};
      send(port, tracks);
      send(port, SetFlipper{toMilli(cmd.flipper, 1.571)});
      expiry = (tracks.left_mm_s != 0 || tracks.right_mm_s != 0) ? stamp + deadman : Clock::time_point::max();
      if (now >= next_send) next_send = std::max(next_send + period, now);  // no burst after a stall
    }
    const auto until = std::min(next_send, expiry);
    const auto wait = std::chrono::duration_cast<std::chrono::milliseconds>(until - Clock::now()).count() + 1;
    const std::size_t n = port.read(buffer, sizeof(buffer), static_cast<int>(std::clamp<int64_t>(wait, 0, 10)));
    if (n > 0) decoder.feed(buffer, n);
    if (decoder.counters().frames != frames_seen) {
      frames_seen = decoder.counters().frames;
      last_frame = Clock::now();
    }
    {
      std::lock_guard<std::mutex> lock(mutex_);
      stats_.decoder = earlier_ + decoder.counters();
    }
    if (Clock::now() - last_frame > silence) {
      char why[64];
      std::snprintf(why, sizeof(why), "no valid frame from the Cube for %.1f s", params_.silence_timeout);
      throw PortLost(why);
    }
  }
}

}  // namespace cube
}  // namespace rugbot_driver

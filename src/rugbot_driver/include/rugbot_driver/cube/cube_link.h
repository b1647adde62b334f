// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <thread>

#include "rugbot_driver/cube/frame_decoder.h"
#include "rugbot_driver/cube/protocol.h"
#include "rugbot_driver/cube/transport.h"
#include "rugbot_driver/track_drive.h"

namespace rugbot_driver {
namespace cube {

struct CubeLinkParams {
  double send_rate = 20.0;       ///< [Hz] SET_TRACKS and SET_FLIPPER with the latest command
  double deadman = 0.5;          ///< [s] of steady clock: an older command is sent as zero speed
  double silence_timeout = 1.0;  ///< [s] without a valid frame: the link is lost
  double backoff_min = 0.1;      ///< [s] first wait before reopening; doubles up to backoff_max
  double backoff_max = 2.0;
  void validate() const;
};

/** @brief What the link has done, for diagnostics. */
struct LinkStats {
  bool connected = false;
  uint64_t connects = 0, losses = 0, frames_sent = 0;
  DecoderCounters decoder;  ///< of the current connection plus all before it
  std::string last_error;
};

/**
 * The host's end of the Cube's serial line, on a thread of its own: opens the port (reopening
 * with backoff after a loss), sends the latest command at a fixed rate and zero once it is older
 * than the deadman (steady clock, so a frozen /clock cannot hold the robot moving), decodes what
 * comes back and hands it to the callbacks (on the link's thread). After every (re)connect the
 * command is zero until a new one arrives: a stale speed is never sent to a Cube that has
 * just come back.
 */
class CubeLink {
 public:
  using Clock = std::chrono::steady_clock;
  using Opener = std::function<std::unique_ptr<Transport>()>;  ///< throws to say why it cannot
  struct Callbacks {
    std::function<void(const Odometry&)> odometry;
    std::function<void(const Status&)> status;
    std::function<void(const ErrorReply&)> error;
    std::function<void(bool connected, const std::string& why)> link;  ///< each change, once
  };

  CubeLink(const CubeLinkParams& params, Opener open, Callbacks callbacks);
  ~CubeLink();  ///< sends a last zero command when connected, then stops the thread
  CubeLink(const CubeLink&) = delete;
  CubeLink& operator=(const CubeLink&) = delete;

  /** @brief The command to send from now on (speeds [m/s], flipper [rad]; clamped by the caller). */
  void command(const TrackSpeeds& speeds);
  LinkStats stats() const;

 private:
  void run();
  /** One connection: exchange(), then a last zero command when the link stops. */
  void serve(Transport& port);
  /** Sends the command at its rate, reads and decodes; returns when the link stops, throws PortLost. */
  void exchange(Transport& port, FrameDecoder& decoder);
  void send(Transport& port, const Message& m);
  void setConnected(bool connected, const std::string& why);

  CubeLinkParams params_;
  Opener open_;
  Callbacks callbacks_;
  Encoder encoder_;
  DecoderCounters earlier_;  // decoders of connections before the current one

  mutable std::mutex mutex_;
  std::condition_variable wake_;
  TrackSpeeds command_;
  Clock::time_point command_time_;  // epoch: no command since the last connect
  LinkStats stats_;
  std::atomic<bool> running_{true};
  std::thread thread_;
};

}  // namespace cube
}  // namespace rugbot_driver

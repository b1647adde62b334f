// SPDX-License-Identifier: BSD-3-Clause
// guarded(): the wrapper every nodelet puts around its subscription and timer callbacks.
//
// roscpp catches exceptions only in service callbacks. One that escapes a subscription or a
// timer callback ends the nodelet manager, and with it every nodelet loaded in it: the
// Situation, the maps and the autonomy all stop because one message was malformed. Wrapped,
// the exception is logged with what threw it and the callback runs again on the next message.
#pragma once

#include <chrono>
#include <cstdint>
#include <exception>
#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <utility>

#include <ros/console.h>

namespace rugbot_common {

/**
 * Reports the exceptions of one callback: the first at once, then at most one line per
 * period, saying how many were not reported since the last line. A callback that throws on
 * every message of a 40 Hz scan would otherwise bury the log.
 */
class ExceptionLog {
 public:
  using Sink = std::function<void(const std::string& line)>;
  using Clock = std::chrono::steady_clock;

  ExceptionLog(std::string what, Sink sink, Clock::duration period = std::chrono::seconds(5))
      : what_(std::move(what)), sink_(std::move(sink)), period_(period) {}

  void record(const std::string& error, Clock::time_point now = Clock::now()) {
    std::string line;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      ++count_;
      if (reported_ > 0 && now - last_report_ < period_) {
        ++unreported_;
        return;
      }
      line = what_ + ": " + error;
      if (unreported_ > 0) line += " (" + std::to_string(unreported_) + " more since the last report)";
      ++reported_;
      unreported_ = 0;
      last_report_ = now;
    }
    sink_(line);  // outside the lock: a sink may be slow
  }

  /** Every exception recorded, reported or not. */
  std::uint64_t count() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return count_;
  }

 private:
  const std::string what_;
  const Sink sink_;
  const Clock::duration period_;
  mutable std::mutex mutex_;
  std::uint64_t count_ = 0;
  std::uint64_t reported_ = 0;
  std::uint64_t unreported_ = 0;
  Clock::time_point last_report_{};
};

inline ExceptionLog::Sink rosErrorSink() {
  return [](const std::string& line) { ROS_ERROR("%s", line.c_str()); };
}

/**
 * Wraps a callback so that an exception it throws is logged by `log`, not propagated.
 * The wrapper takes any arguments, so it converts to roscpp's subscription, timer and
 * wall-timer callback types: nh.subscribe<M>(topic, n, guarded("situation: scan_front", ...)).
 */
template <class F>
auto guarded(std::shared_ptr<ExceptionLog> log, F f) {
  return [f = std::move(f), log = std::move(log)](auto&&... args) {
    try {
      f(std::forward<decltype(args)>(args)...);
    } catch (const std::exception& e) {
      log->record(e.what());
    } catch (...) {
      log->record("an exception that is not a std::exception");
    }
  };
}

/** guarded() logging to ROS_ERROR as "what: error". */
template <class F>
auto guarded(std::string what, F f) {
  return guarded(std::make_shared<ExceptionLog>(std::move(what), rosErrorSink()), std::move(f));
}

/** guarded() of a member function, for subscribe(topic, n, guarded("..", &Class::cb, this)). */
template <class T, class... Args>
auto guarded(std::string what, void (T::*method)(Args...), T* object) {
  return guarded(std::move(what), [method, object](Args... args) { (object->*method)(std::forward<Args>(args)...); });
}

}  // namespace rugbot_common

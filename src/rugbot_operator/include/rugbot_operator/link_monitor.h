// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <string>
#include <vector>

namespace rugbot_operator {

/**
 * Which of the robot's streams went quiet: each stream is named with the longest gap it may
 * have; `heard` is called when one of its messages arrives, and `stale` lists those silent
 * longer than that (or never heard), with how long. Times are any monotonic clock [s]: the
 * operator station uses wall time, so a stopped simulator or a lost link both show.
 */
class LinkMonitor {
 public:
  struct Stream {
    std::string name;
    double max_gap;
    double last = -1.0;  ///< < 0: never heard
  };
  struct Stale {
    std::string name;
    double age;  ///< [s] since its last message; < 0: never heard
  };

  /** @brief Watches `name`; `max_gap` [s] > 0. Watching a name again replaces its gap. */
  void watch(const std::string& name, double max_gap);
  void heard(const std::string& name, double now);
  /** @brief Forgets when everything was heard (a new robot chosen). */
  void reset();
  std::vector<Stale> stale(double now) const;
  const std::vector<Stream>& streams() const { return streams_; }

 private:
  std::vector<Stream> streams_;
};

}  // namespace rugbot_operator

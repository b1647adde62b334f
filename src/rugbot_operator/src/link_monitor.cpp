// SPDX-License-Identifier: BSD-3-Clause
#include "rugbot_operator/link_monitor.h"

#include <stdexcept>

namespace rugbot_operator {

void LinkMonitor::watch(const std::string& name, double max_gap) {
  if (!(max_gap > 0.0)) throw std::invalid_argument("link monitor: " + name + ": max_gap must be > 0");
  for (Stream& s : streams_)
    if (s.name == name) {
      s.max_gap = max_gap;
      return;
    }
  streams_.push_back(Stream{name, max_gap});
}

void LinkMonitor::heard(const std::string& name, double now) {
  for (Stream& s : streams_)
    if (s.name == name) s.last = now;
}

void LinkMonitor::reset() {
  for (Stream& s : streams_) s.last = -1.0;
}

std::vector<LinkMonitor::Stale> LinkMonitor::stale(double now) const {
  std::vector<Stale> out;
  for (const Stream& s : streams_) {
    if (s.last < 0.0)
      out.push_back(Stale{s.name, -1.0});
    else if (now - s.last > s.max_gap)
      out.push_back(Stale{s.name, now - s.last});
  }
  return out;
}

}  // namespace rugbot_operator

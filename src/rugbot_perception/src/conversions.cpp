// SPDX-License-Identifier: BSD-3-Clause
#include "rugbot_perception/conversions.h"

#include <algorithm>

namespace rugbot_perception {

LaserScan fromMsg(const sensor_msgs::LaserScan& msg) {
  LaserScan s;
  s.ranges = msg.ranges;
  s.angle_min = msg.angle_min;
  s.angle_increment = msg.angle_increment;
  s.range_min = msg.range_min;
  s.range_max = msg.range_max;
  return s;
}

Situation fromMsg(const rugbot_msgs::Situation& msg) {
  Situation s;
  for (const rugbot_msgs::SituationFlag& f : msg.flags) {
    if (f.type >= kNumFlags) continue;  // a newer sender's flag this build does not know
    FlagState& out = s.flags[f.type];
    out.set = f.set;
    out.priority = f.priority;
    out.severity = f.severity;
    std::copy(f.directional.begin(), f.directional.end(), out.directional.begin());
  }
  return s;
}

rugbot_msgs::Situation toMsg(const Situation& situation, const std_msgs::Header& header) {
  rugbot_msgs::Situation msg;
  msg.header = header;
  msg.flags.resize(kNumFlags);
  for (std::size_t i = 0; i < kNumFlags; ++i) {
    const FlagState& f = situation.flags[i];
    rugbot_msgs::SituationFlag& out = msg.flags[i];
    out.type = static_cast<uint8_t>(i);
    out.set = f.set;
    out.priority = static_cast<float>(f.priority);
    out.severity = static_cast<float>(f.severity);
    std::copy(f.directional.begin(), f.directional.end(), out.directional.begin());
  }
  return msg;
}

}  // namespace rugbot_perception

// SPDX-License-Identifier: BSD-3-Clause
#include "rugbot_perception/situation.h"

namespace rugbot_perception {

const char* flagName(Flag flag) {
  static const char* const kNames[kNumFlags] = {
      "obstacle",          "ditch",
      "roll_pitch",        "stuck",
      "motors_stalling",   "ir_detected_victim",
      "motion_detector_detected_victim", "detected_victim_waiting_for_user",
      "planner_timer"};
  return kNames[static_cast<std::size_t>(flag)];
}

}  // namespace rugbot_perception

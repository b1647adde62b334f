// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <vector>

namespace rugbot_perception {

/** @brief What the Situation needs to know of one tracked victim (rugbot_msgs/Victim). */
struct VictimSummary {
  bool pending = true;           ///< the operator has not answered yet
  double thermal_evidence = 0.0, motion_evidence = 0.0;  ///< [0..1]
  double first_seen = 0.0, last_seen = 0.0;              ///< [s]
};

struct VictimFlagParams {
  double recent = 2.0;         ///< [s] a detector's flag stays set this long after its last sighting
  double wait_timeout = 60.0;  ///< [s] a pending victim waits this long for the operator, then not
  void validate() const;
};

/** @brief The Situation's victim flags (Sec. III-C). */
struct VictimFlags {
  bool ir = false;       ///< IrDetectedVictim: a pending victim seen warm just now
  bool motion = false;   ///< MotionDetectorDetectedVictim: a pending victim seen moving just now
  bool waiting = false;  ///< DetectedVictimWaitingForUser: a pending victim the operator has not answered
};

/**
 * @brief The flags at time `now` [s]; confirmed and discarded victims raise none, nor do pending
 * ones first seen more than wait_timeout ago.
 */
VictimFlags victimFlags(const std::vector<VictimSummary>& victims, double now, const VictimFlagParams& params);

}  // namespace rugbot_perception

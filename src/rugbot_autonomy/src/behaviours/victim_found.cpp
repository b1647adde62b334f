// SPDX-License-Identifier: BSD-3-Clause
#include "rugbot_autonomy/victim_found.h"

#include <stdexcept>

namespace rugbot_autonomy {

using rugbot_perception::Flag;

double VictimFound::defaultFlagPriority(Flag f) const {
  return (f == Flag::kIrDetectedVictim || f == Flag::kMotionDetectorDetectedVictim ||
          f == Flag::kDetectedVictimWaitingForUser)
             ? 1.0
             : 0.0;
}

void VictimFound::onInitialize(const ParameterSource& params) {
  timeout_ = params.get("timeout", timeout_);
  if (!(timeout_ > 0.0)) throw std::invalid_argument(name() + ": timeout must be > 0");
}

Status VictimFound::onStart(const BehaviourInput& in, TrackCommand* cmd) {
  started_ = in.time;
  return onRunning(in, cmd);
}

Status VictimFound::onRunning(const BehaviourInput& in, TrackCommand* cmd) {
  *cmd = TrackCommand{};  // stand still for the operator (and the motion detector)
  const auto& s = *in.situation;
  const bool victim = s[Flag::kIrDetectedVictim].set || s[Flag::kMotionDetectorDetectedVictim].set ||
                      s[Flag::kDetectedVictimWaitingForUser].set;
  return victim && in.time - started_ < timeout_ ? Status::kRunning : Status::kDeclined;
}

}  // namespace rugbot_autonomy

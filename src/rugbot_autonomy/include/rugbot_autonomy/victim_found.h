// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include "rugbot_autonomy/behaviour.h"

namespace rugbot_autonomy {

/**
 * Victim Found (paper Sec. III-E.4): handles IrDetectedVictim, MotionDetectorDetectedVictim and
 * DetectedVictimWaitingForUser with the highest priority and cannot be interrupted. It stops the
 * robot and waits until the operator answers (the tracker's victim is no longer pending, so the
 * flags clear) or `timeout` [s] passes.
 */
class VictimFound : public Behaviour {
 public:
  VictimFound() = default;
  bool interruptible() const override { return false; }

 protected:
  double defaultPriority() const override { return 1.0; }
  double defaultFlagPriority(rugbot_perception::Flag f) const override;
  void onInitialize(const ParameterSource& params) override;
  Status onStart(const BehaviourInput& in, TrackCommand* cmd) override;
  Status onRunning(const BehaviourInput& in, TrackCommand* cmd) override;

 private:
  double timeout_ = 60.0;
  double started_ = 0.0;
};

}  // namespace rugbot_autonomy
